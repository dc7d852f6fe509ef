#!/usr/bin/env bash
# Rewrites the corpus table in README.md (between the corpus-table markers) from the rows that
# the corpus test writes, one file per scene:
#   ZEROSET_CORPUS_OUT=build/corpus ZEROSET_CORPUS_SIZE=320x240 \
#       build/zeroset_tests --gtest_filter='*PovCorpus*'
#   bash tests/corpus/corpus_table.sh build/corpus [README.md]
set -euo pipefail
rows=${1:?usage: corpus_table.sh ROWS_DIR [README.md]}
readme=${2:-README.md}
size=${ZEROSET_CORPUS_SIZE:-160x120}
table=$(mktemp)
trap 'rm -f "$table"' EXIT
cat "$rows"/*.tsv | sort | awk -F'\t' -v size="$size" '
{
    n++; if ($2 ~ /^yes/) imp++; if ($2 == "yes") full++; if ($3 == "yes") ren++; if ($4 == "pass") ok++;
    line[n] = sprintf("| `%s` | %s | %s | %s | %s | %s | %s |", $1, $2, $3, $4, $5, $6, $7)
}
END {
    printf "%d scenes; %d imported (%d in full, %d with --skip-unsupported leaving out what zeroset does not model), %d rendered, %d pass the geometry compare (at %s, 2 threads).\n\n", n, imp, full, imp - full, ren, ok, size
    print "| scene | imported | rendered | geometry compare | POV-Ray wrong (px) | POV-Ray ÷ zeroset trace time | notes |"
    print "|---|---|---|---|---|---|---|"
    for (i = 1; i <= n; i++) print line[i]
}' > "$table"
awk -v table="$table" '
/<!-- corpus-table:begin -->/ { print; while ((getline l < table) > 0) print l; skip = 1; next }
/<!-- corpus-table:end -->/ { skip = 0 }
!skip { print }' "$readme" > "$readme.tmp"
mv "$readme.tmp" "$readme"
echo "corpus table: $(grep -c '^| `' "$table") rows written to $readme"
