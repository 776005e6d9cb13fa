"""Camera rendering in a second process (ROS-free), so that TinyRenderer (one core) runs in parallel
with physics, LIDAR and publishing on the other core.

The worker builds a mirror World from the same scenario, parameters and seed (identical body ids
and appearance), and for each request applies the main world's snapshot (poses of the robot, its
wheels and the objects at the request's sim time) and renders the robot camera. The main world keeps
stepping meanwhile; the result carries the sim time of its snapshot, i.e. the image shows the world at
that instant (like a real camera's exposure, delivered later). At most one request is in flight.
"""

from __future__ import annotations

import dataclasses
import os
import signal
import socket
import subprocess
import sys
import time
from multiprocessing.connection import Connection

from .world import World


def serve_fd(fd: int) -> None:
    """Entry of a worker process: serve requests on the socket fd (the first message is the world)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C reaches the process group: the parent decides
    conn = Connection(fd)
    try:
        scenario, params, seed = conn.recv()
    except EOFError:
        return
    _serve(conn, scenario, params, seed)


def _serve(conn, scenario, params, seed) -> None:
    world = World(scenario, dataclasses.replace(params, gui=False), seed)
    conn.send("ready")
    try:
        while True:
            msg = conn.recv()
            if msg[0] == "render":
                _, stamp, snapshot = msg
                world.apply_snapshot(snapshot)
                conn.send((stamp,) + world.render_robot_camera())
            elif msg[0] == "load":
                world.load(msg[1], msg[2])
            elif msg[0] == "appearance":
                world.randomize_appearance(msg[1])
            elif msg[0] == "cpu":
                conn.send(time.process_time())
            else:  # "close"
                break
    except (EOFError, OSError, KeyboardInterrupt):
        pass
    finally:
        world.close()


class _Worker:
    """One mirror-world process: a fresh interpreter (not multiprocessing's spawn, which would re-run
    the ROS node's main script) talking pickles over a socket pair."""

    def __init__(self, world: World, seed: int):
        ours, theirs = socket.socketpair()
        env = dict(os.environ, PYTHONPATH=os.pathsep.join(p for p in sys.path if p))
        code = "import sys; from swipebot_sim.render_worker import serve_fd; serve_fd(int(sys.argv[1]))"
        self.process = subprocess.Popen(
            [sys.executable, "-c", code, str(theirs.fileno())], pass_fds=(theirs.fileno(),), env=env, close_fds=True
        )
        theirs.close()
        self.conn = Connection(ours.detach())
        self.conn.send((world.scenario, world.params, seed))

    def wait_ready(self) -> None:
        if not self.conn.poll(60.0) or self.conn.recv() != "ready":
            self.process.terminate()
            raise RuntimeError("a camera worker process did not start")

    def close(self) -> None:
        try:
            self.conn.send(("close",))
        except OSError:
            pass
        try:
            self.process.wait(timeout=5.0)
        except subprocess.TimeoutExpired:
            self.process.terminate()
            self.process.wait()
        self.conn.close()


class CameraWorker:
    """Asynchronous robot-camera renders of a World by a pool of worker processes (see the module
    docstring). Requests go round-robin; results come back in request order; at most one request per
    worker is in flight."""

    def __init__(self, world: World, seed: int = 0, workers: int = 1):
        if workers < 1:
            raise ValueError("camera workers: expected >= 1, got %r" % workers)
        self.world = world
        self.workers = [_Worker(world, seed) for _ in range(workers)]
        for w in self.workers:
            w.wait_ready()
        self.in_flight: list[_Worker] = []  # oldest first
        self.next = 0

    @property
    def full(self) -> bool:
        return len(self.in_flight) == len(self.workers)

    def request(self) -> None:
        """Render the world as it is now (when not full: poll(block=True) first)."""
        assert not self.full, "every worker is busy"
        w = self.workers[self.next]
        self.next = (self.next + 1) % len(self.workers)
        w.conn.send(("render", self.world.time, self.world.snapshot()))
        self.in_flight.append(w)

    def poll(self, block: bool = False):
        """(stamp, rgb, depth_m, labels) of the oldest request when it is done, else None."""
        if not self.in_flight or (not block and not self.in_flight[0].conn.poll()):
            return None
        return self.in_flight.pop(0).conn.recv()

    def drain(self) -> None:
        """Drop every pending render."""
        while self.in_flight:
            self.poll(block=True)

    def _broadcast(self, msg) -> None:
        self.drain()
        for w in self.workers:
            w.conn.send(msg)

    def load(self, scenario, seed: int) -> None:
        """Mirror World.load (pending renders are dropped)."""
        self._broadcast(("load", scenario, seed))

    def randomize_appearance(self, seed: int) -> None:
        self._broadcast(("appearance", seed))

    def cpu_seconds(self) -> list[float]:
        """CPU time each worker process has used so far (benchmarks)."""
        self._broadcast(("cpu",))
        return [w.conn.recv() for w in self.workers]

    def close(self) -> None:
        self.drain()
        for w in self.workers:
            w.close()
