"""Metrics of NAMO runs, ROS-free: path length, pushes, contacts, iGibson's INS.

Interactive Navigation Score (Xia et al., "Interactive Gibson Benchmark", 2020):
    INS = alpha * path_efficiency + (1 - alpha) * effort_efficiency,  alpha = 0.5
    path_efficiency   = success * L* / max(L, L*)
                        L  = length of the robot's path, L* = shortest path length with
                        every movable object removed (walls and unmovable obstacles stay)
    effort_efficiency = success * (m_r * L) / (m_r * L + sum_i m_i * d_i)
                        (kinematic effort: the robot's mass times its path length against the
                        mass times displacement of every object it moved)
A failed run scores 0 on both.
"""

from __future__ import annotations

import dataclasses
import heapq
import math
from collections.abc import Sequence

import numpy as np

PUSH_THRESHOLD_M = 0.05
"""An object whose centroid moved further than this counts as pushed."""
FRAGILE_MOVED_M = 0.02  # a fragile object displaced farther than this (by anything) was disturbed
TIPPED_DEG = 10.0  # a body tilted farther than this from upright climbed onto something
ROBOT_PUSH_FORCE_N = 70.0  # the simulated drive's stall force (swipebot_sim config: 2 x 2.8 N m / 0.08 m)
MIN_CLEARANCE_M = 0.05  # a solvable run whose way leaves less than this beyond the robot radius is a tight one


def tipped(max_tilt_deg: float | None) -> bool:
    """A run whose body tilted farther than TIPPED_DEG from upright (False when the tilt was not measured)."""
    return max_tilt_deg is not None and max_tilt_deg > TIPPED_DEG


@dataclasses.dataclass
class ObjectPose:
    name: str
    class_name: str
    x: float
    y: float
    mass: float = 0.0
    fragile: bool = False
    movable: bool = True
    footprint: list[tuple[float, float]] = dataclasses.field(default_factory=list)  # map frame


@dataclasses.dataclass
class Contact:
    stamp: float
    object_name: str
    class_id: int
    fragile: bool
    force: float


@dataclasses.dataclass
class RunRecord:
    scenario: str
    seed: int
    perception: str
    baseline: str
    success: bool
    reason: str
    time_to_goal_s: float | None
    wall_time_s: float
    robot_mass: float
    trajectory: list[tuple[float, float, float, float]]  # (sim time s, x, y, yaw) in map
    objects_start: dict[str, ObjectPose]
    objects_end: dict[str, ObjectPose]
    contacts: list[Contact]
    shortest_path_m: float | None = None
    modes: list[str] = dataclasses.field(default_factory=list)  # planner mode names, in order, deduplicated
    feedback: list[str] = dataclasses.field(default_factory=list)  # "object 3 too_heavy: <reason>" reports
    motion_after_end_m: float | None = None  # motion in [1 s, 2 s] (sim) after the verdict
    solvable: bool | None = None  # a way exists pushing only objects the drive can move (ground truth)
    clearance_m: float | None = None  # that way's clearance beyond the robot radius (0.05 m steps), None: no way
    # push_search found a witness: at most two straight pushes, of one object each, open a way (ground truth)
    push_solvable: bool | None = None
    # A failed run only: a way from where the robot stopped to the goal, pushing nothing, with MIN_CLEARANCE_M
    # to spare, in the true final world (True: the stack gave up on a passable world; False: it was blocked).
    way_open_at_end: bool | None = None
    # A failed run only: the true final world still solvable from where the robot stopped (every object the drive
    # can push removed): True, the stack gave up with pushes left; False, its pushes had closed every way.
    solvable_at_end: bool | None = None
    # Distinct object ids the costmap published during the run (against len(objects_start), the true objects): the
    # excess is perception's churn (phantoms, an object relabelled or lost and found again under a new id).
    tracked_objects: int | None = None
    # The body's largest tilt from upright over the run (tf map -> base_link, which carries roll and pitch), degrees:
    # a robot wedged against an object climbs onto it (random:198: 15-34 degrees; random:66, 90, 252 in session 40:
    # a wheel that stuck out of the body climbing a box it brushed).
    max_tilt_deg: float | None = None
    max_tilt_at: tuple[float, float, float] | None = None  # (sim time s, x, y) in map where the body tilted most

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)

    @staticmethod
    def from_dict(data: dict) -> RunRecord:
        data = dict(data)
        data["objects_start"] = {k: _pose(v) for k, v in data["objects_start"].items()}
        data["objects_end"] = {k: _pose(v) for k, v in data["objects_end"].items()}
        data["contacts"] = [Contact(**c) for c in data["contacts"]]
        data["trajectory"] = [tuple(p) for p in data["trajectory"]]
        if data.get("max_tilt_at") is not None:
            data["max_tilt_at"] = tuple(data["max_tilt_at"])
        return RunRecord(**data)


