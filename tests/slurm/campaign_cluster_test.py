#!/usr/bin/env python3
"""zeroset on a real (one-node) Slurm cluster, against the same work run locally.

    python3 tests/slurm/campaign_cluster_test.py ZEROSET SCENES_DIR WORKDIR

Starts a throw-away cluster (cluster.py), then:
  1. an animation of 4 frames (render --frames --slurm, 2 at once): every frame byte-identical to
     the local render --frames; one frame deleted and submitted again with --missing-only;
  2. one frame in 3 tiles (render --tiles 3 --slurm, stitched after them): byte-identical to a
     whole local render, and the tiles removed;
  3. a campaign of 2 compares and 2 renders (campaign --slurm --max-parallel 1): while it runs,
     the slow render is cancelled on purpose (scancel).
The cluster's MaxArraySize is 3, so the animation and the campaign need a second array each
(task numbers 3 and up, as past 1000 on a default cluster). The summary step still runs (afterany),
     lists all 4 tasks and reports that one missing; a second campaign --slurm submits only that
     task, and then the summary has them all. Every image is byte-identical to the local run of
     the same campaign, and the results of the tasks that had finished are not touched.
Stops the daemons by their PIDs at the end (also on failure). Exit 0 when every check holds.
"""

import csv
import filecmp
import os
import re
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cluster import OneNodeCluster  # noqa: E402

# The cluster's MaxArraySize, below the campaign's and the animation's task counts, so that their
# task numbers need a second array (zeroset splits at it, as on a cluster of 1001).
MAX_ARRAY_SIZE = 3

failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        failures.append(what)
    return ok


def run(args, env=None, cwd=None):
    p = subprocess.run(args, env=env, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       text=True, timeout=600)
    if p.returncode != 0:
        print(f"$ {' '.join(args)}\n{p.stdout}", flush=True)
    return p


def job_ids(output):
    """The job ids that `zeroset ... --slurm` printed: the arrays' (a list), then the step's."""
    m = re.search(r"submitted array jobs? ([\d ]+) \(.*?\)(?: and job (\d+))?", output)
    if not m:
        raise RuntimeError("no job ids in:\n" + output)
    return m.group(1).split(), m.group(2)


def tasks_of(c, arrays, base=0):
    """The states of the tasks of several arrays, by task number (base + index): the first array
    holds tasks from `base`, each next one the next MAX_ARRAY_SIZE."""
    states = {}
    for j in arrays:
        s = c.wait_job(j, timeout=180)
        for i, state in s.items():
            states[base + i] = state
        base += MAX_ARRAY_SIZE
    return states


def wait_all(c, ids, timeout=180):
    return {j: c.wait_job(j, timeout=timeout) for j in ids if j}


def same_bytes(a, b):
    return os.path.exists(a) and os.path.exists(b) and filecmp.cmp(a, b, shallow=False)


