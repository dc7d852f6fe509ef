#!/usr/bin/env python3
"""Self-test of tests/slurm/cluster.py: starts the one-node cluster, runs a few job arrays through
it (outputs, a dependency, a cancelled task, exit codes), measures the scheduler's overhead per
array task, stops the cluster and checks that nothing of it is left running.

    python3 tests/slurm/selftest.py [--workdir D]     # exit status 0: all checks passed

The overhead numbers are printed as lines starting with "overhead:".
"""

import argparse
import os
import signal
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cluster import ClusterError, OneNodeCluster, port_is_free  # noqa: E402

failures = []


def check(ok, what):
    print(("ok:   " if ok else "FAIL: ") + what, flush=True)
    if not ok:
        failures.append(what)


def read(path):
    try:
        with open(path) as f:
            return f.read()
    except OSError:
        return None


def test_array_and_dependency(c, d):
    """4 tasks, at most 2 at a time, each writing its id; then a job that waits for all of them
    (afterany) and writes a summary of their outputs."""
    os.makedirs(d)
    array = c.sbatch(["--array=0-3%2", "--wrap", "echo $SLURM_ARRAY_TASK_ID > out.$SLURM_ARRAY_TASK_ID"],
                     cwd=d)
    summary = c.sbatch([f"--dependency=afterany:{array}", "--wrap", "cat out.* > summary"], cwd=d)
    after = c.wait_job(summary, timeout=60)
    states = c.wait_job(array, timeout=10)
    check(states == {i: ("COMPLETED", 0) for i in range(4)}, f"array {array}: 4 tasks COMPLETED, exit 0 ({states})")
    check(after == {None: ("COMPLETED", 0)}, f"dependent job {summary}: COMPLETED ({after})")
    for i in range(4):
        check(read(os.path.join(d, f"out.{i}")) == f"{i}\n", f"out.{i} holds {i}")
    text = read(os.path.join(d, "summary"))
    check(text is not None and sorted(text.split()) == ["0", "1", "2", "3"],
          f"summary holds the 4 outputs ({text!r})")


def test_cancel_one_task(c, d):
    """Task 0 runs long and is cancelled while running; tasks 1 and 2 (throttled behind it by %1)
    then run and complete."""
    os.makedirs(d)
    array = c.sbatch(["--array=0-2%1", "--wrap",
                      "if [ $SLURM_ARRAY_TASK_ID = 0 ]; then sleep 30; else sleep 0.2; fi"], cwd=d)
    c.wait_task_state(array, 0, "RUNNING", timeout=30)
    c.run(["scancel", f"{array}_0"])
    states = c.wait_job(array, timeout=60)
    check(states.get(0, ("?",))[0] == "CANCELLED", f"array {array} task 0 CANCELLED ({states.get(0)})")
    check(states.get(1) == ("COMPLETED", 0) and states.get(2) == ("COMPLETED", 0),
          f"array {array} tasks 1 and 2 COMPLETED ({states})")


def test_exit_codes(c, d):
    """`sbatch --wait` on an array returns the highest exit code of its tasks."""
    os.makedirs(d)
    r = c.run(["sbatch", "--wait", "--parsable", "--array=0-2", "--wrap", "exit $SLURM_ARRAY_TASK_ID"],
              cwd=d, check=False)
    array = r.stdout.strip().split(";")[0]
    check(r.returncode == 2, f"sbatch --wait on tasks exiting 0, 1, 2 returns 2 (got {r.returncode})")
    states = c.wait_job(array, timeout=10)
    want = {0: ("COMPLETED", 0), 1: ("FAILED", 1), 2: ("FAILED", 2)}
    check(states == want, f"array {array}: task states and exit codes ({states})")


def measure_overhead(c, d, limit, tasks=8):
    """Seconds per task of an array of `tasks` tasks of `true`, at most `limit` at a time, measured
    twice: (1) the wall time of `sbatch --wait --array=...` (what a user of --wait sees; sbatch
    polls the job itself, first after 2 s and then at longer intervals, so this is rounded up to its
    polling), (2) submitted without --wait and polled every 20 ms with `scontrol show job` (the
    scheduler's own overhead: slurmctld starts the next wave about once a second)."""
    os.makedirs(d, exist_ok=True)
    array = f"--array=0-{tasks - 1}%{limit}"
    t0 = time.monotonic()
    r = c.run(["sbatch", "--wait", "--parsable", array, "--wrap", "true"], cwd=d, check=False)
    waited = time.monotonic() - t0
    check(r.returncode == 0, f"sbatch --wait {array} exits 0 ({r.returncode} {r.stderr.strip()})")
    t0 = time.monotonic()
    jobid = c.sbatch([array, "--wrap", "true"], cwd=d)
    states = c.wait_job(jobid, timeout=120, poll=0.02)
    polled = time.monotonic() - t0
    check(states == {i: ("COMPLETED", 0) for i in range(tasks)}, f"{array}: all COMPLETED")
    print(f"overhead: %{limit}: {tasks} tasks of `true`: sbatch --wait {waited:.2f} s "
          f"({waited / tasks:.3f} s per task); polled {polled:.2f} s ({polled / tasks:.3f} s per task)",
          flush=True)
    return waited / tasks, polled / tasks


