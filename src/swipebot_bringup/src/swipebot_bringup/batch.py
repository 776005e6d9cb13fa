"""``evaluate``: batch runs of bringup, one process (and one loopback master) per run.

For each scenario of the suite, each seed, each perception mode and each planner
(SwipeBot, plus the lethal baseline with --baseline lethal, or the baseline alone with
--baseline lethal-only) it runs, --repeats times (the same run again: runs differ, as the simulator
runs as fast as the nodes let it),
``bringup --out DIR/runs/<run>`` headless on a free port, reads the run.json it
writes, and writes DIR/runs.csv, DIR/runs.json, DIR/summary.md and DIR/summary.json. A batch stopped
with Ctrl-C or SIGTERM stops its current run cleanly, writes them for the runs it finished (the summary
headed "stopped after N of M runs") and exits 130.
"""

from __future__ import annotations

import argparse
import csv
import dataclasses
import json
import os
import signal
import subprocess
import sys
from collections.abc import Sequence

from swipebot_bringup import evaluation as ev
from swipebot_bringup.options import BringupOptions, add_param_argument, parse_param

SUITES = {
    "paper": ["paper_1", "paper_2"],
    "shipped": ["paper_1", "paper_2", "heavy_box", "vase_block", "vase_behind_box", "impassable", "box_on_goal"],
}
EXPECTED_FAILURES = {  # scenario: why its correct outcome is a clear failure
    "impassable": "has no way through",
    "vase_behind_box": "has no way through that leaves the glass vase in place",
}


def runs_for(args) -> list[dict]:
    runs = []
    planners = {"none": ["none"], "lethal": ["none", "lethal"], "lethal-only": ["lethal"]}[args.baseline]
    seeds = args.corridors or range(args.first_seed, args.first_seed + args.seeds)
    for seed in seeds:
        scenarios = ["random:%d" % seed] if args.suite == "random" else SUITES[args.suite]
        for scenario in scenarios:
            for perception in args.perception:
                for baseline in planners:
                    for repeat in range(args.repeats):
                        name = "%s-%s-s%d%s%s" % (
                            scenario.replace(":", "_"),
                            perception,
                            seed,
                            "-lethal" if baseline == "lethal" else "",
                            "-r%d" % repeat if args.repeats > 1 else "",
                        )
                        runs.append(
                            dict(
                                name=name,
                                scenario=scenario,
                                seed=seed,
                                perception=perception,
                                baseline=baseline,
                                repeat=repeat,
                            )
                        )
    return runs


def stop_run(proc: subprocess.Popen, grace: float = 30.0) -> int:
    """Stops a bringup run the way Ctrl-C does: SIGINT (bringup shuts its nodes and master down),
    then SIGTERM, then SIGKILL. A SIGKILL first would leave bringup's nodes running as orphans."""
    for sig, wait in ((signal.SIGINT, grace), (signal.SIGTERM, 5.0), (signal.SIGKILL, 5.0)):
        if proc.poll() is not None:
            break
        proc.send_signal(sig)
        try:
            proc.wait(timeout=wait)
        except subprocess.TimeoutExpired:
            continue
    return proc.wait()


def stop_on_sigterm() -> None:
    """SIGTERM stops evaluate cleanly, as Ctrl-C does (KeyboardInterrupt: the current run is stopped).
    Not a copy of SIGINT's handler: a shell starts background jobs with SIGINT ignored, and copying
    that made a backgrounded evaluate ignore SIGTERM as well."""
    signal.signal(signal.SIGTERM, signal.default_int_handler)