def _pose(data: dict) -> ObjectPose:
    data = dict(data)
    data["footprint"] = [tuple(p) for p in data.get("footprint", [])]
    return ObjectPose(**data)


def wall_polygon(wall) -> list[tuple[float, float]]:
    """Corners (map frame) of a scenario wall: centre (x, y), length along yaw, thickness across."""
    c, s = math.cos(wall.yaw), math.sin(wall.yaw)
    hl, ht = 0.5 * wall.length, 0.5 * wall.thickness
    return [(wall.x + c * u - s * v, wall.y + s * u + c * v) for u, v in ((hl, ht), (-hl, ht), (-hl, -ht), (hl, -ht))]


def path_length(trajectory: Sequence[Sequence[float]]) -> float:
    """Length in metres of the (t, x, y, ...) polyline."""
    if len(trajectory) < 2:
        return 0.0
    xy = np.asarray([(p[1], p[2]) for p in trajectory], dtype=float)
    return float(np.linalg.norm(np.diff(xy, axis=0), axis=1).sum())


def displacements(start: dict[str, ObjectPose], end: dict[str, ObjectPose]) -> dict[str, float]:
    return {name: math.hypot(end[name].x - p.x, end[name].y - p.y) for name, p in start.items() if name in end}


def pushed_objects(start: dict[str, ObjectPose], end: dict[str, ObjectPose], threshold: float = PUSH_THRESHOLD_M):
    return sorted(name for name, d in displacements(start, end).items() if d > threshold)


def fragile_contacts(contacts: Sequence[Contact]) -> int:
    """Number of distinct fragile objects touched."""
    return len({c.object_name for c in contacts if c.fragile})


def fragile_moved(start: dict[str, ObjectPose], end: dict[str, ObjectPose], threshold: float = FRAGILE_MOVED_M) -> int:
    """Number of fragile objects displaced more than threshold (m) by anything: the robot (fragile_contacts) or an
    object it pushed into them (which the robot's own contacts do not show)."""
    return sum(1 for name, d in displacements(start, end).items() if start[name].fragile and d > threshold)


def unmovable_contacts(contacts: Sequence[Contact], objects: dict[str, ObjectPose]) -> int:
    """Number of distinct non-movable, non-wall objects touched (fragile ones included)."""
    return len({c.object_name for c in contacts if c.object_name in objects and not objects[c.object_name].movable})


def interactive_navigation_score(
    success: bool,
    path_len: float,
    shortest_len: float | None,
    robot_mass: float,
    object_efforts: Sequence[tuple[float, float]],
    alpha: float = 0.5,
) -> tuple[float, float, float]:
    """(INS, path efficiency, effort efficiency); object_efforts = [(mass, displacement)]."""
    if not success or shortest_len is None:
        return 0.0, 0.0, 0.0
    path_eff = shortest_len / max(path_len, shortest_len) if shortest_len > 0 else 1.0
    robot_effort = robot_mass * path_len
    object_effort = sum(m * d for m, d in object_efforts)
    effort_eff = robot_effort / (robot_effort + object_effort) if robot_effort + object_effort > 0 else 1.0
    return alpha * path_eff + (1 - alpha) * effort_eff, path_eff, effort_eff


