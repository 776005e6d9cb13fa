"""Whether a scenario's ground truth is solvable by straight pushes: a breadth-first search, ROS-free.

The batch's *solvable* rule (``launcher.shortest_path``) removes every object the drive can push: an upper
bound, since a robot that cannot pull must put each object somewhere (a light box in a dead-end gap can
only be driven deeper into it). This search asks the narrower question a pushing robot faces: is there a
sequence of at most ``max_pushes`` pushes, each a straight translation of one object along one direction
with the robot's disc right behind it, after which a way leads to the goal?

The model (quasi-static, geometric):

* the grid, the robot disc and the objects are those of the solvable rule: walls, unmovable objects and
  objects the drive cannot push (sliding friction above ``max_push_force``) stay; fragile ones keep their
  class's ``keep_out_m`` from the robot and ``fragile_clearance`` from a pushed object;
* a push moves one object, without turning it, along one of eight compass directions, or (boxes, trolleys)
  along a face normal of its footprint and, with ``off_face``, the compass directions too (the planner pushes
  off the faces as well; the real object then turns as it goes, which the model leaves out); the robot starts
  it from a stand point its disc reaches, ``standoff`` behind the object's support along the push, and
  follows it;
* neither the object's sweep nor the robot's may touch anything else (no chain pushes, no scraping);
* a push is ``push_lengths`` long, or as long as the sweep allows (up to the longest of them).

A push that turns the object, a chain of two objects pushed together, a third push, a robot that pushes from a
corner: real pushes the model cannot make, so not ``solved`` with ``complete`` means "not within ``max_pushes``
such pushes", not "unsolvable". And the simulated object may turn or jam where the model slides it, so a
witness says a pushing robot has a way, not that every push of it would go as drawn.
"""

from __future__ import annotations

import dataclasses
import math
from collections import deque
from collections.abc import Callable, Sequence

import numpy as np

from swipebot_bringup.evaluation import ROBOT_PUSH_FORCE_N, inflate, wall_polygon

GRAVITY = 9.81


@dataclasses.dataclass
class PushSearchParams:
    resolution: float = 0.05  # m per cell, as the solvable rule's grid
    robot_radius: float = 0.25  # m, the robot disc
    max_push_force: float = (
        ROBOT_PUSH_FORCE_N  # N: an object whose sliding friction exceeds it stays (the drive's stall force)
    )
    max_pushes: int = 2  # pushes in a sequence
    push_lengths: tuple[float, ...] = (0.3, 0.6, 1.0, 1.5)  # m; plus the longest free push below the last
    standoff: float = 0.05  # m between the robot's rim and the object at the stand point
    fragile_clearance: float = 0.15  # m a pushed object keeps from a fragile one (the planner's push_fragile_clearance)
    off_face: bool = True  # a four-cornered object is pushed along the eight compass directions too (it would turn)
    max_states: int = 20000  # states expanded or tested before the search gives up (complete = False)

    def validate(self) -> None:
        """ValueError naming the first bad field."""
        for name in ("resolution", "robot_radius", "max_push_force"):
            if not getattr(self, name) > 0:
                raise ValueError("push search: %s must be > 0 (got %r)" % (name, getattr(self, name)))
        for name in ("standoff", "fragile_clearance"):
            if not getattr(self, name) >= 0:
                raise ValueError("push search: %s must be >= 0 (got %r)" % (name, getattr(self, name)))
        if self.max_pushes < 0:
            raise ValueError("push search: max_pushes must be >= 0 (got %r)" % self.max_pushes)
        if not self.push_lengths or any(not length > 0 for length in self.push_lengths):
            raise ValueError("push search: push_lengths must be a non-empty list of lengths > 0")
        if self.max_states < 1:
            raise ValueError("push search: max_states must be >= 1 (got %r)" % self.max_states)


