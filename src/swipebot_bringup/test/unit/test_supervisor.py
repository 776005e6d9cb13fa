"""The process supervisor reports a dead child by name and leaves no orphan behind."""

import sys
import time

import pytest

from swipebot_bringup.supervisor import ChildDied, Supervisor, _group_alive


def test_dead_required_child_is_reported_by_name(tmp_path):
    sup = Supervisor(log_dir=str(tmp_path))
    sup.start("crasher", [sys.executable, "-c", "import sys; print('boom'); sys.exit(3)"])
    sup.start("sleeper", [sys.executable, "-c", "import time; time.sleep(60)"])
    deadline = time.time() + 10
    with pytest.raises(ChildDied) as err:
        while time.time() < deadline:
            sup.check()
            time.sleep(0.05)
    assert "process 'crasher' exited with code 3" in str(err.value)
    assert "boom" in str(err.value)
    sup.stop_all()
    assert not sup.dead() or all(c.returncode is not None for c in sup.children)


def test_stop_all_kills_grandchildren(tmp_path):
    pid_file = tmp_path / "grandchild.pid"
    script = (
        "import subprocess, sys, time\n"
        "p = subprocess.Popen([sys.executable, '-c', 'import time; time.sleep(60)'])\n"
        "open(%r, 'w').write(str(p.pid))\n"
        "time.sleep(60)\n" % str(pid_file)
    )
    sup = Supervisor(log_dir=str(tmp_path))
    child = sup.start("parent", [sys.executable, "-c", script])
    deadline = time.time() + 10
    while not pid_file.exists() or not pid_file.read_text():
        assert time.time() < deadline
        time.sleep(0.05)
    grandchild = int(pid_file.read_text())
    sup.stop_all(timeout=2.0)
    assert not _group_alive(child.process.pid)
    assert not _running(grandchild)


def _running(pid):
    """True if pid exists and is not a zombie (orphans are reaped late in containers)."""
    try:
        with open("/proc/%d/stat" % pid) as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except FileNotFoundError:
        return False


def test_optional_child_death_is_not_fatal(tmp_path):
    sup = Supervisor(log_dir=str(tmp_path))
    child = sup.start("viewer", [sys.executable, "-c", "pass"], required=False)
    child.process.wait(timeout=10)
    sup.check()  # no exception
    assert sup.dead() == [child]