def run_one(run: dict, out_dir: str, timeout: float, params: Sequence[str] = ()) -> ev.RunMetrics:
    run_dir = os.path.join(out_dir, "runs", run["name"])
    cmd = [
        "rosrun", "swipebot_bringup", "bringup",
        "--scenario", run["scenario"], "--seed", str(run["seed"]), "--perception", run["perception"],
        "--baseline", run["baseline"], "--port", "0", "--timeout", str(timeout), "--out", run_dir,
    ]  # fmt: skip
    for text in params:
        cmd += ["--param", text]
    os.makedirs(run_dir, exist_ok=True)
    record_path = os.path.join(run_dir, "run.json")
    if os.path.exists(record_path):
        os.remove(record_path)  # an earlier batch's record must not stand in for a run that dies unrecorded
    with open(os.path.join(run_dir, "bringup.log"), "w") as log:
        proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)
        try:
            # bringup stops the goal after timeout s of simulated time, or its wall limit on a slow clock
            rc = proc.wait(timeout=BringupOptions(timeout=timeout).goal_wall_limit() + 300)
        except subprocess.TimeoutExpired:
            rc = stop_run(proc)
        except BaseException:  # Ctrl-C / SIGTERM of evaluate: the run's nodes go down with it
            stop_run(proc)
            raise
    if os.path.exists(record_path):
        with open(record_path) as f:
            record = ev.RunRecord.from_dict(json.load(f))
    else:
        record = ev.RunRecord(
            run["scenario"], run["seed"], run["perception"], run["baseline"], False,
            "bringup exited with code %d before recording (see %s/bringup.log)" % (rc, run_dir),
            None, 0.0, 20.0, [], {}, {}, [],
        )  # fmt: skip
    return dataclasses.replace(ev.metrics(record), repeat=run.get("repeat", 0))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="evaluate", description=__doc__)
    parser.add_argument("--suite", choices=["paper", "shipped", "random"], default="paper")
    parser.add_argument("--seeds", type=int, default=5, help="seeds per scenario (random: number of corridors)")
    parser.add_argument("--first-seed", type=int, default=0)
    parser.add_argument(
        "--corridors",
        type=int,
        nargs="+",
        metavar="SEED",
        help="random suite: these corridors (random:SEED, run with --seed SEED) instead of --first-seed and --seeds, "
        "e.g. a batch's failures again",
    )
    parser.add_argument("--out", required=True, help="output folder")
    parser.add_argument("--perception", nargs="+", choices=["oracle", "cnn"], default=["oracle"])
    parser.add_argument(
        "--baseline",
        choices=["none", "lethal", "lethal-only"],
        default="none",
        help="lethal: also run the baseline (every obstacle lethal) on each scenario; lethal-only: the baseline alone "
        "(to pair with an earlier SwipeBot batch of the same scenarios and seeds)",
    )
    parser.add_argument(
        "--repeats",
        type=int,
        default=1,
        help="runs of each scenario, seed, perception and planner (> 1: the summary also counts the solvable "
        "corridors reached every time, some of the times and never)",
    )
    parser.add_argument(
        "--timeout", type=float, default=300.0, help="seconds of simulated time per run (bringup --timeout)"
    )
    add_param_argument(parser, "; passed to every run's bringup")
    args = parser.parse_args(argv)
    if args.seeds < 1:
        parser.error("--seeds must be >= 1")
    if args.repeats < 1:
        parser.error("--repeats must be >= 1")
    if args.corridors and args.suite != "random":
        parser.error("--corridors needs --suite random")
    if args.corridors and len(set(args.corridors)) != len(args.corridors):
        parser.error("--corridors: each corridor once (--repeats runs one again)")
    for text in args.params:
        try:
            parse_param(text)
        except ValueError as exc:
            parser.error(str(exc))
    stop_on_sigterm()
    from tqdm import tqdm

    os.makedirs(args.out, exist_ok=True)
    rows: list[ev.RunMetrics] = []
    plan = runs_for(args)
    stopped = False
    with tqdm(plan, desc="evaluate", unit="run", file=sys.stdout) as bar:
        try:
            for run in bar:
                bar.set_postfix_str(run["name"])
                rows.append(run_one(run, args.out, args.timeout, args.params))
                ok = sum(r.success for r in rows)
                bar.set_postfix_str("%s · %d/%d ok" % (run["name"], ok, len(rows)))
        except KeyboardInterrupt:  # Ctrl-C / SIGTERM: the current run was stopped; keep what the others measured
            stopped = True
    note = "stopped after %d of %d runs" % (len(rows), len(plan)) if stopped else ""
    if rows:
        write_outputs(args.out, rows, note)
    if stopped:
        print("evaluate: %s" % note, file=sys.stderr)
        return 130
    return 0


def write_outputs(out: str, rows: Sequence[ev.RunMetrics], note: str = "") -> str:
    """runs.csv, runs.json, summary.json and summary.md of the runs in out; note (a stopped batch) heads the
    summary. Returns the summary table."""
    fields = [f.name for f in dataclasses.fields(ev.RunMetrics)]
    with open(os.path.join(out, "runs.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=fields)
        writer.writeheader()
        for r in rows:
            writer.writerow(dataclasses.asdict(r))
    with open(os.path.join(out, "runs.json"), "w") as f:
        json.dump([dataclasses.asdict(r) for r in rows], f, indent=1)
    summary = ev.summarize(rows)
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=1)
    table = ("**Batch %s.**\n\n" % note if note else "") + ev.markdown_table(summary)
    for name in sorted({s["scenario"] for s in summary} & EXPECTED_FAILURES.keys()):
        table += "\n`%s` %s: its correct outcome is a clear failure (success 0 %%).\n" % (name, EXPECTED_FAILURES[name])
    with open(os.path.join(out, "summary.md"), "w") as f:
        f.write(table)
    print(table)
    print("evaluate: %s/{runs.csv,runs.json,summary.md}; one trajectory PNG per run in %s/runs/" % (out, out))
    return table
