#!/usr/bin/env python3
"""Two evaluate batches of the same suite side by side: the runs that flipped, and each batch's totals.

    python3 tools/compare_batches.py A B   # A, B: evaluate --out folders (B usually the newer)

Runs are matched by scenario, perception and repeat (evaluate --repeats). Batches of the same code on the same
corridors differ by a few flips (the simulator runs as fast as the nodes let it), so a flip is a hint where to look,
not a measurement by itself.
"""

import json
import os
import sys


def runs(out: str) -> dict:
    with open(os.path.join(out, "runs.json")) as f:
        return {(r["scenario"], r["perception"], r.get("repeat", 0)): r for r in json.load(f)}


def outcome(run: dict) -> str:
    if run["success"]:
        return f"reached ({run['time_to_goal_s']:.0f} s)"
    return (run.get("reason") or "failed")[:60]


def main(a: str, b: str) -> int:
    ra, rb = runs(a), runs(b)
    both = sorted(
        set(ra) & set(rb), key=lambda k: (k[1], int(k[0].split(":")[-1]) if k[0][-1].isdigit() else k[0], k[2])
    )
    if not both:
        print(f"no run in common between {a} and {b}", file=sys.stderr)
        return 2
    flips = [k for k in both if ra[k]["success"] != rb[k]["success"]]
    for k in flips:
        print(f"{k[0]:12s} {k[1]:7s} r{k[2]} {outcome(ra[k]):62s} -> {outcome(rb[k])}")
    for name, r in ((a, ra), (b, rb)):
        solvable = [k for k in both if r[k].get("solvable")]
        reached = sum(r[k]["success"] for k in both)
        reached_solvable = sum(r[k]["success"] for k in solvable)
        print(
            f"{name}: {reached} / {len(both)} reached, {reached_solvable} / {len(solvable)} solvable, "
            f"fragile contacts {sum(r[k].get('fragile_contacts', 0) for k in both)}"
        )
    gained = sum(rb[k]["success"] for k in flips)
    print(f"{len(flips)} flips: {gained} reached only in {b}, {len(flips) - gained} only in {a}")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1], sys.argv[2]))
