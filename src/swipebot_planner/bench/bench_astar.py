#!/usr/bin/env python3
"""A* benchmark: swipebot_planner's core against pyastar2d and scikit-image's MCP_Geometric, same run.

Grids (float32 step factors >= 1, inf = blocked, written to .npy): random clutter with intermediate costs
(smooth cost field + obstacles with an inflation-like ramp) and a long serpentine corridor maze, at
1000x1000 and 2000x2000. Each query is solved by our planner with each peer's step-cost definition, so the
path costs are comparable:
  - pyastar2d: a step into cell v costs w[v] whatever its length; ours with model "target".
  - MCP_Geometric: a step u->v costs length * (c[u] + c[v]) / 2; ours with model "mean".
Times are medians of the CPU time (thread time, both sides) over repeats of a cold query (pyastar2d's C
entry point on a pre-flattened array, so its Python wrapper's copy and checks are not counted against it;
MCP_Geometric including its construction).
Also: a replan on an unchanged map (the robot moved along its path) and one pure-pursuit + supervisor cycle.
Goals (issue 5): >= 2x faster than pyastar2d at equal cost; replan < 5 ms; controller cycle <= 0.1 ms.
Usage: bench_astar.py [--sizes 1000 2000] [--repeats 3] [--runner PATH]
"""

import argparse
import glob
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np
from scipy import ndimage

try:
    import pyastar2d
    from skimage.graph import MCP_Geometric
except ImportError as e:  # benchmark-only dependencies (requirements-bench.txt)
    sys.exit("bench_astar: missing benchmark dependency: %s (pip install pyastar2d scikit-image)" % e)

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))


def find_runner():
    candidates = []
    for var in ("DEVEL_DIR",):
        if os.environ.get(var):
            candidates.append(os.path.join(os.environ[var], "lib", "swipebot_planner", "planner_bench_runner"))
    for prefix in os.environ.get("CMAKE_PREFIX_PATH", "").split(":"):
        if prefix:
            candidates.append(os.path.join(prefix, "lib", "swipebot_planner", "planner_bench_runner"))
    candidates += glob.glob(os.path.join(ROOT, "devel", "lib", "swipebot_planner", "planner_bench_runner"))
    for c in candidates:
        if os.access(c, os.X_OK):
            return c
    sys.exit("bench_astar: planner_bench_runner not found (build swipebot_planner first)")


