#!/usr/bin/env python3
"""SwipeBot's lint checks: ``lint.py [clang-format|ruff|catkin_lint|all] [--fix]``.

clang-format  every tracked C/C++ file matches .clang-format (--fix rewrites)
ruff          ruff check + ruff format --check over the tree (--fix rewrites)
catkin_lint   catkin_lint -W2 --strict on the source space src/: no error, warning or notice
"""

import os
import shutil
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CXX = (".h", ".hpp", ".cpp", ".cc")


def tracked(suffixes):
    out = subprocess.run(
        ["git", "ls-files", "--cached", "--others", "--exclude-standard"], cwd=ROOT, capture_output=True, text=True
    )
    return [f for f in out.stdout.split() if f.endswith(suffixes) and os.path.exists(os.path.join(ROOT, f))]


def clang_format(fix):
    files = tracked(CXX)
    if not files:
        return 0
    cmd = ["clang-format", "-i"] if fix else ["clang-format", "--dry-run", "--Werror"]
    return subprocess.call(cmd + files, cwd=ROOT)


def ruff(fix):
    exe = shutil.which("ruff") or os.path.join(ROOT, ".venv", "bin", "ruff")
    if fix:
        subprocess.call([exe, "check", "--fix", "."], cwd=ROOT)
        return subprocess.call([exe, "format", "."], cwd=ROOT)
    rc = subprocess.call([exe, "check", "."], cwd=ROOT)
    return subprocess.call([exe, "format", "--check", "."], cwd=ROOT) or rc


def catkin_lint(fix):
    # -W2 --strict: every warning and notice counts. rosdep is not used on Debian, so its
    # database is skipped (--offline; catkin_lint then says it cannot load it).
    return subprocess.call(["/usr/bin/catkin_lint", "--offline", "-W2", "--strict", "src"], cwd=ROOT)


CHECKS = {"clang-format": clang_format, "ruff": ruff, "catkin_lint": catkin_lint}


def main(argv):
    fix = "--fix" in argv
    names = [a for a in argv if not a.startswith("--")] or ["all"]
    if names == ["all"]:
        names = list(CHECKS)
    failed = [n for n in names if CHECKS[n](fix) != 0]
    if failed:
        print("lint failed: %s" % ", ".join(failed), file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
