"""Start, watch and stop a set of child processes (ROS-free).

Each child runs in its own process group so that stopping it also stops what
it spawned (rosrun wrappers, roscore's rosmaster and rosout). ``stop_all``
sends SIGINT (ROS nodes shut down cleanly on it), then SIGTERM, then SIGKILL,
in reverse start order, and waits for every group to be gone: no orphans.
"""

from __future__ import annotations

import dataclasses
import os
import signal
import subprocess
import time
from collections.abc import Sequence


@dataclasses.dataclass
class Child:
    name: str
    cmd: list[str]
    process: subprocess.Popen
    log_path: str | None
    required: bool = True
    restarts: int = 0

    @property
    def returncode(self) -> int | None:
        return self.process.poll()


class ChildDied(RuntimeError):
    """A required child exited; the message names it and its exit code."""

    def __init__(self, child: Child):
        self.child = child
        rc = child.returncode
        how = "was killed by signal %d" % -rc if rc is not None and rc < 0 else "exited with code %s" % rc
        tail = ""
        if child.log_path and os.path.exists(child.log_path):
            with open(child.log_path, errors="replace") as f:
                lines = f.readlines()[-8:]
            tail = "\n  last output (%s):\n    %s" % (child.log_path, "    ".join(lines))
        super().__init__("process '%s' %s%s" % (child.name, how, tail))


class Supervisor:
    def __init__(self, log_dir: str | None = None, env: dict[str, str] | None = None):
        self.log_dir = log_dir
        self.env = dict(os.environ if env is None else env)
        self.children: list[Child] = []
        if log_dir:
            os.makedirs(log_dir, exist_ok=True)

    def start(self, name: str, cmd: Sequence[str], required: bool = True) -> Child:
        log_path = os.path.join(self.log_dir, name + ".log") if self.log_dir else None
        out = open(log_path, "w") if log_path else subprocess.DEVNULL  # noqa: SIM115 (closed with the child)
        process = subprocess.Popen(
            list(cmd),
            stdout=out,
            stderr=subprocess.STDOUT,
            stdin=subprocess.DEVNULL,
            env=self.env,
            start_new_session=True,
        )
        if log_path:
            out.close()  # the child holds its own descriptor
        child = Child(name, list(cmd), process, log_path, required)
        self.children.append(child)
        return child

    def check(self) -> None:
        """Raise ChildDied for the first required child that has exited."""
        for child in self.children:
            if child.required and child.returncode is not None:
                raise ChildDied(child)

    def dead(self) -> list[Child]:
        return [c for c in self.children if c.returncode is not None]

    def stop(self, child: Child, timeout: float = 5.0) -> None:
        for sig, wait in ((signal.SIGINT, timeout), (signal.SIGTERM, 2.0), (signal.SIGKILL, 2.0)):
            if not _group_alive(child.process.pid):
                break
            try:
                os.killpg(child.process.pid, sig)
            except ProcessLookupError:
                break
            deadline = time.monotonic() + wait
            while time.monotonic() < deadline and _group_alive(child.process.pid):
                child.process.poll()
                time.sleep(0.05)
        child.process.poll()

    def stop_all(self, timeout: float = 5.0) -> None:
        for child in reversed(self.children):
            self.stop(child, timeout)

    def __enter__(self) -> Supervisor:
        return self

    def __exit__(self, *exc) -> None:
        self.stop_all()


def _group_alive(pgid: int) -> bool:
    """True while any non-zombie process of the group exists."""
    return _group_has_live_member(pgid)


def _group_has_live_member(pgid: int) -> bool:
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open("/proc/%s/stat" % entry) as f:
                fields = f.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        # fields[0] = state, fields[2] = pgrp
        if int(fields[2]) == pgid and fields[0] != "Z":
            return True
    return False