def summary_rows(folder):
    with open(os.path.join(folder, "summary.csv"), newline="") as f:
        return list(csv.DictReader(f))


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    exe, scenes, work = (os.path.abspath(a) for a in sys.argv[1:])
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    local, remote = os.path.join(work, "local"), os.path.join(work, "slurm")
    os.makedirs(local)
    os.makedirs(remote)
    anim = os.path.join(scenes, "metaballs_animation.yaml")
    tori = os.path.join(scenes, "tori.yaml")

    # The campaign: two compares, a slow render (the one cancelled) and a quick one.
    campaign = os.path.join(work, "campaign.yaml")
    with open(campaign, "w") as f:
        f.write(f"""campaign: cluster-test
tasks:
  - kind: compare
    scenes: [{tori}, {os.path.join(scenes, 'quadrics.yaml')}]
    sizes: [64x48]
  - kind: render
    scenes: [{anim}]
    sizes: [64x48]
    frames: 1..1
  - kind: render
    scenes: [{os.path.join(scenes, 'metaballs_blobtree.yaml')}]
    sizes: [800x600]
""")
    # The slow render is task 3: past MaxArraySize, index 0 of the second array (base 3).
    slow_index = 3

    # ---- the same work, locally
    t0 = time.monotonic()
    r = run([exe, "render", anim, "--width", "64", "--height", "48", "--frames", "0..3",
             "-o", os.path.join(local, "a.png"), "-q"])
    check(r.returncode == 0, "local animation")
    r = run([exe, "render", tori, "--width", "80", "--height", "60",
             "-o", os.path.join(local, "tori.png"), "-q"])
    check(r.returncode == 0, "local whole frame")
    r = run([exe, "campaign", campaign, "-o", os.path.join(local, "campaign"), "-q"])
    check(r.returncode == 0, "local campaign passes")
    print(f"local work: {time.monotonic() - t0:.1f} s", flush=True)

    with OneNodeCluster(os.path.join(work, "cluster"),
                        extra_conf=[f"MaxArraySize={MAX_ARRAY_SIZE}"]) as c:
        env = c.env

        # 1. The animation, two frames at once.
        t0 = time.monotonic()
        r = run([exe, "render", anim, "--width", "64", "--height", "48", "--frames", "0..3",
                 "-o", os.path.join(remote, "a.png"), "-q", "--slurm", "--max-parallel", "2"],
                env=env, cwd=work)
        check(r.returncode == 0, "render --frames --slurm submits")
        arrays, step = job_ids(r.stdout)
        check(len(arrays) == 2, f"4 frames at MaxArraySize {MAX_ARRAY_SIZE}: two arrays {arrays}")
        frames = tasks_of(c, arrays)
        states = wait_all(c, [step])
        check(frames == {f: ("COMPLETED", 0) for f in range(4)},
              f"4 frame tasks completed: {frames}")
        check(list(states[step].values())[0][0] == "COMPLETED", "the check step completed")
        for f in range(4):
            name = f"a.{f:04d}.png"
            check(same_bytes(os.path.join(local, name), os.path.join(remote, name)),
                  f"frame {f} byte-identical to the local render")
        # A lost frame: --missing-only submits it alone, and it comes back the same bytes.
        os.remove(os.path.join(remote, "a.0002.png"))
        r = run([exe, "render", anim, "--width", "64", "--height", "48", "--frames", "0..3",
                 "-o", os.path.join(remote, "a.png"), "-q", "--slurm", "--missing-only"],
                env=env, cwd=work)
        arrays, step = job_ids(r.stdout)
        frames = tasks_of(c, arrays)
        wait_all(c, [step])
        check(r.returncode == 0 and "(1 task" in r.stdout and frames == {2: ("COMPLETED", 0)},
              f"--missing-only submits the lost frame alone: {frames}")
        check(same_bytes(os.path.join(local, "a.0002.png"), os.path.join(remote, "a.0002.png")),
              "the lost frame rendered again, byte-identical")
        print(f"animation on Slurm: {time.monotonic() - t0:.1f} s", flush=True)

        # 2. One frame in three tiles, stitched after them.
        t0 = time.monotonic()
        r = run([exe, "render", tori, "--width", "80", "--height", "60",
                 "-o", os.path.join(remote, "tori.png"), "-q", "--slurm", "--tiles", "3"],
                env=env, cwd=work)
        check(r.returncode == 0, "render --tiles --slurm submits")
        arrays, step = job_ids(r.stdout)
        tiles = tasks_of(c, arrays)
        states = wait_all(c, [step])
        check(len(arrays) == 1 and tiles == {i: ("COMPLETED", 0) for i in range(3)},
              f"3 tile tasks in one array completed: {tiles}")
        check(list(states[step].values())[0][0] == "COMPLETED", "the stitch step completed")
        check(same_bytes(os.path.join(local, "tori.png"), os.path.join(remote, "tori.png")),
              "stitched frame byte-identical to the whole local render")
        check(not any(n.startswith("tori.tile") for n in os.listdir(remote)),
              "the tiles were removed after stitching")
        print(f"tiles on Slurm: {time.monotonic() - t0:.1f} s", flush=True)

        # 3. The campaign, one task at a time; the slow render cancelled while it runs.
        out = os.path.join(remote, "campaign")
        r = run([exe, "campaign", campaign, "-o", out, "--slurm", "--max-parallel", "1"],
                env=env, cwd=work)
        check(r.returncode == 0, "campaign --slurm submits")
        arrays, summary = job_ids(r.stdout)
        check(len(arrays) == 2, f"4 tasks at MaxArraySize {MAX_ARRAY_SIZE}: two arrays {arrays}")
        # The second array waits for the first (afterany: --max-parallel 1 over both).
        c.wait_task_state(arrays[1], 0, "RUNNING", timeout=120)
        # RUNNING comes with the allocation, before the script starts: cancelled then, a task
        # has no log. Its folder appears once zeroset runs it.
        slow_folder = os.path.join(out, "tasks", "render-metaballs_blobtree-800x600-default")
        deadline = time.monotonic() + 60
        while not os.path.isdir(slow_folder) and time.monotonic() < deadline:
            time.sleep(0.02)
        check(os.path.isdir(slow_folder), "the slow task started")
        c.run(["scancel", f"{arrays[1]}_0"])
        tasks = tasks_of(c, arrays)
        states = wait_all(c, [summary])
        check(tasks.get(slow_index, ("?",))[0] == "CANCELLED",
              f"task {slow_index} cancelled: {tasks}")
        others = [s for i, s in tasks.items() if i != slow_index]
        check(len(others) == 3 and all(s == ("COMPLETED", 0) for s in others),
              f"the other 3 tasks completed: {tasks}")
        check(list(states[summary].values())[0][0] == "FAILED",
              "the summary step ran after the cancelled task and failed (a task is missing)")
        rows = summary_rows(out)
        check(len(rows) == 4, f"the summary lists all 4 tasks ({len(rows)})")
        status = {int(row["index"]): row["status"] for row in rows}
        check(status.get(slow_index) == "missing" and
              all(s == "pass" for i, s in status.items() if i != slow_index),
              f"the summary reports the cancelled task missing and the others passed: {status}")
        note = next(row["message"] for row in rows if int(row["index"]) == slow_index)
        check("CANCELLED" in note and f"task-{arrays[1]}_3+0.out" in note,
              f"the summary names the cancelled task's log and why it stopped: {note}")
        check(all(row["node"] and row["slurm_job"].split("_")[0] in arrays
                  for row in rows if row["status"] == "pass"),
              "each result names its node and array task")
        finished = {row["id"]: os.path.getmtime(os.path.join(out, "results", row["id"] + ".json"))
                    for row in rows if row["status"] == "pass"}

        # Submitted again: only the missing task runs.
        r = run([exe, "campaign", campaign, "-o", out, "--slurm", "--max-parallel", "1"],
                env=env, cwd=work)
        check(r.returncode == 0 and "(1 task" in r.stdout,
              "the re-submission submits only the missing task: " + r.stdout.splitlines()[0])
        arrays2, summary2 = job_ids(r.stdout)
        tasks = tasks_of(c, arrays2, base=3)
        states = wait_all(c, [summary2])
        check(tasks == {slow_index: ("COMPLETED", 0)},
              f"the array of the re-submission is task {slow_index} alone: {tasks}")
        check(list(states[summary2].values())[0] == ("COMPLETED", 0), "the summary step passed")
        rows = summary_rows(out)
        check(len(rows) == 4 and all(row["status"] == "pass" for row in rows),
              "the summary now has every task passed")
        check(all(os.path.getmtime(os.path.join(out, "results", i + ".json")) == m
                  for i, m in finished.items()),
              "the tasks that had finished were not run again")
        # Every image of every task (zeroset's, POV-Ray's as the report shows them, the
        # difference maps), not the HTML reports, which hold the times, nor POV-Ray's own files
        # (*.raw.png), which hold its render date.
        for row in rows:
            folder = os.path.join(local, "campaign", "tasks", row["id"])
            images = sorted(n for n in os.listdir(folder)
                            if n.endswith(".png") and not n.endswith(".raw.png"))
            same = [n for n in images
                    if same_bytes(os.path.join(folder, n), os.path.join(out, "tasks", row["id"], n))]
            check(images and same == images,
                  f"{row['id']}: all {len(images)} images byte-identical to the local campaign"
                  + ("" if same == images else f" (differ: {sorted(set(images) - set(same))})"))
        r = run([exe, "campaign", campaign, "-o", out, "--slurm"], env=env, cwd=work)
        check(r.returncode == 0 and "nothing to submit" in r.stdout,
              "a third submission has nothing to submit")
    for pid in c.pids.values():
        check(not os.path.exists(f"/proc/{pid}") or
              open(f"/proc/{pid}/stat").read().split()[2] == "Z", f"daemon {pid} stopped")
    print("FAILED: " + "; ".join(failures) if failures else "all checks passed", flush=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
