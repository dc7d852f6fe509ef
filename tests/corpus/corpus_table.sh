#!/usr/bin/env bash
# Rewrites the corpus table in docs/pov-import.md (between the corpus-table markers) from the rows
# that the corpus test writes, one file per scene, and its totals in README.md (between the
# corpus-summary markers):
#   ZEROSET_CORPUS_OUT=build/corpus ZEROSET_CORPUS_SIZE=320x240 \
#       build/zeroset_tests --gtest_filter='*PovCorpus*'
#   bash tests/corpus/corpus_table.sh build/corpus [docs/pov-import.md [README.md]]
set -euo pipefail
rows=${1:?usage: corpus_table.sh ROWS_DIR [DOC [SUMMARY]]}
doc=${2:-docs/pov-import.md}
summary=${3:-README.md}
size=${ZEROSET_CORPUS_SIZE:-160x120}
table=$(mktemp)
totals=$(mktemp)
trap 'rm -f "$table" "$totals"' EXIT
cat "$rows"/*.tsv | sort | awk -F'\t' -v size="$size" -v totals="$totals" '
{
    n++; if ($2 ~ /^yes/) imp++; if ($2 == "yes") full++; if ($3 == "yes") ren++; if ($4 == "pass") ok++;
    if ($4 == "pass" && $5 == "counted: pass") beauty++
    line[n] = sprintf("| `%s` | %s | %s | %s | %s | %s | %s | %s |", $1, $2, $3, $4, $5, $6, $7, $8)
}
END {
    pct = ok ? int(100 * beauty / ok + 0.5) : 0
    printf "%d scenes; %d imported (%d in full, %d with --skip-unsupported leaving out what zeroset does not model), %d rendered, %d pass the geometry compare, %d of them (%d%%) with the beauty image counted and passing (at %s, 2 threads).\n\n", n, imp, full, imp - full, ren, ok, beauty, pct, size
    print "| scene | imported | rendered | geometry compare | beauty | POV-Ray wrong (px) | POV-Ray ÷ zeroset trace time | notes |"
    print "|---|---|---|---|---|---|---|---|"
    for (i = 1; i <= n; i++) print line[i]
    print "| sample scenes | imported: in full / leaving objects out | rendered | pass the geometry compare | beauty counted and passing |" > totals
    print "|---|---|---|---|---|" > totals
    printf "| %d | %d: %d / %d | %d | %d | %d (%d%%) |\n\n", n, imp, full, imp - full, ren, ok, beauty, pct > totals
    printf "At %s, 2 threads (`bash tests/corpus/corpus_table.sh`).\n", size > totals
}' > "$table"
# replace FILE NAME CONTENT: CONTENT goes between FILE's <!-- NAME:begin --> and <!-- NAME:end -->.
replace() {
    grep -q "<!-- $2:begin -->" "$1" && grep -q "<!-- $2:end -->" "$1" ||
        { echo "$1: no $2 markers" >&2; exit 1; }
    awk -v content="$3" -v name="$2" '
    $0 == "<!-- " name ":begin -->" { print; while ((getline l < content) > 0) print l; skip = 1; next }
    $0 == "<!-- " name ":end -->" { skip = 0 }
    !skip { print }' "$1" > "$1.tmp"
    mv "$1.tmp" "$1"
}
replace "$doc" corpus-table "$table"
replace "$summary" corpus-summary "$totals"
echo "corpus table: $(grep -c '^| `' "$table") rows written to $doc, totals to $summary"
