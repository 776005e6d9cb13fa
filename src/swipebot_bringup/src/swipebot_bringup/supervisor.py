"""Start, watch and stop a set of child processes (ROS-free).

Each child runs in its own process group so that stopping it also stops what
it spawned (rosrun wrappers). ``stop_all`` sends SIGINT (ROS nodes shut down
cleanly on it), then SIGTERM, then SIGKILL, in reverse start order, and waits
for every group to be gone. What a child started in a session of its own
(roslaunch starts roscore's rosmaster and rosout with ``setsid``) is not in its
group: it is collected before the signals and stopped the same way once the
group is gone, so that a roscore killed before it stopped its master leaves no
orphan rosmaster.
"""

from __future__ import annotations

import dataclasses
import os
import signal
import subprocess
import time
from collections.abc import Callable, Sequence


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
        spawned = _descendants(child.process.pid)  # before the signals: once their parent is gone, init adopts them

        def group_alive() -> bool:
            child.process.poll()  # reaped, the leader no longer counts
            return _group_alive(child.process.pid)

        _signal_until_gone(lambda sig: os.killpg(child.process.pid, sig), group_alive, timeout)
        child.process.poll()
        for pid, started in spawned:  # those in sessions of their own; the group's are gone with it
            _signal_until_gone(
                lambda sig, pid=pid: os.kill(pid, sig),
                lambda pid=pid, started=started: _same_live_process(pid, started),
                2.0,
            )

    def stop_all(self, timeout: float = 5.0) -> None:
        for child in reversed(self.children):
            self.stop(child, timeout)

    def __enter__(self) -> Supervisor:
        return self

    def __exit__(self, *exc) -> None:
        self.stop_all()


def _signal_until_gone(send: Callable[[int], None], alive: Callable[[], bool], first_wait: float) -> None:
    """SIGINT, then SIGTERM, then SIGKILL through send, each while alive() holds, waiting first_wait s after the
    first and 2 s after the others for it to stop holding."""
    for sig, wait in ((signal.SIGINT, first_wait), (signal.SIGTERM, 2.0), (signal.SIGKILL, 2.0)):
        if not alive():
            return
        try:
            send(sig)
        except ProcessLookupError:
            return
        deadline = time.monotonic() + wait
        while time.monotonic() < deadline and alive():
            time.sleep(0.05)


def _proc_stat(pid: int) -> list[str] | None:
    """The fields of /proc/pid/stat after the command name (fields[0] = state, [1] = ppid, [2] = pgrp, [19] =
    start time in clock ticks), None when there is no such process."""
    try:
        with open("/proc/%d/stat" % pid) as f:
            return f.read().rsplit(")", 1)[1].split()
    except (OSError, IndexError):
        return None


def _descendants(pid: int) -> list[tuple[int, str]]:
    """The live descendants of pid (by parent pid, whatever their process group or session), each with its start
    time, so that a pid reused later is not taken for it."""
    children: dict[int, list[int]] = {}
    started: dict[int, str] = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        fields = _proc_stat(int(entry))
        if fields is None or len(fields) < 20 or fields[0] == "Z":
            continue
        children.setdefault(int(fields[1]), []).append(int(entry))
        started[int(entry)] = fields[19]
    out: list[tuple[int, str]] = []
    todo = list(children.get(pid, []))
    while todo:
        p = todo.pop()
        out.append((p, started[p]))
        todo.extend(children.get(p, []))
    return out


def _same_live_process(pid: int, started: str) -> bool:
    """True while pid is the process that started at started and is not a zombie."""
    fields = _proc_stat(pid)
    return fields is not None and len(fields) >= 20 and fields[0] != "Z" and fields[19] == started


def _group_alive(pgid: int) -> bool:
    """True while any non-zombie process of the group exists."""
    return _group_has_live_member(pgid)


def _group_has_live_member(pgid: int) -> bool:
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        fields = _proc_stat(int(entry))
        if fields is not None and int(fields[2]) == pgid and fields[0] != "Z":
            return True
    return False
