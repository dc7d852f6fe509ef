#!/usr/bin/env python3
"""Wall time of one campaign run locally and on a one-node Slurm cluster at 1 and 2 tasks at once.

    python3 tests/bench/slurm_campaign.py [--build build] [--work DIR] [--doc [docs/commands.md]]

The campaign compares every native scene in scenes/ but the slow 100k-metaball one with POV-Ray
at 160x120 (one thread per task). It runs
  1. locally: `zeroset campaign FILE` (one task after another), timed as a whole process;
  2. on a throw-away one-node cluster (tests/slurm/cluster.py) with --slurm --max-parallel 1,
     then 2: from the submission to the end of the summary job.
The scheduler's overhead per task is (Slurm at 1 at once - local) / tasks. Prints a Markdown
table, writes it to docs/bench/slurm/campaign.md and, with --doc, between the slurm-campaign
markers of docs/commands.md (or of the file given). Needs Slurm (slurmctld, slurmd, slurm-client)
and POV-Ray.
"""

import argparse
import glob
import os
import re
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "tests", "slurm"))
from cluster import OneNodeCluster  # noqa: E402


def run(args, **kw):
    p = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, **kw)
    if p.returncode not in (0, 1):
        sys.exit(f"$ {' '.join(args)}\n{p.stdout}")
    return p


def slurm_run(c, exe, campaign, out, parallel, work):
    t0 = time.monotonic()
    p = run([exe, "campaign", campaign, "-o", out, "--slurm", "--max-parallel", str(parallel)],
            env=c.env, cwd=work)
    m = re.search(r"submitted array job (\d+).* and job (\d+)", p.stdout)
    if not m:
        sys.exit(p.stdout)
    c.wait_job(m.group(1), timeout=1800)
    c.wait_job(m.group(2), timeout=600)
    return time.monotonic() - t0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--work", default="/tmp/zeroset-slurm-bench")
    ap.add_argument("--doc", nargs="?", const=os.path.join(ROOT, "docs", "commands.md"),
                    help="also put the table between the slurm-campaign markers of this Markdown "
                         "file (default: docs/commands.md)")
    a = ap.parse_args()
    exe = os.path.abspath(os.path.join(a.build, "zeroset"))
    work = os.path.abspath(a.work)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    scenes = sorted(s for s in glob.glob(os.path.join(ROOT, "scenes", "*.yaml"))
                    if "100k" not in s)
    campaign = os.path.join(work, "campaign.yaml")
    with open(campaign, "w") as f:
        f.write("campaign: bench\ntasks:\n  - kind: compare\n    sizes: [160x120]\n    scenes:\n")
        for s in scenes:
            f.write(f"      - {s}\n")
    n = len(scenes)

    t0 = time.monotonic()
    run([exe, "campaign", campaign, "-o", os.path.join(work, "local"), "-q"])
    local = time.monotonic() - t0
    with OneNodeCluster(os.path.join(work, "cluster")) as c:
        one = slurm_run(c, exe, campaign, os.path.join(work, "slurm1"), 1, work)
        two = slurm_run(c, exe, campaign, os.path.join(work, "slurm2"), 2, work)
    with open(os.path.join(work, "slurm1", "summary.csv")) as f:
        tasks = f.read().count("\n") - 1

    table = (f"| run | wall time, s | per task, s |\n|---|---:|---:|\n"
             f"| local, one task after another | {local:.1f} | {local / n:.2f} |\n"
             f"| Slurm, 1 task at once (`--max-parallel 1`) | {one:.1f} | {one / n:.2f} |\n"
             f"| Slurm, 2 tasks at once (`--max-parallel 2`) | {two:.1f} | {two / n:.2f} |\n\n"
             f"{n} compare tasks ({tasks} in the summary), 160x120, one thread each; "
             f"Slurm's overhead per task at 1 at once: {(one - local) / n:.2f} s; "
             f"speed-up of 2 at once over 1: {one / two:.2f}x.\n")
    print(table)
    out = os.path.join(ROOT, "docs", "bench", "slurm")
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "campaign.md"), "w") as f:
        f.write("# zeroset campaign: local against a one-node Slurm cluster\n\n"
                "`python3 tests/bench/slurm_campaign.py`\n\n" + table)
    if a.doc:
        begin, end = "<!-- slurm-campaign:begin -->", "<!-- slurm-campaign:end -->"
        text = open(a.doc).read()
        if begin not in text or end not in text:
            sys.exit(f"{a.doc}: no {begin} ... {end} markers")
        head, rest = text.split(begin, 1)
        _, tail = rest.split(end, 1)
        with open(a.doc, "w") as f:
            f.write(head + begin + "\n" + table + end + tail)


if __name__ == "__main__":
    main()
