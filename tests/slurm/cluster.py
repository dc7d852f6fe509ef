"""A throw-away one-node Slurm cluster for tests (Python 3, standard library only).

    from cluster import OneNodeCluster
    with OneNodeCluster("/tmp/some-dir") as c:          # started and idle here, or an exception
        jobid = c.sbatch(["--array=0-3", "--wrap", "true"], cwd="/tmp/some-dir")
        print(c.wait_job(jobid, timeout=60))            # {0: ('COMPLETED', 0), 1: ..., 3: ...}
    # both daemons are stopped here, also when the block raised

What it does: writes a slurm.conf into a fresh folder under `workdir` (a new state folder every
time: a stale one would bring back the jobs of an earlier run), starts slurmctld and slurmd in the
foreground (-D) as child processes of this one, and waits until the node is idle. Everything the
daemons write goes to that folder: slurmctld.log / slurmd.log (their LogFile) and slurmctld.out /
slurmd.out (their stdout and stderr). When something goes wrong, the exception's message ends
with the tail of those files, so a test that fails shows why. stop() (also on leaving the with
block, however) cancels the jobs still there and ends the daemons by their PIDs.

Timing on a 2-core VM: start ~0.15-1.1 s, stop ~0.1-0.25 s. slurmctld starts the next job (or the
next wave of array tasks) about once a second, and the first job after start ~2 s after its
submission: an array of `true` tasks takes ~1 s per task at %1, ~0.5 s at %2. `sbatch --wait`
adds its own polling on top (it looks first after 2 s, then less often).

Made for Debian 12's slurm-wlm 22.05 as installed by .ci/setup.sh: no munge (auth/none and
cred/none), no cgroups (proctrack/linuxproc, task/none), no accounting (so no sacct: finished jobs
are looked up with `scontrol show job`, which keeps them for MinJobAge, 300 s by default). The
daemons listen on the fixed ports 6817 (slurmctld) and 6818 (slurmd), so only one such cluster can
run on a machine at a time (the CMake test holds the RESOURCE_LOCK slurm_ports).
"""

import os
import pwd
import re
import shutil
import signal
import socket
import subprocess
import tempfile
import time

# Job states after which a job (or an array task) never changes again.
TERMINAL_STATES = frozenset({
    "COMPLETED", "FAILED", "CANCELLED", "TIMEOUT", "NODE_FAIL", "OUT_OF_MEMORY", "PREEMPTED",
    "BOOT_FAIL", "DEADLINE",
})

DAEMONS = ("slurmctld", "slurmd")
CLIENTS = ("sinfo", "sbatch", "scontrol", "scancel", "squeue")


class ClusterError(RuntimeError):
    """The cluster could not be started, or a Slurm command failed; the message has the details."""


def _find_binary(name):
    """The path of a Slurm program: PATH first, then the sbin folders (not in a user's PATH)."""
    path = os.environ.get("PATH", "") + os.pathsep + "/usr/sbin:/usr/local/sbin:/sbin"
    return shutil.which(name, path=path)


