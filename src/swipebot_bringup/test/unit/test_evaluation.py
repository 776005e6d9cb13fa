"""Run metrics: path length, pushes, contacts and the INS formula on known cases."""

import json

import numpy as np
import pytest

from swipebot_bringup import evaluation as ev


def record(**overrides):
    base = dict(
        scenario="paper_1",
        seed=0,
        perception="oracle",
        baseline="none",
        success=True,
        reason="",
        time_to_goal_s=20.0,
        wall_time_s=30.0,
        robot_mass=20.0,
        trajectory=[(0.0, 0.0, 0.0, 0.0), (1.0, 3.0, 0.0, 0.0), (2.0, 3.0, 4.0, 0.0)],
        objects_start={
            "box_front": ev.ObjectPose("box_front", "box", 1.0, 0.0, mass=2.0),
            "vase": ev.ObjectPose("vase", "glass_vase", 5.0, 5.0, mass=1.0, fragile=True, movable=False),
        },
        objects_end={
            "box_front": ev.ObjectPose("box_front", "box", 1.5, 0.0, mass=2.0),
            "vase": ev.ObjectPose("vase", "glass_vase", 5.0, 5.01, mass=1.0, fragile=True, movable=False),
        },
        contacts=[ev.Contact(1.0, "box_front", 1, False, 10.0)],
        shortest_path_m=5.0,
    )
    base.update(overrides)
    return ev.RunRecord(**base)


def test_path_length_and_pushes():
    rec = record()
    assert ev.path_length(rec.trajectory) == pytest.approx(7.0)
    assert ev.pushed_objects(rec.objects_start, rec.objects_end) == ["box_front"]  # vase moved 1 cm only


def test_ins_formula():
    # L = 7, L* = 5 -> path efficiency 5/7; effort: 20*7 / (20*7 + 2*0.5)
    m = ev.metrics(record())
    assert m.path_efficiency == pytest.approx(5 / 7, abs=1e-4)
    assert m.effort_efficiency == pytest.approx(140 / 141, abs=1e-4)
    assert m.ins == pytest.approx(0.5 * 5 / 7 + 0.5 * 140 / 141, abs=1e-4)
    assert m.objects_pushed == 1 and m.fragile_contacts == 0
    assert m.fragile_moved == 0  # the vase moved 1 cm only


def test_a_fragile_object_knocked_by_a_pushed_one_counts_as_moved():
    end = record().objects_end
    end["vase"] = ev.ObjectPose("vase", "glass_vase", 5.3, 5.0, mass=1.0, fragile=True, movable=False)
    m = ev.metrics(record(objects_end=end))
    assert m.fragile_contacts == 0, "the robot never touched it"
    assert m.fragile_moved == 1
    summary = ev.summarize([m])
    assert summary[0]["fragile_moved"] == 1
    assert "| fragile moved |" in ev.markdown_table(summary)


def test_failure_scores_zero_and_fragile_contacts_count():
    contacts = [ev.Contact(1.0, "vase", 4, True, 3.0), ev.Contact(1.1, "vase", 4, True, 3.0)]
    m = ev.metrics(record(success=False, contacts=contacts))
    assert (m.ins, m.path_efficiency, m.effort_efficiency) == (0.0, 0.0, 0.0)
    assert m.fragile_contacts == 1
    assert m.unmovable_contacts == 1


def test_record_round_trip():
    rec = record()
    back = ev.RunRecord.from_dict(rec.to_dict())
    assert back == rec


def test_shortest_path_on_grid():
    blocked = np.zeros((20, 40), dtype=bool)
    blocked[0:15, 20] = True  # a wall with a gap at the top rows 15..19
    length = ev.shortest_path_length(blocked, 0.1, (0.0, 0.0), (0.05, 0.05), (3.95, 0.05))
    assert length is not None and length == pytest.approx(5.0, abs=0.3)  # around via the gap: 2 x hypot(2.0, 1.5)
    blocked[:, 20] = True
    assert ev.shortest_path_length(blocked, 0.1, (0.0, 0.0), (0.05, 0.05), (3.95, 0.05)) is None