def clutter_grid(n, seed):
    rng = np.random.default_rng(seed)
    block = 50
    coarse = rng.random((n // block + 2, n // block + 2))
    smooth = ndimage.zoom(coarse, block, order=1)[:n, :n]
    factor = (1.0 + 3.0 * smooth**2).astype(np.float32)
    obstacles = np.zeros((n, n), bool)
    for _ in range(n * n // 4000):
        y, x = rng.integers(0, n, 2)
        h, w = rng.integers(4, 30, 2)
        obstacles[y : y + h, x : x + w] = True
    dist = ndimage.distance_transform_edt(~obstacles)
    ramp = np.clip(6.0 - dist, 0.0, None).astype(np.float32)  # inflation-like: costlier near obstacles
    factor += ramp
    factor[obstacles] = np.inf
    queries = [((10, 10), (n - 11, n - 11)), ((10, n - 11), (n - 11, 10)), ((n // 2, 5), (n // 3, n - 6))]
    for s, g in queries:
        for x, y in (s, g):
            factor[max(0, y - 3) : y + 4, max(0, x - 3) : x + 4] = 1.0
    return factor, queries


def maze_grid(n, seed):
    rng = np.random.default_rng(seed)
    corridor, wall = 22, 3
    factor = (1.0 + 0.5 * rng.random((n, n))).astype(np.float32)
    blocked = np.zeros((n, n), bool)
    blocked[:wall, :] = blocked[-wall:, :] = blocked[:, :wall] = blocked[:, -wall:] = True
    for i, y in enumerate(range(corridor + wall, n - wall, corridor + wall)):
        blocked[y : y + wall, :] = True
        gap = slice(wall, wall + corridor) if i % 2 else slice(n - wall - corridor, n - wall)
        blocked[y : y + wall, gap] = False
    dist = ndimage.distance_transform_edt(~blocked)
    factor += np.clip(5.0 - dist, 0.0, None).astype(np.float32)
    factor[blocked] = np.inf
    start, goal = (wall + 5, wall + 5), (wall + 5, n - 1 - wall - 8)
    rows = np.where(~blocked[:, wall + 5])[0]
    goal = (wall + 5, int(rows[-5]))
    return factor, [(start, goal)]


def run_ours(runner, path, model, repeats, queries):
    args = [runner, "astar", path, model, str(repeats)]
    for (sx, sy), (gx, gy) in queries:
        args += [str(sx), str(sy), str(gx), str(gy)]
    out = subprocess.run(args, check=True, capture_output=True, text=True).stdout
    results = []
    for line in out.splitlines():
        f = line.split()
        results.append({"status": int(f[3]), "cost": float(f[5]), "ms": float(f[7]), "expansions": int(f[9])})
    return results


def median_time(fn, repeats):
    """Median CPU time of this thread (ms), as the runner measures ours: wall time on a shared, loaded
    machine mostly measures the neighbours."""
    times, result = [], None
    for _ in range(repeats):
        t0 = time.thread_time()
        result = fn()
        times.append((time.thread_time() - t0) * 1e3)
    return statistics.median(times), result


def run_pyastar(factor, query, repeats):
    (sx, sy), (gx, gy) = query
    h, w = factor.shape
    flat = factor.flatten()
    ms, path = median_time(lambda: pyastar2d.astar.astar(flat, h, w, sy * w + sx, gy * w + gx, True, 0), repeats)
    wrapper_ms, _ = median_time(lambda: pyastar2d.astar_path(factor, (sy, sx), (gy, gx), allow_diagonal=True), 1)
    cost = float(np.sum(factor[path[1:, 0], path[1:, 1]], dtype=np.float64)) if path is not None else np.inf
    return ms, wrapper_ms, cost


def run_mcp(factor, query, repeats):
    (sx, sy), (gx, gy) = query

    def solve():
        mcp = MCP_Geometric(factor, fully_connected=True)
        costs, _ = mcp.find_costs([(sy, sx)], [(gy, gx)])
        return float(costs[gy, gx])

    return median_time(solve, repeats)


def equal(a, b):
    return abs(a - b) <= 1e-3 * max(abs(a), abs(b)) + 1e-6


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--sizes", type=int, nargs="+", default=[1000, 2000])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--runner", default=None)
    args = parser.parse_args(argv)
    runner = args.runner or find_runner()
    print("pyastar2d %s, scikit-image %s, numpy %s" % (version("pyastar2d"), version("scikit-image"), np.__version__))
    rows = []
    ratios_py, ratios_mcp, all_equal_py, all_equal_mcp = [], [], True, True
    with tempfile.TemporaryDirectory(prefix="bench_astar_") as tmp:
        for n in args.sizes:
            for kind, make in (("clutter", clutter_grid), ("maze", maze_grid)):
                factor, queries = make(n, seed=n)
                path = os.path.join(tmp, "%s_%d.npy" % (kind, n))
                np.save(path, np.ascontiguousarray(factor, dtype=np.float32))
                ours_t = run_ours(runner, path, "target", args.repeats, queries)
                ours_m = run_ours(runner, path, "mean", args.repeats, queries)
                ours_o = run_ours(runner, path, "octile", args.repeats, queries)
                for qi, query in enumerate(queries):
                    py_ms, py_wrap_ms, py_cost = run_pyastar(factor, query, args.repeats)
                    mcp_ms, mcp_cost = run_mcp(factor, query, max(1, args.repeats - 1))
                    eq_py = equal(ours_t[qi]["cost"], py_cost)
                    eq_mcp = equal(ours_m[qi]["cost"], mcp_cost)
                    all_equal_py &= eq_py
                    all_equal_mcp &= eq_mcp
                    ratios_py.append(py_ms / ours_t[qi]["ms"])
                    ratios_mcp.append(mcp_ms / ours_m[qi]["ms"])
                    rows.append(
                        "%-8s %5d q%d | target: ours %8.1f ms pyastar2d %8.1f ms (wrapper %8.1f) x%5.2f cost %s | "
                        "mean: ours %8.1f ms MCP_Geometric %8.1f ms x%5.2f cost %s | own model %8.1f ms"
                        % (
                            kind,
                            n,
                            qi,
                            ours_t[qi]["ms"],
                            py_ms,
                            py_wrap_ms,
                            py_ms / ours_t[qi]["ms"],
                            "equal" if eq_py else "DIFF %.3f vs %.3f" % (ours_t[qi]["cost"], py_cost),
                            ours_m[qi]["ms"],
                            mcp_ms,
                            mcp_ms / ours_m[qi]["ms"],
                            "equal" if eq_mcp else "DIFF %.3f vs %.3f" % (ours_m[qi]["cost"], mcp_cost),
                            ours_o[qi]["ms"],
                        )
                    )
                    print(rows[-1], flush=True)
                if kind == "clutter":
                    (sx, sy), (gx, gy) = queries[0]
                    out = subprocess.run(
                        [runner, "replan", path, "20", str(sx), str(sy), str(gx), str(gy)],
                        check=True,
                        capture_output=True,
                        text=True,
                    ).stdout.strip()
                    print("%-8s %5d replan on the unchanged map: %s" % (kind, n, out), flush=True)
                    rows.append(out)
        controller = subprocess.run([runner, "controller", "20000"], check=True, capture_output=True, text=True)
        print("pure pursuit + supervisor cycle: %s" % controller.stdout.strip())
    print(
        "\nmedian speed-up vs pyastar2d: x%.2f (goal >= 2, costs %s); vs MCP_Geometric: x%.2f (costs %s)"
        % (
            statistics.median(ratios_py),
            "all equal" if all_equal_py else "NOT all equal",
            statistics.median(ratios_mcp),
            "all equal" if all_equal_mcp else "NOT all equal",
        )
    )
    return 0 if all_equal_py and all_equal_mcp else 1


def version(dist):
    from importlib.metadata import PackageNotFoundError
    from importlib.metadata import version as v

    try:
        return v(dist)
    except PackageNotFoundError:
        return "?"


if __name__ == "__main__":
    sys.exit(main())
