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


def _parent_of_a_sleeper(sup, tmp_path, own_session=False, deaf=False):
    """Starts a child that starts a 60 s sleeper (in a session of its own with own_session; the child ignoring
    SIGINT and SIGTERM with deaf): the child and the sleeper's pid."""
    pid_file = tmp_path / "sleeper.pid"
    script = (
        "import signal, subprocess, sys, time\n"
        + (
            "signal.signal(signal.SIGINT, signal.SIG_IGN)\nsignal.signal(signal.SIGTERM, signal.SIG_IGN)\n"
            if deaf
            else ""
        )
        + "p = subprocess.Popen([sys.executable, '-c', 'import time; time.sleep(60)'], start_new_session=%r)\n"
        % own_session
        + "open(%r, 'w').write(str(p.pid))\ntime.sleep(60)\n" % str(pid_file)
    )
    child = sup.start("parent", [sys.executable, "-c", script])
    deadline = time.time() + 10
    while not pid_file.exists() or not pid_file.read_text():
        assert time.time() < deadline
        time.sleep(0.05)
    return child, int(pid_file.read_text())


def test_stop_all_kills_grandchildren(tmp_path):
    sup = Supervisor(log_dir=str(tmp_path))
    child, grandchild = _parent_of_a_sleeper(sup, tmp_path)
    sup.stop_all(timeout=2.0)
    assert not _group_alive(child.process.pid)
    assert not _running(grandchild)


def test_stop_all_stops_what_a_child_started_in_a_session_of_its_own(tmp_path):
    # roslaunch starts roscore's rosmaster with setsid: not in roscore's process group. A roscore killed before it
    # stops its master (here: a child deaf to SIGINT and SIGTERM, so SIGKILLed) must not leave the master behind.
    sup = Supervisor(log_dir=str(tmp_path))
    child, master = _parent_of_a_sleeper(sup, tmp_path, own_session=True, deaf=True)
    sup.stop_all(timeout=0.5)
    assert not _group_alive(child.process.pid)
    assert not _running(master), "what the child started in a session of its own outlived it"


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


def test_evaluate_stops_a_run_with_sigint_so_it_can_clean_up(tmp_path):
    # evaluate interrupted (Ctrl-C, SIGTERM, a run past its time): the run gets SIGINT first, as from a
    # terminal, so that bringup shuts its nodes down; a SIGKILL would leave them running as orphans.
    import subprocess

    from swipebot_bringup.batch import stop_run

    done = tmp_path / "cleaned_up"
    script = (
        "import signal, sys, time\n"
        "def bye(*_):\n"
        "    open(%r, 'w').write('ok')\n"
        "    sys.exit(0)\n"
        "signal.signal(signal.SIGINT, bye)\n"
        "print('ready', flush=True)\n"
        "time.sleep(60)\n" % str(done)
    )
    proc = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
    assert proc.stdout.readline().strip() == "ready"
    t0 = time.time()
    assert stop_run(proc, grace=10.0) == 0
    assert done.read_text() == "ok"
    assert time.time() - t0 < 10.0
    # a run that ignores SIGINT is still stopped (SIGTERM)
    stubborn = subprocess.Popen(
        [
            sys.executable,
            "-c",
            "import signal, time; signal.signal(signal.SIGINT, signal.SIG_IGN); print('r', flush=True); time.sleep(60)",
        ],
        stdout=subprocess.PIPE,
        text=True,
    )
    stubborn.stdout.readline()
    assert stop_run(stubborn, grace=0.5) != 0


def test_sigterm_stops_evaluate_even_when_started_in_the_background():
    # A shell starts background jobs (`evaluate ... &`, nohup) with SIGINT ignored; SIGTERM must still
    # raise KeyboardInterrupt in evaluate (which stops the current run), not be ignored with it.
    import subprocess

    script = (
        "import signal, os, time\n"
        "signal.signal(signal.SIGINT, signal.SIG_IGN)\n"
        "from swipebot_bringup.batch import stop_on_sigterm\n"
        "stop_on_sigterm()\n"
        "try:\n"
        "    os.kill(os.getpid(), signal.SIGTERM)\n"
        "    time.sleep(10)\n"
        "except KeyboardInterrupt:\n"
        "    print('stopped', flush=True)\n"
    )
    t0 = time.time()
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=30)
    assert out.stdout.strip() == "stopped", out.stderr
    assert time.time() - t0 < 8.0
