#!/usr/bin/env python3
"""Run every SwipeBot benchmark (``make bench``); not part of CI.

A benchmark is either a Python script ``src/<pkg>/bench/bench_*.py`` (run with
the venv's python) or a C++ executable ``<devel>/lib/<pkg>/bench_*`` built by
the package. Each prints its own figures, each next to a peer measured in the
same run (a ratio), because these machines are noisy. Benchmark-only Python
dependencies (requirements-bench.txt) are installed into the venv first.
Usage: run_benchmarks.py [--package PKG ...] [--list]
"""

import argparse
import glob
import os
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def find(packages, devel):
    found = []
    for pkg_xml in sorted(glob.glob(os.path.join(ROOT, "src", "*", "package.xml"))):
        pkg = os.path.basename(os.path.dirname(pkg_xml))
        if packages and pkg not in packages:
            continue
        for exe in sorted(glob.glob(os.path.join(devel, "lib", pkg, "bench_*"))):
            if os.access(exe, os.X_OK) and os.path.isfile(exe):
                found.append((pkg, [exe]))
        for script in sorted(glob.glob(os.path.join(ROOT, "src", pkg, "bench", "bench_*.py"))):
            found.append((pkg, [sys.executable, script]))
    return found


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--package", action="append", default=[])
    parser.add_argument("--list", action="store_true")
    args = parser.parse_args(argv)
    devel = os.environ.get("DEVEL_DIR", os.path.join(ROOT, "devel"))
    benches = find(args.package, devel)
    if args.list:
        for pkg, cmd in benches:
            print(pkg, " ".join(cmd))
        return 0
    req = os.path.join(ROOT, "requirements-bench.txt")
    if os.path.exists(req):
        subprocess.check_call([sys.executable, "-m", "pip", "install", "-q", "--disable-pip-version-check", "-r", req])
    failed = []
    for pkg, cmd in benches:
        name = os.path.basename(cmd[-1])
        print("\n=== %s / %s" % (pkg, name), flush=True)
        start = time.time()
        rc = subprocess.call(cmd, cwd=ROOT)
        print("=== %s: %s (%.0f s)" % (name, "ok" if rc == 0 else "FAILED rc=%d" % rc, time.time() - start), flush=True)
        if rc != 0:
            failed.append(name)
    print(
        "\n%d benchmarks run, %d failed%s" % (len(benches), len(failed), (": " + ", ".join(failed)) if failed else "")
    )
    return 1 if failed or not benches else 0


if __name__ == "__main__":
    sys.exit(main())