def shortest_path_length(
    blocked: np.ndarray,
    resolution: float,
    origin: tuple[float, float],
    start: tuple[float, float],
    goal: tuple[float, float],
) -> float | None:
    """8-connected Dijkstra length in metres on a boolean grid (row = y); None if unreachable.

    ``blocked`` must already be inflated by the robot radius. Start and goal cells are
    treated as free (the robot's own cell), so a goal inside inflation still resolves.
    """
    h, w = blocked.shape

    def cell(p):
        return int(math.floor((p[1] - origin[1]) / resolution)), int(math.floor((p[0] - origin[0]) / resolution))

    s, g = cell(start), cell(goal)
    for r, c in (s, g):
        if not (0 <= r < h and 0 <= c < w):
            return None
    dist = np.full(blocked.shape, np.inf)
    dist[s] = 0.0
    heap = [(0.0, s)]
    steps = [(dr, dc, math.hypot(dr, dc)) for dr in (-1, 0, 1) for dc in (-1, 0, 1) if dr or dc]
    while heap:
        d, (r, c) = heapq.heappop(heap)
        if (r, c) == g:
            return d * resolution
        if d > dist[r, c]:
            continue
        for dr, dc, step in steps:
            nr, nc = r + dr, c + dc
            if 0 <= nr < h and 0 <= nc < w and (not blocked[nr, nc] or (nr, nc) == g):
                nd = d + step
                if nd < dist[nr, nc]:
                    dist[nr, nc] = nd
                    heapq.heappush(heap, (nd, (nr, nc)))
    return None


def inflate(blocked: np.ndarray, radius_cells: int) -> np.ndarray:
    """Dilate a boolean grid by a disc of the given radius (in cells): the cells within radius_cells of a True
    cell, centre to centre (Euclidean distance transform)."""
    from scipy import ndimage

    if radius_cells <= 0 or not blocked.any():
        return blocked.copy()
    return ndimage.distance_transform_edt(~blocked) <= radius_cells


@dataclasses.dataclass
class RunMetrics:
    scenario: str
    seed: int
    perception: str
    baseline: str
    success: bool
    solvable: bool | None
    reason: str
    time_to_goal_s: float | None
    path_length_m: float
    objects_pushed: int
    pushed: str
    fragile_contacts: int
    unmovable_contacts: int
    ins: float
    path_efficiency: float
    effort_efficiency: float
    fragile_moved: int = 0
    clearance_m: float | None = None
    way_open_at_end: bool | None = None
    solvable_at_end: bool | None = None
    true_objects: int = 0
    tracked_objects: int | None = None
    push_solvable: bool | None = None
    max_tilt_deg: float | None = None
    repeat: int = 0  # which repeat of the same scenario, seed, perception and planner (evaluate --repeats)


def wilson_interval(successes: int, n: int, z: float = 1.96) -> tuple[float, float] | None:
    """The Wilson score interval of a success rate (95 % for z = 1.96): where the rate of the runs' process lies,
    given successes of n runs. Unlike the normal approximation it stays within [0, 1] and is honest at 0 or n
    successes, the usual case for a suite of a few dozen runs. None for n = 0."""
    if n <= 0:
        return None
    if not 0 <= successes <= n:
        raise ValueError("successes must lie in [0, n], got %d of %d" % (successes, n))
    p = successes / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return (0.0 if successes == 0 else centre - half), (1.0 if successes == n else centre + half)