def port_is_free(port):
    """True if nothing listens on (or holds) the TCP port: we can bind it ourselves. SO_REUSEADDR,
    as Slurm uses it, so a port that only has connections in TIME_WAIT left counts as free."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            s.bind(("0.0.0.0", port))
        except OSError:
            return False
    return True


def _accepts_connections(port):
    """True if something accepts TCP connections on 127.0.0.1:port."""
    try:
        with socket.create_connection(("127.0.0.1", port), timeout=0.5):
            return True
    except OSError:
        return False


def _tail(path, lines=25):
    """The last lines of a text file, or a note that it is missing."""
    try:
        with open(path, errors="replace") as f:
            text = f.read().splitlines()[-lines:]
    except OSError as e:
        return f"  ({e.strerror})"
    return "\n".join("  " + line for line in text) if text else "  (empty)"


def _expand_task_ids(spec):
    """The task ids of an ArrayTaskId field: "3", "3-5", "0-7:2", "1,3-5" and any of these with a
    "%N" limit at the end ("3-5%1", which is how the pending tasks of an array appear)."""
    spec = spec.split("%", 1)[0]
    ids = []
    for part in spec.split(","):
        step = 1
        if ":" in part:
            part, step_text = part.split(":", 1)
            step = int(step_text)
        if "-" in part:
            first, last = part.split("-", 1)
            ids.extend(range(int(first), int(last) + 1, step))
        else:
            ids.append(int(part))
    return ids


def _field(record, key):
    """The value of `Key=value` in one line of `scontrol show job -o`, or None. Fields are separated
    by spaces; the ones read here (JobState, ExitCode, ArrayTaskId) never contain a space."""
    m = re.search(r"(?:^|\s)" + re.escape(key) + r"=(\S*)", record)
    return m.group(1) if m else None


class OneNodeCluster:
    """slurmctld + slurmd on this machine, one node, one partition ("debug"); a context manager.

    workdir        an existing or new folder; each cluster gets a fresh sub-folder of it (`self.dir`)
    start_timeout  seconds to wait for the node to become idle
    stop_timeout   seconds to wait after SIGTERM before SIGKILL
    """

    CTLD_PORT = 6817
    SLURMD_PORT = 6818

    def __init__(self, workdir, start_timeout=30.0, stop_timeout=5.0, extra_conf=()):
        self.workdir = os.path.abspath(workdir)
        self.extra_conf = list(extra_conf)  # more slurm.conf lines, e.g. "MaxArraySize=3"
        self.start_timeout = start_timeout
        self.stop_timeout = stop_timeout
        self.dir = None            # the cluster's own folder, set by start()
        self.conf = None           # its slurm.conf
        self.node = None           # the node name (from `slurmd -C`)
        self.env = None            # os.environ plus SLURM_CONF
        self.pids = {}             # daemon name -> pid, kept after stop() for checks
        self.start_seconds = None  # how long start() took, up to the idle node
        self.stop_seconds = None   # how long stop() took
        self._procs = {}           # daemon name -> Popen, while running
        self._outputs = []         # the daemons' stdout/stderr files, closed by stop()
        self._bins = {}
        self._short_spool = None   # a SlurmdSpoolDir in /tmp, if self.dir is too deep for it
        self.leftovers_killed = []  # PIDs stop() had to SIGKILL after the daemons (see there)

    # ---- starting and stopping ------------------------------------------------------------------

    def __enter__(self):
        self.start()
        return self

    def __exit__(self, exc_type, exc, tb):
        self.stop()
        return False  # never swallow the exception

    def start(self):
        """Write the configuration, start both daemons, wait until the node is idle. On any failure
        the daemons already started are stopped again and ClusterError is raised."""
        if self._procs:
            raise ClusterError("cluster already started")
        t0 = time.monotonic()
        self._check_prerequisites()
        os.makedirs(self.workdir, exist_ok=True)
        self.dir = tempfile.mkdtemp(prefix="slurm-", dir=self.workdir)
        self.conf = self._write_conf()
        self.env = dict(os.environ, SLURM_CONF=self.conf)
        try:
            for name in DAEMONS:
                self._launch(name)
            self._wait_idle()
        except BaseException:
            self.stop()
            raise
        self.start_seconds = time.monotonic() - t0

    def stop(self):
        """Cancel the jobs still there, then stop both daemons by their PIDs: SIGTERM, then SIGKILL
        after stop_timeout seconds; wait for them. Safe to call more than once, and when start()
        failed halfway."""
        t0 = time.monotonic()
        if self.running:
            self._cancel_all_jobs()
        procs, self._procs = self._procs, {}
        # slurmd first: slurmctld would otherwise briefly see its node go away.
        for name in reversed(DAEMONS):
            p = procs.get(name)
            if p is not None and p.poll() is None:
                p.terminate()
        deadline = time.monotonic() + self.stop_timeout
        for p in procs.values():
            try:
                p.wait(timeout=max(0.0, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
        for f in self._outputs:
            f.close()
        self._outputs = []
        if procs:
            self.leftovers_killed = self._kill_leftovers()
            self.stop_seconds = time.monotonic() - t0
        if self._short_spool is not None:
            shutil.rmtree(self._short_spool, ignore_errors=True)
            self._short_spool = None

    def _cancel_all_jobs(self):
        """A job's slurmstepd (and the job under it) outlives slurmd by design, so jobs still
        pending or running are cancelled first, and waited for (up to stop_timeout seconds)."""
        def queued():
            r = subprocess.run([self._bins["squeue"], "-h", "-o", "%i"], env=self.env,
                               capture_output=True, text=True, timeout=30)
            return r.returncode == 0 and bool(r.stdout.strip())
        try:
            if not queued():
                return
            user = pwd.getpwuid(os.geteuid()).pw_name
            subprocess.run([self._bins["scancel"], "--quiet", "--user", user], env=self.env,
                           capture_output=True, timeout=30)
            deadline = time.monotonic() + self.stop_timeout
            while queued() and time.monotonic() < deadline:
                time.sleep(0.1)
        except (OSError, subprocess.SubprocessError):
            pass  # the daemons are stopped anyway; _kill_leftovers() sweeps what is left

    def _kill_leftovers(self):
        """SIGKILL every process that still has this cluster's SLURM_CONF in its environment: a
        slurmstepd or a job that the cancel did not reach (slurmd passes its environment on to
        slurmstepd, and the jobs get the submitter's, which has SLURM_CONF from self.env). Returns
        their PIDs. Processes of other users are skipped when we may not read their environment."""
        marker = ("SLURM_CONF=" + self.conf).encode()
        killed = []
        for entry in os.listdir("/proc"):
            if not entry.isdigit() or int(entry) == os.getpid():
                continue
            try:
                with open(f"/proc/{entry}/environ", "rb") as f:
                    if marker not in f.read().split(b"\0"):
                        continue
                os.kill(int(entry), signal.SIGKILL)
                killed.append(int(entry))
            except OSError:
                continue
        return killed

    @property
    def running(self):
        return bool(self._procs) and all(p.poll() is None for p in self._procs.values())

    def _check_prerequisites(self):
        missing = []
        for name in DAEMONS + CLIENTS:
            self._bins[name] = _find_binary(name)
            if self._bins[name] is None:
                missing.append(name)
        if missing:
            raise ClusterError(
                "Slurm programs not found: " + " ".join(missing) +
                " (install slurmctld slurmd slurm-client, see .ci/setup.sh)")
        busy = [p for p in (self.CTLD_PORT, self.SLURMD_PORT) if not port_is_free(p)]
        if busy:
            raise ClusterError(
                "TCP port(s) " + ", ".join(map(str, busy)) + " in use: another slurmctld/slurmd "
                "(or a leftover of an earlier test) is running here; see `ss -ltnp`")

    def _write_conf(self):
        """slurm.conf for this folder. The node line is what `slurmd -C` reports (CPUs, sockets,
        memory differ between machines); a node that claims more than it has would be DRAINED."""
        probe = subprocess.run([self._bins["slurmd"], "-C"], capture_output=True, text=True,
                               timeout=30)
        node_line = probe.stdout.splitlines()[0] if probe.stdout else ""
        if probe.returncode != 0 or not node_line.startswith("NodeName="):
            raise ClusterError(f"`slurmd -C` failed (exit {probe.returncode}):\n"
                               f"{probe.stdout}{probe.stderr}")
        self.node = node_line.split()[0].split("=", 1)[1]
        # Jobs run as the user who submits them; the daemons run as this user (root in CI).
        user = pwd.getpwuid(os.geteuid()).pw_name
        d = self.dir
        os.makedirs(os.path.join(d, "state"))
        # Each job step's slurmstepd listens on a Unix socket SlurmdSpoolDir/NODE_JOBID.STEPID,
        # and such a path has at most 107 characters: with a deep workdir the jobs would fail to
        # launch (and be requeued, held, for ever). Then the spool goes to a short folder in /tmp,
        # removed by stop().
        spool = os.path.join(d, "spool")
        if len(spool) + len(self.node) + 24 > 107:
            spool = self._short_spool = tempfile.mkdtemp(prefix="slurmd-spool-")
        else:
            os.makedirs(spool)
        lines = [
            "ClusterName=ci",
            f"SlurmctldHost={self.node}(127.0.0.1)",
            f"SlurmctldPort={self.CTLD_PORT}",
            f"SlurmdPort={self.SLURMD_PORT}",
            f"SlurmUser={user}",
            f"SlurmdUser={user}",
            # No munge: Debian's 22.05 has these two "none" plugins.
            "AuthType=auth/none",
            "CredType=cred/none",
            f"StateSaveLocation={d}/state",
            f"SlurmdSpoolDir={spool}",
            f"SlurmctldPidFile={d}/slurmctld.pid",
            f"SlurmdPidFile={d}/slurmd.pid",
            f"SlurmctldLogFile={d}/slurmctld.log",
            f"SlurmdLogFile={d}/slurmd.log",
            # No cgroups needed (containers often have none to give).
            "ProctrackType=proctrack/linuxproc",
            "TaskPlugin=task/none",
            "SelectType=select/cons_tres",
            "SelectTypeParameters=CR_Core",
            # Schedule at once: without this a wave of array tasks waits about 3 s.
            "SchedulerParameters=batch_sched_delay=0,sched_min_interval=0",
            "ReturnToService=2",
            "MpiDefault=none",
            "MailProg=/bin/true",
            "JobAcctGatherType=jobacct_gather/none",
            "AccountingStorageType=accounting_storage/none",
            f"{node_line} NodeAddr=127.0.0.1 State=UNKNOWN",
            "PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP",
        ] + self.extra_conf
        conf = os.path.join(d, "slurm.conf")
        with open(conf, "w") as f:
            f.write("# Written by tests/slurm/cluster.py for one test run.\n")
            f.write("\n".join(lines) + "\n")
        return conf

    def _launch(self, name):
        out = open(os.path.join(self.dir, name + ".out"), "w")
        self._outputs.append(out)
        args = [self._bins[name], "-D", "-f", self.conf]
        if name == "slurmd":
            args += ["-N", self.node]
        # A session of their own: a Ctrl-C in the terminal reaches this process, whose stop() then
        # ends the daemons in order, rather than hitting them directly.
        p = subprocess.Popen(args, stdin=subprocess.DEVNULL, stdout=out, stderr=subprocess.STDOUT,
                             env=self.env, cwd=self.dir, start_new_session=True)
        self._procs[name] = p
        self.pids[name] = p.pid

    def _wait_idle(self):
        deadline = time.monotonic() + self.start_timeout
        state = ""
        listening = False  # probed until it is (each probe is an error line in slurmctld.log)
        while True:
            for name, p in self._procs.items():
                if p.poll() is not None:
                    raise ClusterError(f"{name} exited with status {p.returncode} while starting"
                                       + self.logs())
            # Ask sinfo only once slurmctld listens: before, sinfo keeps retrying for about 10 s,
            # which would also hide a slurmctld that died at once.
            listening = listening or _accepts_connections(self.CTLD_PORT)
            if listening:
                r = subprocess.run([self._bins["sinfo"], "-h", "-n", self.node, "-o", "%T"],
                                   env=self.env, capture_output=True, text=True, timeout=30)
                state = r.stdout.strip() if r.returncode == 0 else r.stderr.strip()
                if state == "idle":
                    return
            else:
                state = "slurmctld not listening yet"
            if time.monotonic() > deadline:
                raise ClusterError(f"node {self.node} not idle after {self.start_timeout:g} s "
                                   f"(sinfo: {state!r})" + self.logs())
            time.sleep(0.1)

    def logs(self, lines=25):
        """The tails of the daemons' log and output files, for error messages."""
        if self.dir is None:
            return ""
        parts = []
        for name in ("slurmctld.log", "slurmctld.out", "slurmd.log", "slurmd.out"):
            path = os.path.join(self.dir, name)
            parts.append(f"\n--- {path} (last {lines} lines):\n{_tail(path, lines)}")
        return "".join(parts)

    # ---- using the cluster ----------------------------------------------------------------------

    def run(self, args, check=True, **kw):
        """Run a Slurm command (e.g. ["squeue", "-h"]) against this cluster; returns the
        CompletedProcess, output captured as text unless kw says otherwise. With check (the
        default) a non-zero exit raises ClusterError with the command's output and the daemon logs.
        """
        if self.env is None:
            raise ClusterError("cluster not started")
        kw.setdefault("env", self.env)
        kw.setdefault("text", True)
        if "stdout" not in kw and "stderr" not in kw:
            kw.setdefault("capture_output", True)
        kw.setdefault("timeout", 120)
        args = list(args)
        if args and args[0] in self._bins:
            args[0] = self._bins[args[0]]
        r = subprocess.run(args, **kw)
        if check and r.returncode != 0:
            raise ClusterError(f"{' '.join(map(str, args))} exited with status {r.returncode}\n"
                               f"stdout: {r.stdout}\nstderr: {r.stderr}" + self.logs())
        return r

    def sbatch(self, args, **kw):
        """Submit with `sbatch --parsable ARGS`; returns the job id (a string; for an array, the
        array's job id)."""
        r = self.run(["sbatch", "--parsable"] + list(args), **kw)
        return r.stdout.strip().split(";", 1)[0]

    def job_states(self, jobid):
        """{array task id, or None for a job that is not an array: (state, exit code)} from
        `scontrol show job -o JOBID`. The pending tasks of an array are one record there
        (ArrayTaskId=3-5%1); each of them is reported on its own, as PENDING. The exit code is the
        job's exit status (the first number of ExitCode=0:15; the second, the signal, is dropped).
        Raises ClusterError if Slurm does not know the job (a wrong id, or finished more than
        MinJobAge seconds ago)."""
        r = self.run(["scontrol", "show", "job", "-o", str(jobid)], check=False)
        if r.returncode != 0:
            raise ClusterError(f"scontrol show job {jobid}: {r.stderr.strip() or r.stdout.strip()}")
        states = {}
        for record in r.stdout.splitlines():
            if not record.strip():
                continue
            state = _field(record, "JobState") or "UNKNOWN"
            exit_text = _field(record, "ExitCode") or "0:0"
            exit_code = int(exit_text.split(":", 1)[0])
            tasks = _field(record, "ArrayTaskId")
            if tasks is None:
                states[None] = (state, exit_code)
            else:
                for task in _expand_task_ids(tasks):
                    states[task] = (state, exit_code)
        return states

    def wait_job(self, jobid, timeout=60.0, poll=0.1):
        """Wait until every record of the job (every task of an array) is in a terminal state;
        returns job_states(jobid). Raises TimeoutError (with the states and the logs) otherwise."""
        deadline = time.monotonic() + timeout
        while True:
            states = self.job_states(jobid)
            if states and all(s in TERMINAL_STATES for s, _ in states.values()):
                return states
            if time.monotonic() > deadline:
                raise TimeoutError(f"job {jobid} not finished after {timeout:g} s: {states}"
                                   + self.logs())
            time.sleep(poll)

    def wait_task_state(self, jobid, task, wanted, timeout=30.0, poll=0.05):
        """Wait until one task of an array (task None: a plain job) is in state `wanted`; returns
        job_states(jobid). Raises TimeoutError if it is not, or reaches another terminal state."""
        deadline = time.monotonic() + timeout
        while True:
            states = self.job_states(jobid)
            state = states.get(task, ("UNKNOWN", 0))[0]
            if state == wanted:
                return states
            if state in TERMINAL_STATES or time.monotonic() > deadline:
                raise TimeoutError(f"job {jobid} task {task}: {state}, not {wanted} "
                                   f"(all: {states})" + self.logs())
            time.sleep(poll)
