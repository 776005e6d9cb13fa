#!/usr/bin/env python3
"""System test: the whole stack on one scenario, simulator in the loop.

Run by rostest (tests/system_*.test): it runs ``bringup`` against rostest's master,
then checks bringup's verdict and its run record (ground truth from the simulator).
Arguments (after rostest's own): --scenario NAME --expect success|failure
[--perception oracle|cnn] [--pushed NAME ...] [--not-pushed NAME ...]
[--feedback too_heavy] [--timeout S]
"""

import argparse
import json
import os
import subprocess
import sys
import unittest

import rostest

PKG = "swipebot"


def parse_args():
    parser = argparse.ArgumentParser()
    parser.add_argument("--scenario", required=True)
    parser.add_argument("--expect", choices=["success", "failure"], required=True)
    parser.add_argument("--perception", default="oracle")
    parser.add_argument("--pushed", nargs="*", default=[])
    parser.add_argument("--not-pushed", nargs="*", default=[])
    parser.add_argument("--feedback", default=None, help="a feedback state the planner must report")
    parser.add_argument("--reason-contains", default=None, help="text the failure reason must contain")
    parser.add_argument("--timeout", type=float, default=240.0)
    args, _ = parser.parse_known_args([a for a in sys.argv[1:] if not a.startswith("__") and ":=" not in a])
    return args


ARGS = parse_args()


class SystemTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        from swipebot_bringup import evaluation as ev

        root = os.environ.get("SWIPEBOT_ROOT", os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
        results = os.environ.get("ROS_TEST_RESULTS_DIR", os.path.join(root, "build", "test_results"))
        cls.out = os.path.join(os.path.dirname(results), "system_runs", "%s-%s" % (ARGS.scenario, ARGS.perception))
        port = os.environ["ROS_MASTER_URI"].rstrip("/").rsplit(":", 1)[1]
        cmd = [
            "rosrun", "swipebot_bringup", "bringup", "--scenario", ARGS.scenario, "--perception", ARGS.perception,
            "--port", port, "--timeout", str(ARGS.timeout), "--wall-timeout", str(ARGS.timeout), "--out", cls.out,
        ]  # fmt: skip
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=ARGS.timeout + 240)
        cls.returncode = proc.returncode
        cls.output = proc.stdout + proc.stderr
        with open(os.path.join(cls.out, "bringup_output.txt"), "w") as f:
            f.write(cls.output)
        path = os.path.join(cls.out, "run.json")
        cls.record = ev.RunRecord.from_dict(json.load(open(path))) if os.path.exists(path) else None
        cls.metrics = ev.metrics(cls.record) if cls.record else None

    def test_verdict(self):
        self.assertIsNotNone(self.record, "no run record; bringup said:\n" + self.output[-3000:])
        if ARGS.expect == "success":
            self.assertEqual(self.returncode, 0, "bringup failed:\n" + self.output[-3000:])
            self.assertTrue(self.record.success)
        else:
            self.assertEqual(self.returncode, 1, "expected a clean goal failure:\n" + self.output[-3000:])
            self.assertFalse(self.record.success)
            self.assertTrue(self.record.reason, "a failure must carry a reason")
            if ARGS.reason_contains:
                self.assertIn(ARGS.reason_contains, self.record.reason)

    def test_pushed_the_right_objects(self):
        self.assertIsNotNone(self.metrics)
        pushed = self.metrics.pushed.split()
        for name in ARGS.pushed:
            self.assertIn(name, pushed, "expected %s to be pushed; pushed: %s" % (name, pushed))
        for name in ARGS.not_pushed:
            self.assertNotIn(name, pushed, "%s must not be pushed; pushed: %s" % (name, pushed))

    def test_no_fragile_contact(self):
        self.assertIsNotNone(self.metrics)
        self.assertEqual(self.metrics.fragile_contacts, 0, [c for c in self.record.contacts if c.fragile][:5])
        self.assertEqual(self.metrics.fragile_moved, 0, "a fragile object was knocked (by an object pushed into it)")

    def test_feedback(self):
        if ARGS.feedback is None:
            return
        self.assertTrue(
            any(ARGS.feedback in f for f in self.record.feedback),
            "expected a '%s' report; feedback: %s" % (ARGS.feedback, self.record.feedback),
        )

    def test_robot_stopped_at_the_end(self):
        self.assertIsNotNone(self.record)
        self.assertGreater(len(self.record.trajectory), 5, "no trajectory recorded")
        moved = self.record.motion_after_end_m
        self.assertIsNotNone(moved, "the robot's pose after the verdict was not recorded")
        self.assertLess(moved, 0.02, "the robot moved %.3f m between 1 s and 2 s after the verdict" % moved)


if __name__ == "__main__":
    rostest.rosrun(PKG, "system_%s_%s" % (ARGS.scenario, ARGS.perception), SystemTest, sys.argv)