def repeat_consistency(rows: Sequence[RunMetrics]) -> dict[str, int] | None:
    """How the solvable corridors of rows fared over their repeats (rows with the same scenario, seed,
    perception and planner): reached in every run, in some, in none. None unless some corridor ran more than
    once. What a single batch cannot tell apart: a corridor the stack fails every time (a systematic failure)
    from one it fails now and then (the simulator runs as fast as the nodes let it, so runs differ)."""
    runs: dict[tuple, list[bool]] = {}
    for r in rows:
        if r.solvable:
            runs.setdefault((r.scenario, r.seed, r.perception, r.baseline), []).append(r.success)
    if not any(len(v) > 1 for v in runs.values()):
        return None
    return {
        "corridors": len(runs),
        "always": sum(1 for v in runs.values() if all(v)),
        "sometimes": sum(1 for v in runs.values() if any(v) and not all(v)),
        "never": sum(1 for v in runs.values() if not any(v)),
    }


def metrics(record: RunRecord) -> RunMetrics:
    length = path_length(record.trajectory)
    moved = displacements(record.objects_start, record.objects_end)
    pushed = pushed_objects(record.objects_start, record.objects_end)
    efforts = [(record.objects_start[n].mass, moved[n]) for n in pushed]
    score, path_eff, effort_eff = interactive_navigation_score(
        record.success, length, record.shortest_path_m, record.robot_mass, efforts
    )
    return RunMetrics(
        scenario=record.scenario,
        seed=record.seed,
        perception=record.perception,
        baseline=record.baseline,
        success=record.success,
        solvable=record.solvable,
        reason=record.reason,
        time_to_goal_s=record.time_to_goal_s,
        path_length_m=round(length, 3),
        objects_pushed=len(pushed),
        pushed=" ".join(pushed),
        fragile_contacts=fragile_contacts(record.contacts),
        unmovable_contacts=unmovable_contacts(record.contacts, record.objects_start),
        ins=round(score, 4),
        path_efficiency=round(path_eff, 4),
        effort_efficiency=round(effort_eff, 4),
        fragile_moved=fragile_moved(record.objects_start, record.objects_end),
        clearance_m=record.clearance_m,
        way_open_at_end=record.way_open_at_end,
        solvable_at_end=record.solvable_at_end,
        true_objects=len(record.objects_start),
        tracked_objects=record.tracked_objects,
        push_solvable=record.push_solvable,
        max_tilt_deg=record.max_tilt_deg,
    )


def summarize(rows: Sequence[RunMetrics]) -> list[dict]:
    """One summary row per (scenario group, perception, baseline)."""
    groups: dict[tuple[str, str, str], list[RunMetrics]] = {}
    for row in rows:
        key = (row.scenario.split(":")[0], row.perception, row.baseline)
        groups.setdefault(key, []).append(row)
    out = []
    for (scenario, perception, baseline), items in sorted(groups.items()):
        ok = [r for r in items if r.success]
        solvable = [r for r in items if r.solvable]
        reached_solvable = sum(1 for r in solvable if r.success)
        roomy = [r for r in items if r.solvable and r.clearance_m is not None and r.clearance_m >= MIN_CLEARANCE_M]
        pushable = [r for r in items if r.push_solvable]
        times = [r.time_to_goal_s for r in ok if r.time_to_goal_s is not None]
        counted = [r for r in items if r.tracked_objects is not None and r.true_objects > 0]
        out.append(
            {
                "scenario": scenario,
                "perception": perception,
                "baseline": baseline,
                "runs": len(items),
                "success_rate": len(ok) / len(items),
                "solvable_runs": len(solvable),
                "success_ci_solvable": wilson_interval(reached_solvable, len(solvable)),
                "repeats": repeat_consistency(items),
                "success_rate_solvable": reached_solvable / len(solvable) if solvable else None,
                "push_solvable_runs": len(pushable),
                "success_rate_push_solvable": (
                    sum(1 for r in pushable if r.success) / len(pushable) if pushable else None
                ),
                "roomy_runs": len(roomy),
                "success_rate_roomy": sum(1 for r in roomy if r.success) / len(roomy) if roomy else None,
                "mean_time_to_goal_s": float(np.mean(times)) if times else None,
                "mean_path_length_m": float(np.mean([r.path_length_m for r in ok])) if ok else None,
                "mean_objects_pushed": float(np.mean([r.objects_pushed for r in items])),
                "fragile_contacts": int(sum(r.fragile_contacts for r in items)),
                "fragile_moved": int(sum(r.fragile_moved for r in items)),
                "tipped_runs": sum(1 for r in items if tipped(r.max_tilt_deg)),
                "mean_ins": float(np.mean([r.ins for r in items])),
                "failed_way_open": sum(1 for r in items if not r.success and r.way_open_at_end),
                # Object ids the costmap published per true object (1.0: every object one id, no phantom).
                "tracked_per_object": (
                    sum(r.tracked_objects for r in counted) / sum(r.true_objects for r in counted) if counted else None
                ),
                # Failures of solvable runs whose final world was solvable still (pushes left), and those it was not.
                "failed_still_solvable": sum(1 for r in items if r.solvable and not r.success and r.solvable_at_end),
                "failed_made_unsolvable": sum(
                    1 for r in items if r.solvable and not r.success and r.solvable_at_end is False
                ),
            }
        )
    return out


