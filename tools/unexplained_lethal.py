"""Lethal cells of each run's final costmap that no true object or wall explains: what a sensor marked where nothing
stands (session 32: the fan of LIDAR floor hits a tipped robot left round the goal of random:198).

    python3 tools/unexplained_lethal.py OUT [OUT ...]   # OUT: evaluate --out folders

A lethal cell (100 in the saved /costmap/combined) is explained when it lies within 0.4 m of an object's true
footprint at the start or the end of the run (a fragile keep-out included) or within 0.15 m of a wall. Runs with more
than 20 unexplained cells are listed. Run it with the venv first on PATH (source tools/env.sh).
"""

import glob
import json
import os
import sys

import numpy as np
from matplotlib.path import Path

from swipebot_bringup.evaluation import wall_polygon
from swipebot_sim.scenario import load_scenario

OBJECT_MARGIN_M = 0.4
WALL_MARGIN_M = 0.15
LISTED_ABOVE = 20


def distance_to_polygons(points: np.ndarray, polygons) -> np.ndarray:
    """Distance (m) from each point (N x 2) to the nearest polygon, 0 inside one."""
    best = np.full(len(points), np.inf)
    for polygon in polygons:
        poly = np.asarray(polygon, dtype=float)
        d = np.full(len(points), np.inf)
        for a, b in zip(poly, np.roll(poly, -1, axis=0), strict=True):
            ab = b - a
            t = np.clip(((points - a) @ ab) / max(float(ab @ ab), 1e-12), 0.0, 1.0)
            d = np.minimum(d, np.linalg.norm(points - (a + t[:, None] * ab), axis=1))
        d[Path(poly).contains_points(points)] = 0.0
        best = np.minimum(best, d)
    return best


def unexplained(run_dir: str, record: dict) -> int:
    """Unexplained lethal cells of the run in run_dir, whose run.json holds record."""
    grid = np.load(os.path.join(run_dir, "costmap.npz"))
    rows, cols = np.nonzero(grid["data"] == 100)
    if len(rows) == 0:
        return 0
    res = float(grid["resolution"])
    points = np.stack([float(grid["origin_x"]) + (cols + 0.5) * res, float(grid["origin_y"]) + (rows + 0.5) * res], 1)
    objects = [o["footprint"] for o in list(record["objects_start"].values()) + list(record["objects_end"].values())]
    walls = [wall_polygon(w) for w in load_scenario(record["scenario"]).all_walls()]
    far = (distance_to_polygons(points, objects) > OBJECT_MARGIN_M) & (
        distance_to_polygons(points, walls) > WALL_MARGIN_M
    )
    return int(np.sum(far))


def main(outs: list[str]) -> int:
    for out in outs:
        rows = []
        for run_dir in sorted(glob.glob(os.path.join(out, "runs", "*"))):
            if os.path.exists(os.path.join(run_dir, "costmap.npz")):
                with open(os.path.join(run_dir, "run.json")) as f:
                    record = json.load(f)
                rows.append((record["scenario"], record["success"], unexplained(run_dir, record)))
        listed = [r for r in rows if r[2] > LISTED_ABOVE]
        print(
            "%s: %d runs, %d with more than %d unexplained lethal cells (%d of them failed)"
            % (out, len(rows), len(listed), LISTED_ABOVE, sum(1 for r in listed if not r[1]))
        )
        for scenario, success, n in listed:
            print("  %-12s %-8s %d" % (scenario, "reached" if success else "FAILED", n))
    return 0


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1:]))
