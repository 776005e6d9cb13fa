"""Pictures of runs (ROS-free, matplotlib Agg): the trajectory over the final costmap."""

from __future__ import annotations

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Polygon  # noqa: E402

from swipebot_bringup import evaluation as ev  # noqa: E402

OBJECT_COLOURS = {"box": "#c08a3e", "trash_can": "#3c9c3c", "food_trolley": "#4682dc", "glass_vase": "#dc3cdc"}


def plot_bounds(record: ev.RunRecord | None, scenario, margin: float = 0.4) -> tuple[float, float, float, float]:
    """(x_min, x_max, y_min, y_max) of what the picture shows: the walls' corners, the objects at start and
    (with a record) end, the trajectory, start and goal, plus margin (m). Tighter than the scenario's floor
    extent, which pads each wall by its length in every direction."""
    points = [(scenario.robot_start.x, scenario.robot_start.y), (scenario.goal.x, scenario.goal.y)]
    for wall in scenario.all_walls():
        points += ev.wall_polygon(wall)
    for spec in scenario.objects:
        points += list(spec.footprint())
    if record is not None:
        for end in record.objects_end.values():
            points += list(end.footprint or [])
        points += [(p[1], p[2]) for p in record.trajectory]
    xs, ys = [p[0] for p in points], [p[1] for p in points]
    return min(xs) - margin, max(xs) + margin, min(ys) - margin, max(ys) + margin


def _figure(bounds: tuple[float, float, float, float]):
    x0, x1, y0, y1 = bounds
    height = min(8.0, max(3.0, 10.0 * (y1 - y0) / max(x1 - x0, 1e-6) + 1.2))  # inches: title, axis labels
    return plt.subplots(figsize=(10, height), dpi=110)


def _finish(fig, ax, scenario, bounds: tuple[float, float, float, float], title: str, path: str) -> None:
    """Start, goal, title, frame and legend; writes the PNG."""
    ax.plot(scenario.robot_start.x, scenario.robot_start.y, "o", color="#2ca02c", ms=8, label="start")
    ax.plot(scenario.goal.x, scenario.goal.y, "*", color="#ff7f0e", ms=14, label="goal")
    ax.set_title(title, fontsize=8)
    ax.set_xlim(bounds[0], bounds[1])
    ax.set_ylim(bounds[2], bounds[3])
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("x [m] (map)")
    ax.set_ylabel("y [m]")
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7)  # outside: the corridor fills the axes
    fig.tight_layout()
    fig.savefig(path, bbox_inches="tight")  # equal aspect leaves bands above and below otherwise
    plt.close(fig)


def _walls(ax, scenario) -> None:
    for wall in scenario.all_walls():
        ax.add_patch(Polygon(ev.wall_polygon(wall), closed=True, fc="#555555", ec="none", alpha=0.6))


def _label(ax, spec) -> None:
    ax.annotate(
        "%s (%.0f kg)" % (spec.name, spec.mass), (spec.pose.x, spec.pose.y), fontsize=6, ha="center", va="center",
        bbox={"fc": "white", "alpha": 0.7, "lw": 0, "pad": 0.5},
    )  # fmt: skip


def plot_run(record: ev.RunRecord, scenario, path: str, costmap: dict | None = None) -> None:
    """Writes a PNG: costmap (grey: free white … lethal black, unknown light blue; brown where the
    camera saw the background class standing, with the costmap's "background" grid: walls, oil
    barrels), walls, objects at start (dashed) and end (solid, pushed ones filled), the trajectory,
    start and goal, framed to what it shows (plot_bounds)."""
    bounds = plot_bounds(record, scenario)
    fig, ax = _figure(bounds)
    if costmap is not None:
        data = costmap["data"].astype(float)
        res = float(costmap["resolution"])
        ox, oy = float(costmap["origin_x"]), float(costmap["origin_y"])
        h, w = data.shape
        shown = data.copy()
        shown[data < 0] = float("nan")
        cmap = plt.get_cmap("Greys").copy()
        cmap.set_bad("#dde8f0")
        extent = (ox, ox + w * res, oy, oy + h * res)
        ax.imshow(shown, origin="lower", extent=extent, cmap=cmap, vmin=0, vmax=100)
        if "background" in costmap:
            seen = np.where(np.asarray(costmap["background"]) == 100, 1.0, np.nan)
            brown = matplotlib.colors.ListedColormap(["#a0522d"])
            ax.imshow(seen, origin="lower", extent=extent, cmap=brown, alpha=0.8, interpolation="nearest")
            ax.plot([], [], "s", color="#a0522d", ms=5, label="seen as background")
    _walls(ax, scenario)
    pushed = set(ev.pushed_objects(record.objects_start, record.objects_end))
    for spec in scenario.objects:
        col = OBJECT_COLOURS.get(spec.kind, "#333333")
        ax.add_patch(Polygon(spec.footprint(), closed=True, fill=False, ec=col, ls="--", lw=1.2))
        end = record.objects_end.get(spec.name)
        if end is not None and end.footprint:
            ax.add_patch(
                Polygon(end.footprint, closed=True, fill=spec.name in pushed, fc=col, ec=col, alpha=0.7, lw=1.5)
            )
        _label(ax, spec)
    if record.trajectory:
        xs = [p[1] for p in record.trajectory]
        ys = [p[2] for p in record.trajectory]
        ax.plot(xs, ys, "-", color="#d62728", lw=1.8, label="robot (ground truth)")
    if record.max_tilt_at is not None and ev.tipped(record.max_tilt_deg):
        _, x, y = record.max_tilt_at
        ax.plot(x, y, "X", color="#000000", ms=9, label="tipped %.0f°" % record.max_tilt_deg)
    m = ev.metrics(record)
    title = "%s — %s%s: %s, path %.1f m, pushed [%s], INS %.2f" % (
        record.scenario,
        record.perception,
        " (lethal baseline)" if record.baseline == "lethal" else "",
        "success" if record.success else "FAILED (%s)" % record.reason[:60],
        m.path_length_m,
        m.pushed,
        m.ins,
    )
    _finish(fig, ax, scenario, bounds, title, path)


def plot_push_solution(scenario, result, path: str, title: str) -> None:
    """Writes a PNG of a push search's answer (``push_search.search_pushes``): the walls, every object where
    the scenario starts it (dashed), the pushed ones where the witness pushes leave them (filled, an arrow
    from start to end), the cells the robot's centre then reaches (green), start and goal."""
    bounds = plot_bounds(None, scenario)
    fig, ax = _figure(bounds)
    if result.region is not None and result.extent is not None:
        shown = np.where(result.region, 1.0, np.nan)
        ax.imshow(shown, origin="lower", extent=result.extent, cmap="Greens", vmin=0, vmax=3, interpolation="nearest")
    _walls(ax, scenario)
    for spec in scenario.objects:
        col = OBJECT_COLOURS.get(spec.kind, "#333333")
        ax.add_patch(Polygon(spec.footprint(), closed=True, fill=False, ec=col, ls="--", lw=1.2))
        if spec.name in result.moved:
            dx, dy = result.moved[spec.name]
            end = [(x + dx, y + dy) for x, y in spec.footprint()]
            ax.add_patch(Polygon(end, closed=True, fc=col, ec=col, alpha=0.7))
            ax.annotate(
                "", (spec.pose.x + dx, spec.pose.y + dy), (spec.pose.x, spec.pose.y),
                arrowprops={"arrowstyle": "->", "color": "#d62728", "lw": 1.5},
            )  # fmt: skip
        _label(ax, spec)
    _finish(fig, ax, scenario, bounds, title, path)
