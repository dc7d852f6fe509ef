#!/usr/bin/env python3
"""The fuzz campaigns' table (README, docs/fuzzing.md) from docs/fuzz/campaigns.csv, which
tests/fuzz/campaign.sh appends to: the latest campaign of each target that ran at least
MIN_SECONDS (default 3600), and how many of its findings are still open in tests/fuzz/open/.

    python3 tests/fuzz/campaign_table.py [MIN_SECONDS]
"""
import csv
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
TARGETS = ["fuzz_solvers", "fuzz_expression", "fuzz_shapes", "fuzz_scene_native", "fuzz_scene_pov"]


def main():
    min_seconds = float(sys.argv[1]) if len(sys.argv) > 1 else 3600
    with open(os.path.join(ROOT, "docs", "fuzz", "campaigns.csv")) as f:
        rows = [r for r in csv.DictReader(f) if float(r["seconds"]) >= min_seconds]
    latest = {}
    for r in rows:  # in the order they ran: the last one wins
        latest[r["target"]] = r
    open_dir = os.path.join(HERE, "open")
    opened = [n for n in os.listdir(open_dir) if n != "README.md"] if os.path.isdir(open_dir) else []
    print("| target | date | commit | seconds | executions | per second | coverage (edges) "
          "| features | corpus | findings | open now |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for t in TARGETS + sorted(set(latest) - set(TARGETS)):
        r = latest.get(t)
        if not r:
            print(f"| {t} | no campaign of {min_seconds:g} s or more | | | | | | | | | |")
            continue
        execs, secs = int(r["executions"]), float(r["seconds"])
        still = sum(1 for n in opened if n.startswith(t + "-"))
        print(f"| {t} | {r['date']} | {r['commit']} | {secs:g} | {execs:,} | {execs / secs:,.0f} "
              f"| {int(r['coverage_edges']):,} | {int(r['features']):,} | {r['corpus']} "
              f"| {r['findings']} | {still} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