def _planner(summary_row: dict) -> str:
    return "lethal baseline" if summary_row["baseline"] == "lethal" else "SwipeBot"


def markdown_table(summary: Sequence[dict]) -> str:
    head = (
        "| scenario | perception | planner | runs | success | success (solvable) | 95 %% interval (solvable)"
        " | success (solvable, %.0f cm to spare)"
        " | success (push-solvable) | mean time to goal (s) | mean path (m) | pushes/run | fragile contacts"
        " | fragile moved | tipped > %.0f° | mean INS"
        " | failed, way open | failed solvable: still solvable / made unsolvable | object ids per object |"
        % (100 * MIN_CLEARANCE_M, TIPPED_DEG)
    )
    lines = [head, "|" + "---|" * 19]

    def fmt(v, spec="%.1f"):
        return "—" if v is None else spec % v

    for s in summary:
        lines.append(
            "| %s | %s | %s | %d | %.0f %% | %s | %s | %s | %s | %s | %s | %.2f | %d | %d | %d | %.3f | %d"
            " | %d / %d | %s |"
            % (
                s["scenario"],
                s["perception"],
                _planner(s),
                s["runs"],
                100 * s["success_rate"],
                "—"
                if s["success_rate_solvable"] is None
                else "%.0f %% of %d" % (100 * s["success_rate_solvable"], s["solvable_runs"]),
                "—"
                if not s.get("success_ci_solvable")
                else "%.0f–%.0f %%" % tuple(100 * v for v in s["success_ci_solvable"]),
                "—"
                if s.get("success_rate_roomy") is None
                else "%.0f %% of %d" % (100 * s["success_rate_roomy"], s["roomy_runs"]),
                "—"
                if s.get("success_rate_push_solvable") is None
                else "%.0f %% of %d" % (100 * s["success_rate_push_solvable"], s["push_solvable_runs"]),
                fmt(s["mean_time_to_goal_s"]),
                fmt(s["mean_path_length_m"], "%.2f"),
                s["mean_objects_pushed"],
                s["fragile_contacts"],
                s.get("fragile_moved", 0),
                s.get("tipped_runs", 0),
                s["mean_ins"],
                s.get("failed_way_open", 0),
                s.get("failed_still_solvable", 0),
                s.get("failed_made_unsolvable", 0),
                fmt(s.get("tracked_per_object"), "%.2f"),
            )
        )
    repeated = [s for s in summary if s.get("repeats")]
    if repeated:
        lines += [
            "",
            "| scenario | perception | planner | solvable corridors (over their repeats) | reached every time"
            " | some of the times | never |",
            "|" + "---|" * 7,
        ]
        for s in repeated:
            c = s["repeats"]
            lines.append(
                "| %s | %s | %s | %d | %d | %d | %d |"
                % (
                    s["scenario"],
                    s["perception"],
                    _planner(s),
                    c["corridors"],
                    c["always"],
                    c["sometimes"],
                    c["never"],
                )
            )
    return "\n".join(lines) + "\n"