@dataclasses.dataclass(frozen=True)
class Push:
    object_name: str
    direction: tuple[float, float]  # unit vector, map frame
    length: float  # m

    def __str__(self) -> str:
        return "%s %.2f m along (%.2f, %.2f)" % (self.object_name, self.length, *self.direction)


@dataclasses.dataclass
class PushSearchResult:
    solved: bool  # a way to the goal opens after ``pushes``
    pushes: list[Push]  # the witness sequence (empty: a push-free way, or not solved)
    states: int  # states the search looked at
    complete: bool  # the search ran to its depth (False: stopped at max_states, and not solved says nothing)
    moved: dict[str, tuple[float, float]] = dataclasses.field(default_factory=dict)  # name -> (dx, dy) m, solved
    region: np.ndarray | None = None  # the cells the robot's centre reaches after the pushes (solved), rows = y
    extent: tuple[float, float, float, float] | None = None  # (x0, x1, y0, y1) of region's grid

    def describe(self) -> str:
        if self.solved:
            return "solvable with %d push(es)%s" % (
                len(self.pushes),
                ": " + "; ".join(str(p) for p in self.pushes) if self.pushes else " (a push-free way)",
            )
        return "not within the pushes searched" if self.complete else "search stopped (max_states)"


class Grid:
    """A boolean grid over ``extent`` (x0, x1, y0, y1) at ``resolution``; rows are y. Cell (r, c) covers
    [x0 + c res, x0 + (c+1) res) x [y0 + r res, y0 + (r+1) res); a polygon holds the cells whose centres it holds."""

    def __init__(self, extent: tuple[float, float, float, float], resolution: float):
        self.x0, x1, self.y0, y1 = extent
        self.resolution = resolution
        self.width = int(math.ceil((x1 - self.x0) / resolution))
        self.height = int(math.ceil((y1 - self.y0) / resolution))
        xs = self.x0 + (np.arange(self.width) + 0.5) * resolution
        ys = self.y0 + (np.arange(self.height) + 0.5) * resolution
        self.gx, self.gy = np.meshgrid(xs, ys)

    @property
    def shape(self) -> tuple[int, int]:
        return self.height, self.width

    def empty(self) -> np.ndarray:
        return np.zeros(self.shape, dtype=bool)

    def fill_polygon(self, polygon: Sequence[tuple[float, float]]) -> np.ndarray:
        """The cells whose centres lie inside the polygon (even-odd rule)."""
        gx, gy = self.gx, self.gy
        inside = self.empty()
        n = len(polygon)
        for i in range(n):
            (xa, ya), (xb, yb) = polygon[i], polygon[(i + 1) % n]
            crosses = (ya > gy) != (yb > gy)
            with np.errstate(divide="ignore", invalid="ignore"):
                x_at = xa + (gy - ya) * (xb - xa) / (yb - ya)
            inside ^= crosses & (gx < x_at)
        return inside

    def cell(self, x: float, y: float) -> tuple[int, int] | None:
        r = int(math.floor((y - self.y0) / self.resolution))
        c = int(math.floor((x - self.x0) / self.resolution))
        return (r, c) if 0 <= r < self.height and 0 <= c < self.width else None


COMPASS = [(math.cos(k * math.pi / 4), math.sin(k * math.pi / 4)) for k in range(8)]


def push_directions(footprint: Sequence[tuple[float, float]], off_face: bool = False) -> list[tuple[float, float]]:
    """A four-cornered footprint's face normals (pushes that do not turn it; with off_face the eight compass
    directions after them), else the eight compass directions."""
    if len(footprint) == 4:
        out = []
        for i in range(4):
            (xa, ya), (xb, yb) = footprint[i], footprint[(i + 1) % 4]
            n = math.hypot(xb - xa, yb - ya)
            out.append(((yb - ya) / n, -(xb - xa) / n))  # the outward normal of a counter-clockwise edge
        faces = [(-x, -y) for x, y in out]  # pushing a face moves the object away from it
        return faces + (COMPASS if off_face else [])
    return list(COMPASS)


