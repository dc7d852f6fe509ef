"""Running the `zeroset` executable: finding it, streaming its progress, cancelling it.

Plain Python (no bpy), so the tests can drive it with a fake executable.
"""

import os
import selectors
import shutil
import subprocess


class ZerosetError(Exception):
    """A failure to report in Blender as an error (never a silent black frame)."""


def find_executable(preferred=""):
    """The zeroset executable: the add-on preference when set, else the first `zeroset` on PATH."""
    if preferred:
        path = os.path.abspath(os.path.expanduser(preferred))
        if not (os.path.isfile(path) and os.access(path, os.X_OK)):
            raise ZerosetError(f"the zeroset executable set in the add-on's preferences, "
                               f"'{preferred}', does not exist or is not executable")
        return path
    found = shutil.which("zeroset")
    if not found:
        raise ZerosetError("no 'zeroset' executable on PATH: install zeroset (cmake --install) or "
                           "set its path in Edit > Preferences > Add-ons > zeroset")
    return found


def run(args, on_progress=None, should_stop=None, poll_seconds=0.1):
    """Runs args; `progress DONE TOTAL` lines on stderr go to on_progress(done, total), any other
    line is kept for the error message. should_stop() is polled while it runs; when it returns
    True the process is killed and None is returned. Returns the list of other stderr lines;
    raises ZerosetError when the process fails."""
    try:
        proc = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                                stdin=subprocess.DEVNULL)
    except OSError as e:
        raise ZerosetError(f"cannot start {args[0]}: {e.strerror}") from e
    lines, pending = [], b""
    sel = selectors.DefaultSelector()
    sel.register(proc.stderr, selectors.EVENT_READ)
    try:
        while True:
            if should_stop and should_stop():
                proc.kill()
                proc.wait()
                return None
            if not sel.select(poll_seconds):
                continue
            chunk = os.read(proc.stderr.fileno(), 65536)
            if not chunk:
                break
            pending += chunk
            *complete, pending = pending.split(b"\n")
            for raw in complete:
                line = raw.decode("utf-8", "replace").rstrip("\r")
                parts = line.split()
                if len(parts) == 3 and parts[0] == "progress" and parts[1].isdigit() \
                        and parts[2].isdigit():
                    if on_progress:
                        on_progress(int(parts[1]), int(parts[2]))
                elif line:
                    lines.append(line)
        if pending.strip():
            lines.append(pending.decode("utf-8", "replace"))
        rc = proc.wait()
    finally:
        sel.close()
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        proc.stderr.close()
    if rc != 0:
        errors = [ln for ln in lines if "error" in ln] or lines
        detail = "; ".join(errors[-3:]) if errors else f"exit status {rc}"
        raise ZerosetError(f"zeroset failed: {detail}")
    return lines