def test_inflate_disc():
    grid = np.zeros((11, 11), dtype=bool)
    grid[5, 5] = True
    out = ev.inflate(grid, 2)
    assert out[5, 7] and out[3, 5] and not out[3, 3] and out.sum() == 13


def test_summary_and_table():
    rows = [ev.metrics(record()), ev.metrics(record(seed=1, success=False, reason="no path"))]
    summary = ev.summarize(rows)
    assert len(summary) == 1 and summary[0]["success_rate"] == 0.5
    table = ev.markdown_table(summary)
    assert "| paper_1 | oracle | SwipeBot | 2 | 50 % | — |" in table
    solvable = [ev.metrics(record(solvable=True)), ev.metrics(record(seed=1, success=False, solvable=True))]
    assert ev.summarize(solvable)[0]["success_rate_solvable"] == 0.5
    # A solvable corridor whose way leaves under 5 cm to spare counts in "solvable" but not "to spare".
    tight = [
        ev.metrics(record(solvable=True, clearance_m=0.1)),
        ev.metrics(record(seed=1, success=False, solvable=True, clearance_m=0.0)),
    ]
    s = ev.summarize(tight)[0]
    assert (s["success_rate_solvable"], s["roomy_runs"], s["success_rate_roomy"]) == (0.5, 1, 1.0)
    assert "| 50 % of 2 | 9–91 % | 100 % of 1 |" in ev.markdown_table([s])
    # The push search's solvable: the runs whose corridor has a witness (push_solvable True) only.
    witnessed = [
        ev.metrics(record(solvable=True, push_solvable=True)),
        ev.metrics(record(seed=1, success=False, solvable=True, push_solvable=True)),
        ev.metrics(record(seed=2, success=False, solvable=True, push_solvable=False)),
        ev.metrics(record(seed=3, solvable=True)),
    ]
    s = ev.summarize(witnessed)[0]
    assert (s["success_rate_solvable"], s["push_solvable_runs"], s["success_rate_push_solvable"]) == (0.5, 2, 0.5)
    assert "| 50 % of 4 | 15–85 % | — | 50 % of 2 |" in ev.markdown_table([s])
    assert ev.RunRecord.from_dict(record(push_solvable=True).to_dict()).push_solvable is True
    # Failures with a way open at the end (the stack gave up on a passable world) are counted apart.
    failed = [
        ev.metrics(record(success=False, way_open_at_end=True)),
        ev.metrics(record(seed=1, success=False, way_open_at_end=False)),
        ev.metrics(record(seed=2)),
    ]
    s = ev.summarize(failed)[0]
    assert s["failed_way_open"] == 1
    assert ev.markdown_table([s]).splitlines()[2].endswith("| 1 | 0 / 0 | — |")
    assert ev.RunRecord.from_dict(record(success=False, way_open_at_end=True).to_dict()).way_open_at_end is True
    # Failures of solvable runs split by whether the world they left was still solvable; an unsolvable run's
    # failure, a success and a failure not judged (None) count in neither.
    split = [
        ev.metrics(record(success=False, solvable=True, solvable_at_end=True)),
        ev.metrics(record(seed=1, success=False, solvable=True, solvable_at_end=False)),
        ev.metrics(record(seed=2, success=False, solvable=True, solvable_at_end=False)),
        ev.metrics(record(seed=3, success=False, solvable=False, solvable_at_end=False)),
        ev.metrics(record(seed=4, success=False, solvable=True)),
        ev.metrics(record(seed=5, solvable=True)),
    ]
    s = ev.summarize(split)[0]
    assert (s["failed_still_solvable"], s["failed_made_unsolvable"]) == (1, 2)
    assert ev.markdown_table([s]).splitlines()[2].endswith("| 1 / 2 | — |")
    assert ev.RunRecord.from_dict(record(success=False, solvable_at_end=False).to_dict()).solvable_at_end is False
    # Object ids per true object: the costmap's churn, over the runs that counted them.
    ids = [ev.metrics(record(tracked_objects=t)) for t in (2, 5, None)]
    s = ev.summarize(ids)[0]
    n = len(record().objects_start)
    assert n > 0 and s["tracked_per_object"] == pytest.approx(7 / (2 * n))
    assert ev.markdown_table([s]).splitlines()[2].endswith("| %.2f |" % (7 / (2 * n)))
    assert ev.RunRecord.from_dict(record(tracked_objects=5).to_dict()).tracked_objects == 5
    # Runs whose body tilted farther than TIPPED_DEG from upright (driven onto an object); not measured: not counted.
    tilts = [ev.metrics(record(seed=k, max_tilt_deg=t)) for k, t in enumerate((2.0, 16.5, ev.TIPPED_DEG, None, 34.0))]
    s = ev.summarize(tilts)[0]
    assert s["tipped_runs"] == 2
    assert "| tipped > 10° |" in ev.markdown_table([s])
    assert "| 0 | 0 | 2 |" in ev.markdown_table([s]).splitlines()[2]  # fragile contacts, moved, tipped
    assert ev.RunRecord.from_dict(record(max_tilt_deg=16.5).to_dict()).max_tilt_deg == 16.5
    tipped = record(max_tilt_deg=16.5, max_tilt_at=(14.5, 1.0, -0.2))
    assert ev.RunRecord.from_dict(json.loads(json.dumps(tipped.to_dict()))).max_tilt_at == (14.5, 1.0, -0.2)