def alive(pid):
    """True if the process exists and is not a zombie."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def slurm_processes():
    """(pid, name) of the live slurmctld, slurmd and slurmstepd processes on this machine."""
    found = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                with open(f"/proc/{entry}/comm") as f:
                    name = f.read().strip()
            except OSError:
                continue
            if name in ("slurmctld", "slurmd", "slurmstepd") and alive(int(entry)):
                found.append((int(entry), name))
    return found


def processes_with_conf(conf):
    """PIDs of live processes (jobs, slurmstepd) with SLURM_CONF=conf in their environment."""
    marker = ("SLURM_CONF=" + str(conf)).encode()
    found = []
    for entry in os.listdir("/proc"):
        if entry.isdigit() and int(entry) != os.getpid():
            try:
                with open(f"/proc/{entry}/environ", "rb") as f:
                    if marker in f.read().split(b"\0") and alive(int(entry)):
                        found.append(int(entry))
            except OSError:
                continue
    return found


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--workdir", help="folder for the cluster and the jobs' files (default: a new temporary one)")
    args = ap.parse_args()
    workdir = args.workdir or tempfile.mkdtemp(prefix="slurm-selftest-")
    os.makedirs(workdir, exist_ok=True)

    # ctest's timeout (or a kill) sends SIGTERM: turn it into an exception so that the cluster's
    # __exit__ stops the daemons instead of leaving them holding the ports.
    def on_term(signum, frame):
        raise SystemExit(f"signal {signum}")
    signal.signal(signal.SIGTERM, on_term)

    c = OneNodeCluster(workdir)
    try:
        with c:
            print(f"cluster: {c.dir}, node {c.node}, up and idle in {c.start_seconds:.2f} s "
                  f"(slurmctld pid {c.pids['slurmctld']}, slurmd pid {c.pids['slurmd']})", flush=True)
            jobs = os.path.join(c.dir, "jobs")
            test_array_and_dependency(c, os.path.join(jobs, "array"))
            test_cancel_one_task(c, os.path.join(jobs, "cancel"))
            test_exit_codes(c, os.path.join(jobs, "exit"))
            per1 = measure_overhead(c, os.path.join(jobs, "overhead"), 1)
            per2 = measure_overhead(c, os.path.join(jobs, "overhead"), 2)
            # Leave a running job and a pending one behind: stop() must end them too.
            running = c.sbatch(["--wrap", "sleep 60"], cwd=jobs)
            c.sbatch(["--dependency=afterany:" + running, "--wrap", "sleep 60"], cwd=jobs)
            c.wait_task_state(running, None, "RUNNING", timeout=30)
    except (ClusterError, TimeoutError) as e:
        check(False, f"{type(e).__name__}: {e}")
        per1 = per2 = None

    # After the with block: the daemons must be gone, and the ports free for the next test.
    if c.stop_seconds is not None:
        print(f"cluster: stopped in {c.stop_seconds:.2f} s", flush=True)
    for name, pid in c.pids.items():
        check(not alive(pid), f"{name} (pid {pid}) is gone")
    # A job's slurmstepd ends a moment after its job; give them a second.
    deadline = time.monotonic() + 2
    while slurm_processes() and time.monotonic() < deadline:
        time.sleep(0.1)
    left = slurm_processes()
    check(not left, f"no slurmctld/slurmd/slurmstepd left running ({left})")
    check(not c.leftovers_killed, f"stop() cancelled the jobs left, no process had to be killed "
          f"afterwards ({c.leftovers_killed})")
    check(not processes_with_conf(c.conf), f"no process with SLURM_CONF={c.conf} left "
          f"({processes_with_conf(c.conf)})")
    check(port_is_free(OneNodeCluster.CTLD_PORT) and port_is_free(OneNodeCluster.SLURMD_PORT), "ports 6817 and 6818 free again")

    if per1 is not None and c.start_seconds is not None and c.stop_seconds is not None:
        print(f"overhead: per task, sbatch --wait: {per1[0]:.3f} s at %1, {per2[0]:.3f} s at %2; "
              f"polled: {per1[1]:.3f} s at %1, {per2[1]:.3f} s at %2; "
              f"cluster start {c.start_seconds:.2f} s, stop {c.stop_seconds:.2f} s")
    print(f"{'FAILED: ' + str(len(failures)) + ' check(s)' if failures else 'all checks passed'}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
