#!/usr/bin/env python3
"""The fuzz campaigns' table of docs/fuzzing.md from docs/fuzz/campaigns.csv, which
tests/fuzz/campaign.sh appends to: the latest campaign of each target that ran at least
MIN_SECONDS (default 3600), and how many of its findings are still open in tests/fuzz/open/.

    python3 tests/fuzz/campaign_table.py [--write [FILE ...]] [MIN_SECONDS]

With --write, the table replaces what lies between the campaign-table markers of each FILE
(default: docs/fuzzing.md) instead of being printed.
"""
import csv
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
TARGETS = ["fuzz_solvers", "fuzz_expression", "fuzz_shapes", "fuzz_scene_native", "fuzz_scene_pov"]


def main():
    args = sys.argv[1:]
    files = []
    if args and args[0] == "--write":
        args = args[1:]
        while args and not args[0].replace(".", "").isdigit():
            files.append(args.pop(0))
        files = files or [os.path.join(ROOT, "docs", "fuzzing.md")]
    min_seconds = float(args[0]) if args else 3600
    lines = table(min_seconds)
    if not files:
        print("\n".join(lines))
        return 0
    for name in files:
        with open(name) as f:
            text = f.read()
        begin, end = "<!-- campaign-table:begin -->", "<!-- campaign-table:end -->"
        if begin not in text or end not in text:
            print(f"{name}: no campaign-table markers", file=sys.stderr)
            return 1
        head, rest = text.split(begin, 1)
        _, tail = rest.split(end, 1)
        with open(name, "w") as f:
            f.write(head + begin + "\n" + "\n".join(lines) + "\n" + end + tail)
        print(f"campaign table: {len(lines) - 2} rows written to {name}")
    return 0


def table(min_seconds):
    out = []
    with open(os.path.join(ROOT, "docs", "fuzz", "campaigns.csv")) as f:
        rows = [r for r in csv.DictReader(f) if float(r["seconds"]) >= min_seconds]
    latest = {}
    for r in rows:  # in the order they ran: the last one wins
        latest[r["target"]] = r
    open_dir = os.path.join(HERE, "open")
    opened = [n for n in os.listdir(open_dir) if n != "README.md"] if os.path.isdir(open_dir) else []
    out.append("| target | date | commit | seconds | executions | per second | coverage (edges) "
               "| features | corpus | findings | open now |")
    out.append("|---|---|---|---|---|---|---|---|---|---|---|")
    for t in TARGETS + sorted(set(latest) - set(TARGETS)):
        r = latest.get(t)
        if not r:
            out.append(f"| {t} | no campaign of {min_seconds:g} s or more | | | | | | | | | |")
            continue
        execs, secs = int(r["executions"]), float(r["seconds"])
        still = sum(1 for n in opened if n.startswith(t + "-"))
        out.append(f"| {t} | {r['date']} | {r['commit']} | {secs:g} | {execs:,} | {execs / secs:,.0f} "
                   f"| {int(r['coverage_edges']):,} | {int(r['features']):,} | {r['corpus']} "
                   f"| {r['findings']} | {still} |")
    return out


if __name__ == "__main__":
    sys.exit(main())