def test_the_run_picture_is_framed_to_the_corridor(tmp_path):
    # The scenario's floor extent pads each wall by its length in every direction (a 7.6 m corridor gets
    # about 8 m of empty floor above and below it); the picture frames walls, objects and trajectory only.
    import matplotlib.image

    from swipebot_bringup import plots
    from swipebot_sim.scenario import load_scenario

    scenario = load_scenario("paper_1")
    rec = record(trajectory=[(0.0, 0.0, 0.0, 0.0), (10.0, 3.0, 0.4, 0.0)])
    x0, x1, y0, y1 = plots.plot_bounds(rec, scenario, margin=0.4)
    floor = scenario.extent(margin=0.5)
    assert (x1 - x0) == pytest.approx(scenario.corridor.length + 2 * 0.4, abs=0.3)
    assert (y1 - y0) < 0.5 * (floor[3] - floor[2])
    assert y0 <= -0.5 * scenario.corridor.width and y1 >= 0.5 * scenario.corridor.width
    path = tmp_path / "run.png"
    plots.plot_run(rec, scenario, str(path))
    height, width = matplotlib.image.imread(str(path)).shape[:2]
    assert width > 2.5 * height  # a 7.6 m x 2.2 m corridor, not a square of empty floor


def test_the_run_picture_shows_what_the_camera_saw_as_background(tmp_path):
    # The costmap's background grid (walls, oil barrels the camera saw) is drawn brown over the final costmap.
    import matplotlib.image
    import numpy as np

    from swipebot_bringup import plots
    from swipebot_sim.scenario import load_scenario

    scenario = load_scenario("paper_1")
    rec = record(trajectory=[(0.0, 0.0, 0.0, 0.0), (10.0, 3.0, 0.4, 0.0)])
    data = np.zeros((60, 200), dtype=np.int8)  # 10 m x 3 m at 0.05 m from (-1, -1.5): all free
    costmap = {"data": data, "resolution": np.float64(0.05), "origin_x": np.float64(-1.0), "origin_y": np.float64(-1.5)}

    def brown_pixels(grid):
        path = tmp_path / "run.png"
        plots.plot_run(rec, scenario, str(path), grid)
        rgb = matplotlib.image.imread(str(path))[..., :3]
        return int((np.abs(rgb - np.array([0.70, 0.46, 0.34])).max(axis=2) < 0.08).sum())

    assert brown_pixels(costmap) == 0
    background = np.zeros_like(data)
    background[20:40, 60:100] = 100  # a 2 m x 1 m block
    assert brown_pixels(dict(costmap, background=background)) > 500