@dataclasses.dataclass
class _Movable:
    name: str
    cells: np.ndarray  # (n, 2) rows, cols at the start pose
    centre: tuple[float, float]
    footprint: list[tuple[float, float]]
    directions: list[tuple[float, float]]


def _pushable(obj, cls, max_push_force: float) -> bool:
    return cls is not None and cls.movable and not cls.fragile and obj.mass * GRAVITY * obj.friction <= max_push_force


def search_pushes(
    scenario,
    classes,
    params: PushSearchParams | None = None,
    footprints: dict | None = None,
    start: tuple[float, float] | None = None,
    progress: Callable[[int], None] | None = None,
) -> PushSearchResult:
    """Breadth first over push sequences of the scenario's ground truth (see the module's docstring).
    ``footprints`` (object name -> polygon) and ``start`` put the objects and the robot elsewhere (the end
    of a run); ``progress`` is called with the number of states looked at so far."""
    from scipy import ndimage

    p = params or PushSearchParams()
    p.validate()
    grid = Grid(scenario.extent(margin=1.0), p.resolution)
    res = p.resolution

    def footprint(obj):
        return list(footprints[obj.name]) if footprints and obj.name in footprints else obj.footprint()

    wall_cells = grid.empty()
    for wall in scenario.all_walls():
        wall_cells |= grid.fill_polygon(wall_polygon(wall))
    fixed = wall_cells.copy()  # what neither the robot nor a pushed object enters
    robot_keep_out = grid.empty()  # fragile objects grown by their keep-out: the robot's disc stays out
    object_keep_out = grid.empty()  # fragile objects grown by fragile_clearance: a pushed object stays out
    movables: list[_Movable] = []
    for obj in scenario.objects:
        try:
            cls = classes.by_name(obj.kind)
        except KeyError:
            cls = None
        cells = grid.fill_polygon(footprint(obj))
        if cls is not None and cls.fragile:
            robot_keep_out |= inflate(cells, int(round(cls.keep_out_m / res)))
            object_keep_out |= inflate(cells, int(round(p.fragile_clearance / res)))
            fixed |= cells
        elif _pushable(obj, cls, p.max_push_force):
            poly = footprint(obj)
            cx = sum(x for x, _ in poly) / len(poly)
            cy = sum(y for _, y in poly) / len(poly)
            movables.append(_Movable(obj.name, np.argwhere(cells), (cx, cy), poly, push_directions(poly, p.off_face)))
        else:
            fixed |= cells
    robot_static = fixed | robot_keep_out
    object_static = fixed | object_keep_out
    r_cells = int(math.ceil(p.robot_radius / res))  # the solvable rule's inflation (launcher.shortest_path)
    longest = max(p.push_lengths)
    max_steps = int(math.ceil(longest / res))
    robot_start = start if start is not None else (scenario.robot_start.x, scenario.robot_start.y)
    goal_cell = grid.cell(scenario.goal.x, scenario.goal.y)
    start_cell = grid.cell(*robot_start)
    if goal_cell is None or start_cell is None:
        return PushSearchResult(False, [], 0, True)
    h, w = grid.shape

    def placed(offsets, skip: int = -1) -> np.ndarray:
        occ = grid.empty()
        for k, (m, (dr, dc)) in enumerate(zip(movables, offsets, strict=True)):
            if k != skip:
                rr, cc = m.cells[:, 0] + dr, m.cells[:, 1] + dc
                occ[rr.clip(0, h - 1), cc.clip(0, w - 1)] = True
        return occ

    def free_space(occupied: np.ndarray) -> np.ndarray:
        return ~inflate(occupied, r_cells)

    def reachable(free: np.ndarray, cell: tuple[int, int]) -> np.ndarray | None:
        # The robot's own cell counts as free (it stands there), as in the solvable rule's Dijkstra.
        free = free.copy()
        free[cell] = True
        labels, _ = ndimage.label(free, structure=np.ones((3, 3), dtype=bool))
        return labels == labels[cell]

    def reaches_goal(region: np.ndarray) -> bool:
        if region[goal_cell]:
            return True
        r, c = goal_cell  # a goal cell inside the inflation resolves from a free neighbour, as in the Dijkstra
        return bool(region[max(r - 1, 0) : r + 2, max(c - 1, 0) : c + 2].any())

    states = 0
    offsets0 = tuple((0, 0) for _ in movables)
    seen = {(offsets0, (start_cell[0] // 5, start_cell[1] // 5))}
    region0 = reachable(free_space(robot_static | placed(offsets0)), start_cell)
    states += 1

    def solution(offsets, region, pushes) -> PushSearchResult:
        moved = {m.name: (dc * res, dr * res) for m, (dr, dc) in zip(movables, offsets, strict=True) if dr or dc}
        extent = (grid.x0, grid.x0 + grid.width * res, grid.y0, grid.y0 + grid.height * res)
        return PushSearchResult(True, pushes, states, True, moved, region, extent)

    if reaches_goal(region0):
        return solution(offsets0, region0, [])
    # (object offsets in cells, where the robot can drive, the pushes that led there); one stays in the queue per
    # state still to expand, so at most the pushes of the levels above the last are held.
    frontier = deque([(offsets0, region0, [])])
    while frontier:
        offsets, region, pushes = frontier.popleft()
        if len(pushes) >= p.max_pushes:
            continue
        for k, m in enumerate(movables):
            others = placed(offsets, skip=k)
            robot_free = free_space(robot_static | others)
            blocked = object_static | others
            dr0, dc0 = offsets[k]
            cells = m.cells + (dr0, dc0)
            cx, cy = m.centre[0] + dc0 * res, m.centre[1] + dr0 * res
            for dx, dy in m.directions:
                support = max(-((x + dc0 * res - cx) * dx + (y + dr0 * res - cy) * dy) for x, y in m.footprint)
                back = support + p.robot_radius + p.standoff
                stand = grid.cell(cx - back * dx, cy - back * dy)
                if stand is None or not region[stand]:
                    continue
                steps = 0
                for step in range(1, max_steps + 1):
                    sr, sc = int(round(step * dy)), int(round(step * dx))
                    rr, cc = cells[:, 0] + sr, cells[:, 1] + sc
                    if rr.min() < 0 or cc.min() < 0 or rr.max() >= h or cc.max() >= w or blocked[rr, cc].any():
                        break
                    robot = (stand[0] + sr, stand[1] + sc)
                    if not (0 <= robot[0] < h and 0 <= robot[1] < w) or not robot_free[robot]:
                        break
                    steps = step
                if steps == 0:
                    continue
                lengths = sorted({min(int(math.ceil(length / res)), steps) for length in p.push_lengths})
                for n in lengths:
                    sr, sc = int(round(n * dy)), int(round(n * dx))
                    child = offsets[:k] + ((dr0 + sr, dc0 + sc),) + offsets[k + 1 :]
                    child_robot = (stand[0] + sr, stand[1] + sc)
                    key = (child, (child_robot[0] // 5, child_robot[1] // 5))
                    if key in seen:
                        continue
                    seen.add(key)
                    states += 1
                    if progress is not None:
                        progress(states)
                    child_pushes = pushes + [Push(m.name, (round(dx, 3), round(dy, 3)), round(n * res, 3))]
                    child_region = reachable(free_space(robot_static | placed(child)), child_robot)
                    if reaches_goal(child_region):
                        return solution(child, child_region, child_pushes)
                    if states >= p.max_states:
                        return PushSearchResult(False, [], states, False)
                    if len(child_pushes) < p.max_pushes:
                        frontier.append((child, child_region, child_pushes))
    return PushSearchResult(False, [], states, True)
