#!/usr/bin/env python3
"""Run every SwipeBot test and print one summary line: ``N passed, N failed``.

Stages (each writes JUnit XML under <build>/test_results/, which is then read):
  lint     clang-format --dry-run, ruff, catkin_lint          (--lint)
  catkin   every gtest and rostest registered in a package's CMakeLists.txt
           (make tests, then make run_tests_<package> for each package)
  pytest   every package's ROS-free unit tests (src/*/test/unit) and tests/unit
  system   the stack package's rostests, tests/system_*.test (simulator in the loop;
           make run_tests_swipebot)

Exit status: 0 when at least one test ran and none failed, 1 otherwise.
Run from the environment of tools/env.sh (the Makefile does this).
"""

import argparse
import glob
import os
import shutil
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def parse_args(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build-dir", default=os.environ.get("BUILD_DIR", os.path.join(ROOT, "build")))
    parser.add_argument("--package", action="append", default=[], help="only this package's tests (repeatable)")
    parser.add_argument("--lint", action="store_true", help="also run the lint stage")
    parser.add_argument("--no-system", action="store_true", help="skip the system tests in tests/")
    parser.add_argument("--only", choices=["lint", "catkin", "pytest", "system"], action="append", default=[])
    parser.add_argument("-k", dest="keyword", help="pytest -k expression (pytest stage only)")
    return parser.parse_args(argv)


def run(cmd, log_path, timeout=None, cwd=ROOT):
    """Run a command, tee-less: output to a log file; returns (rc, seconds)."""
    start = time.time()
    with open(log_path, "w") as log:
        log.write("$ %s\n" % " ".join(cmd))
        log.flush()
        try:
            rc = subprocess.call(cmd, stdout=log, stderr=subprocess.STDOUT, cwd=cwd, timeout=timeout)
        except subprocess.TimeoutExpired:
            log.write("\nTIMEOUT after %s s\n" % timeout)
            rc = 124
    return rc, time.time() - start


def write_result(path, suite, name, failure=None, seconds=0.0):
    """A one-testcase JUnit file (for stages that are not test runners themselves)."""
    testsuite = ET.Element("testsuite", name=suite, tests="1", failures="1" if failure else "0", errors="0")
    case = ET.SubElement(testsuite, "testcase", classname=suite, name=name, time="%.3f" % seconds)
    if failure:
        ET.SubElement(case, "failure", message=failure[:200]).text = failure
    os.makedirs(os.path.dirname(path), exist_ok=True)
    ET.ElementTree(testsuite).write(path)


def tail(path, lines=40):
    with open(path, errors="replace") as f:
        return "".join(f.readlines()[-lines:])


def packages(args):
    """The packages of src/ whose tests the catkin and pytest stages run. The stack package
    'swipebot' (src/swipebot -> ..) is not among them: its tests are the system stage."""
    found = sorted(
        os.path.basename(os.path.dirname(p)) for p in glob.glob(os.path.join(ROOT, "src", "*", "package.xml"))
    )
    return [p for p in found if p != "swipebot" and (not args.package or p in args.package)]


def stage_lint(args, results, logs):
    checks = [
        ("clang_format", [sys.executable, os.path.join(ROOT, "tools", "lint.py"), "clang-format"]),
        ("ruff", [sys.executable, os.path.join(ROOT, "tools", "lint.py"), "ruff"]),
        ("catkin_lint", [sys.executable, os.path.join(ROOT, "tools", "lint.py"), "catkin_lint"]),
    ]
    for name, cmd in checks:
        log = os.path.join(logs, "lint-%s.log" % name)
        rc, secs = run(cmd, log)
        failure = None if rc == 0 else "%s failed (log %s):\n%s" % (name, log, tail(log))
        write_result(os.path.join(results, "lint", "lint-%s.xml" % name), "lint", name, failure, secs)
        print("  lint %-14s %s (%.1f s)" % (name, "ok" if rc == 0 else "FAILED, see " + log, secs))


def stage_catkin(args, results, logs):
    env_pkgs = packages(args)
    build = args.build_dir
    log = os.path.join(logs, "catkin-build-tests.log")
    rc, secs = run(["make", "-C", build, "-j%d" % os.cpu_count(), "tests"], log)
    if rc != 0:
        write_result(
            os.path.join(results, "build", "build-tests.xml"), "build", "tests", "building tests failed:\n" + tail(log)
        )
        print("  catkin: building the tests FAILED, see %s" % log)
        return
    for pkg in env_pkgs:
        target = "run_tests_%s" % pkg
        log = os.path.join(logs, "catkin-%s.log" % pkg)
        rc, secs = run(["make", "-C", build, target], log)
        print("  catkin %-26s done (%.1f s)" % (pkg, secs))


def stage_pytest(args, results, logs):
    dirs = [(p, os.path.join(ROOT, "src", p, "test", "unit")) for p in packages(args)]
    if not args.package:
        dirs.append(("swipebot", os.path.join(ROOT, "tests", "unit")))
    for pkg, path in dirs:
        if not glob.glob(os.path.join(path, "**", "test_*.py"), recursive=True):
            continue
        xml = os.path.join(results, pkg, "pytest-unit.xml")
        log = os.path.join(logs, "pytest-%s.log" % pkg)
        cmd = [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "--junitxml", xml, path]
        if args.keyword:
            cmd += ["-k", args.keyword]
        rc, secs = run(cmd, log)
        if rc not in (0, 1, 5) and not os.path.exists(xml):
            write_result(xml, pkg, "pytest", "pytest crashed (rc %d):\n%s" % (rc, tail(log)), secs)
        print("  pytest %-26s rc=%d (%.1f s)" % (pkg, rc, secs))


def stage_system(args, results, logs):
    log = os.path.join(logs, "system.log")
    rc, secs = run(["make", "-C", args.build_dir, "run_tests_swipebot"], log)
    print("  system tests (tests/system_*.test)  done (%.1f s)" % secs)


def collect(results):
    """Read every JUnit file: returns (passed, failed, skipped, failures).

    A suite that reports errors or failures without a matching test case (a test script
    that died before running any case) counts them as failures, and so does a result
    file with no test case at all: a test that ran nothing has not passed.
    """
    passed = failed = skipped = 0
    failures = []
    for path in sorted(glob.glob(os.path.join(results, "**", "*.xml"), recursive=True)):
        rel = os.path.relpath(path, results)
        try:
            root = ET.parse(path).getroot()
        except ET.ParseError as exc:
            failed += 1
            failures.append("%s: unreadable result file (%s)" % (rel, exc))
            continue
        suites = [root] if root.tag == "testsuite" else list(root.iter("testsuite"))
        cases_in_file = 0
        for suite in suites:
            suite_failed = 0
            for case in suite.iter("testcase"):
                cases_in_file += 1
                label = "%s: %s.%s" % (rel, case.get("classname", ""), case.get("name", ""))
                if case.find("failure") is not None or case.find("error") is not None:
                    failed += 1
                    suite_failed += 1
                    failures.append(label)
                elif case.find("skipped") is not None:
                    skipped += 1
                else:
                    passed += 1
            reported = int(suite.get("errors", 0) or 0) + int(suite.get("failures", 0) or 0)
            if reported > suite_failed:
                failed += reported - suite_failed
                failures.append(
                    "%s: suite %s reports %d error(s) outside its test cases"
                    % (rel, suite.get("name"), reported - suite_failed)
                )
        if cases_in_file == 0:
            failed += 1
            failures.append("%s: no test case ran" % rel)
    return passed, failed, skipped, failures


def main(argv=None):
    args = parse_args(argv)
    results = os.path.join(args.build_dir, "test_results")
    logs = os.path.join(args.build_dir, "test_logs")
    stages = args.only or (["lint"] if args.lint else []) + ["catkin", "pytest"] + (
        [] if args.no_system or args.package else ["system"]
    )
    # Results of earlier runs must not count: start from an empty results folder.
    shutil.rmtree(results, ignore_errors=True)
    shutil.rmtree(logs, ignore_errors=True)
    os.makedirs(results)
    os.makedirs(logs)
    os.environ["ROS_TEST_RESULTS_DIR"] = results
    os.environ.setdefault("ROS_HOME", os.path.join(args.build_dir, "ros_home"))
    start = time.time()
    for stage in stages:
        print("== %s" % stage, flush=True)
        globals()["stage_" + stage](args, results, logs)
    passed, failed, skipped, failures = collect(results)
    if failures:
        print("Failed:")
        for line in failures:
            print("  " + line)
    print("Logs: %s   results: %s   (%.0f s)" % (logs, results, time.time() - start))
    print("%d passed, %d failed%s" % (passed, failed, ", %d skipped" % skipped if skipped else ""))
    return 0 if passed > 0 and failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