def test_the_run_picture_marks_where_the_robot_tipped(tmp_path):
    # A run tipped farther than TIPPED_DEG gets a black cross where the body tilted most; a level one does not.
    import matplotlib.image

    from swipebot_bringup import plots
    from swipebot_sim.scenario import load_scenario

    scenario = load_scenario("paper_1")

    def black_pixels(tilt):
        rec = record(trajectory=[(0.0, 0.0, 0.0, 0.0), (10.0, 3.0, 0.4, 0.0)], max_tilt_deg=tilt)
        rec.max_tilt_at = (5.0, 1.5, 0.2)
        path = tmp_path / "run.png"
        plots.plot_run(rec, scenario, str(path))
        rgb = matplotlib.image.imread(str(path))[..., :3]
        return int((rgb.max(axis=2) < 0.1).sum())

    assert black_pixels(18.0) > black_pixels(ev.TIPPED_DEG) + 40  # the cross (and its legend entry)


def test_a_run_that_dies_unrecorded_is_not_read_from_an_earlier_batch(tmp_path, monkeypatch):
    # evaluate --out into a folder of an earlier batch: a run whose bringup dies before recording must fail,
    # not report the earlier run's success from the run.json left there.
    import json

    from swipebot_bringup import batch

    run = {"name": "paper_1-oracle-s0", "scenario": "paper_1", "seed": 0, "perception": "oracle", "baseline": "none"}
    run_dir = tmp_path / "runs" / run["name"]
    run_dir.mkdir(parents=True)
    (run_dir / "run.json").write_text(json.dumps(record(success=True).to_dict()))

    class DiesAtOnce:
        def __init__(self, cmd, **kwargs):
            pass

        def wait(self, timeout=None):
            return 3

    monkeypatch.setattr(batch.subprocess, "Popen", DiesAtOnce)
    m = batch.run_one(run, str(tmp_path), 10.0)
    assert not m.success
    assert "code 3" in m.reason


def test_evaluate_passes_each_param_to_every_run_and_refuses_a_malformed_one(tmp_path, monkeypatch, capsys):
    from swipebot_bringup import batch

    commands = []

    class Records:
        def __init__(self, cmd, **kwargs):
            commands.append(cmd)

        def wait(self, timeout=None):
            return 1

    monkeypatch.setattr(batch.subprocess, "Popen", Records)
    run = {"name": "paper_1-oracle-s0", "scenario": "paper_1", "seed": 0, "perception": "oracle", "baseline": "none"}
    batch.run_one(run, str(tmp_path), 10.0, ["costmap_node/tracker/confirm_frames=1", "planner_node/a=b"])
    cmd = commands[0]
    assert cmd[cmd.index("--param") :] == [
        "--param",
        "costmap_node/tracker/confirm_frames=1",
        "--param",
        "planner_node/a=b",
    ]
    with pytest.raises(SystemExit) as err:
        batch.main(["--suite", "paper", "--out", str(tmp_path), "--param", "costmap/confirm_frames=1"])
    assert err.value.code == 2 and "no node 'costmap'" in capsys.readouterr().err
    for bad, says in (
        (["--repeats", "0"], "--repeats must be >= 1"),
        (["--corridors", "52"], "needs --suite random"),
        (["--suite", "random", "--corridors", "52", "52"], "each corridor once"),
    ):
        with pytest.raises(SystemExit) as err:
            batch.main(["--suite", "paper", "--out", str(tmp_path)] + bad)
        assert err.value.code == 2 and says in capsys.readouterr().err


def test_the_baseline_runs_beside_swipebot_or_alone():
    import argparse

    from swipebot_bringup import batch

    def planners(baseline, repeats=1):
        args = argparse.Namespace(
            suite="random",
            seeds=2,
            first_seed=50,
            corridors=None,
            perception=["oracle"],
            baseline=baseline,
            repeats=repeats,
        )
        return [(r["scenario"], r["baseline"], r["name"]) for r in batch.runs_for(args)]

    assert planners("none") == [
        ("random:50", "none", "random_50-oracle-s50"),
        ("random:51", "none", "random_51-oracle-s51"),
    ]
    assert [b for _, b, _ in planners("lethal")] == ["none", "lethal", "none", "lethal"]
    # Alone, the baseline's runs keep their names, so they pair with a SwipeBot batch of the same corridors.
    assert planners("lethal-only") == [
        ("random:50", "lethal", "random_50-oracle-s50-lethal"),
        ("random:51", "lethal", "random_51-oracle-s51-lethal"),
    ]
    # Chosen corridors (a batch's failures again), in the order given.
    args = argparse.Namespace(
        suite="random", seeds=1, first_seed=0, corridors=[97, 52], perception=["oracle"], baseline="none", repeats=1
    )
    assert [r["name"] for r in batch.runs_for(args)] == ["random_97-oracle-s97", "random_52-oracle-s52"]
    # Repeats: the same run again, one folder each.
    assert [n for _, _, n in planners("none", repeats=2)] == [
        "random_50-oracle-s50-r0",
        "random_50-oracle-s50-r1",
        "random_51-oracle-s51-r0",
        "random_51-oracle-s51-r1",
    ]


def test_wilson_interval():
    assert ev.wilson_interval(0, 0) is None
    lo, hi = ev.wilson_interval(40, 48)
    assert 0.70 < lo < 0.72 and 0.91 < hi < 0.93  # 83 % of 48: 70-91 %
    lo, hi = ev.wilson_interval(48, 48)
    assert hi == 1.0 and 0.92 < lo < 0.93  # all of 48 leaves the rate's lower end at 93 %, not 100 %
    lo, hi = ev.wilson_interval(0, 5)
    assert lo == 0.0 and 0.43 < hi < 0.44
    with pytest.raises(ValueError, match="successes"):
        ev.wilson_interval(6, 5)


def test_repeats_tell_systematic_failures_from_chance_ones():
    rows = [
        ev.metrics(record(seed=0, solvable=True)),
        ev.metrics(record(seed=0, solvable=True)),
        ev.metrics(record(seed=1, solvable=True)),
        ev.metrics(record(seed=1, success=False, solvable=True)),
        ev.metrics(record(seed=2, success=False, solvable=True)),
        ev.metrics(record(seed=2, success=False, solvable=True)),
        ev.metrics(record(seed=3, success=False, solvable=False)),  # not solvable: not counted
        ev.metrics(record(seed=3, success=False, solvable=False)),
    ]
    s = ev.summarize(rows)[0]
    assert s["repeats"] == {"corridors": 3, "always": 1, "sometimes": 1, "never": 1}
    assert s["success_ci_solvable"] == ev.wilson_interval(3, 6)
    table = ev.markdown_table([s])
    assert "| 50 % of 6 | 19–81 % |" in table
    assert table.splitlines()[-1] == "| paper_1 | oracle | SwipeBot | 3 | 1 | 1 | 1 |"
    # One run per corridor: no such table.
    assert ev.summarize(rows[::2])[0]["repeats"] is None
    assert "reached every time" not in ev.markdown_table(ev.summarize(rows[::2]))


def test_a_stopped_batch_keeps_the_runs_it_finished(tmp_path, monkeypatch):
    import json

    from swipebot_bringup import batch

    finished = []

    def run_one(run, out_dir, timeout, params=()):
        if finished:
            raise KeyboardInterrupt  # Ctrl-C during the second run
        finished.append(run["name"])
        return ev.metrics(record(scenario=run["scenario"], seed=run["seed"]))

    monkeypatch.setattr(batch, "run_one", run_one)
    monkeypatch.setattr(batch, "stop_on_sigterm", lambda: None)
    rc = batch.main(["--suite", "paper", "--seeds", "1", "--out", str(tmp_path)])
    assert rc == 130
    assert [r["scenario"] for r in json.loads((tmp_path / "runs.json").read_text())] == ["paper_1"]
    assert (tmp_path / "summary.md").read_text().startswith("**Batch stopped after 1 of 2 runs.**")
