"""``push_solvable``: which scenarios the ground truth lets a pushing robot solve, and how a batch fared on them.

For each scenario of a suite it reports the batch's *solvable* rule (every object the drive can push removed:
an upper bound) next to ``push_search``'s answer (a witness sequence of at most ``--max-pushes`` straight
pushes, or none), writes a picture of each witness, and, given batches (``evaluate --out`` folders), how many
runs reached the goal among the corridors of each kind. The search is geometric and conservative (no turning
pushes, no chains), so a corridor a run reached without a witness counts the search's misses.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import os
import sys

from swipebot_bringup.push_search import PushSearchParams, search_pushes


@dataclasses.dataclass
class Verdict:
    scenario: str
    solvable: bool  # the batch's rule (launcher.shortest_path, pushable objects removed, fragile keep-out)
    push_solvable: bool  # push_search found a witness
    complete: bool  # the search ran to its depth
    pushes: list[str]
    states: int


def scenarios_for(args) -> list[str]:
    from swipebot_bringup.batch import SUITES

    if args.scenario:
        return list(args.scenario)
    if args.suite == "random":
        return ["random:%d" % seed for seed in range(args.first_seed, args.first_seed + args.seeds)]
    return list(SUITES[args.suite])


def judge(spec: str, classes, params: PushSearchParams, picture_dir: str | None = None) -> Verdict:
    from swipebot_bringup import plots
    from swipebot_bringup.launcher import ROBOT_PUSH_FORCE_N, resolve_scenario, shortest_path

    scenario = resolve_scenario(spec)
    rule = (
        shortest_path(
            scenario, classes, robot_radius=params.robot_radius, max_push_force=ROBOT_PUSH_FORCE_N, keep_out=True
        )
        is not None
    )
    result = search_pushes(scenario, classes, params)
    if picture_dir is not None:
        title = "%s: %s; solvable by the rule: %s" % (spec, result.describe(), "yes" if rule else "no")
        plots.plot_push_solution(scenario, result, os.path.join(picture_dir, spec.replace(":", "_") + ".png"), title)
    return Verdict(spec, rule, result.solved, result.complete, [str(p) for p in result.pushes], result.states)


def batch_outcomes(folder: str) -> dict[str, list[bool]]:
    """scenario -> success of each SwipeBot run of it in an ``evaluate`` folder's runs.json."""
    with open(os.path.join(folder, "runs.json")) as f:
        rows = json.load(f)
    out: dict[str, list[bool]] = {}
    for row in rows:
        if row.get("baseline", "none") == "none":
            out.setdefault(row["scenario"], []).append(bool(row["success"]))
    return out


def rate(reached: int, of: int) -> str:
    """ "40 / 48 (83 %, 95 % interval 70–91 %)": the share with its Wilson interval (evaluation.wilson_interval)."""
    from swipebot_bringup.evaluation import wilson_interval

    if not of:
        return "0 / 0"
    lo, hi = wilson_interval(reached, of)
    return "%d / %d (%.0f %%, 95 %% interval %.0f–%.0f %%)" % (reached, of, 100.0 * reached / of, 100 * lo, 100 * hi)


def report(verdicts: list[Verdict], batches: dict[str, dict[str, list[bool]]], params: PushSearchParams) -> str:
    lines = [
        "Push search: at most %d straight push(es) of one object each, robot radius %.2f m, lengths %s m."
        % (params.max_pushes, params.robot_radius, ", ".join("%g" % x for x in params.push_lengths)),
        "",
        "| scenario | solvable (rule) | push-solvable | witness | states |%s"
        % "".join(" %s |" % os.path.basename(os.path.normpath(b)) for b in batches),
        "|---|---|---|---|---|%s" % ("---|" * len(batches)),
    ]
    for v in verdicts:
        answer = "yes" if v.push_solvable else ("no" if v.complete else "unknown (max_states)")
        cells = [v.scenario, "yes" if v.solvable else "no", answer, "; ".join(v.pushes) or "—", str(v.states)]
        for outcomes in batches.values():
            runs = outcomes.get(v.scenario, [])
            cells.append(" ".join("reached" if ok else "failed" for ok in runs) or "—")
        lines.append("| " + " | ".join(cells) + " |")
    rule = [v for v in verdicts if v.solvable]
    push = [v for v in verdicts if v.push_solvable]
    lines += [
        "",
        "%d scenarios: %d solvable by the rule, %d with a witness (%d of the rule's solvable without one)."
        % (len(verdicts), len(rule), len(push), sum(1 for v in rule if not v.push_solvable)),
    ]
    for name, outcomes in batches.items():

        def reached(group, outcomes=outcomes):
            runs = [ok for v in group for ok in outcomes.get(v.scenario, [])]
            return sum(runs), len(runs)

        misses = sum(1 for v in rule if not v.push_solvable and any(outcomes.get(v.scenario, [])))
        lines.append(
            "%s: reached %s of the runs on the rule's solvable scenarios, %s on those with a witness; "
            "%d scenario(s) reached without a witness (the search's misses)."
            % (name, rate(*reached(rule)), rate(*reached(push)), misses)
        )
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="push_solvable", description=__doc__)
    parser.add_argument("--suite", choices=["paper", "shipped", "random"], default="random")
    parser.add_argument("--seeds", type=int, default=50, help="random: number of corridors")
    parser.add_argument("--first-seed", type=int, default=50)
    parser.add_argument(
        "--scenario", nargs="+", help="scenario names, YAML paths or random:<seed> (instead of --suite)"
    )
    parser.add_argument("--max-pushes", type=int, default=PushSearchParams.max_pushes)
    parser.add_argument(
        "--clearance", type=float, default=0.0, help="m beyond the robot radius the way must leave (the rule's 0)"
    )
    parser.add_argument("--batch", nargs="*", default=[], help="evaluate --out folders whose runs to score")
    parser.add_argument("--out", help="folder for push_solvable.{md,json} and a PNG per scenario")
    args = parser.parse_args(argv)
    params = PushSearchParams(max_pushes=args.max_pushes, robot_radius=PushSearchParams.robot_radius + args.clearance)
    try:
        params.validate()
    except ValueError as exc:
        parser.error(str(exc))
    if args.suite == "random" and not args.scenario and args.seeds < 1:
        parser.error("--seeds must be >= 1")
    from tqdm import tqdm

    from swipebot_msgs.semantic_classes import load_semantic_classes
    from swipebot_sim.scenario import ScenarioError

    batches = {}
    for folder in args.batch:
        try:
            batches[folder] = batch_outcomes(folder)
        except (OSError, ValueError, KeyError) as exc:
            parser.error("--batch %s: cannot read its runs.json (%s)" % (folder, exc))
    if args.out:
        os.makedirs(args.out, exist_ok=True)
    classes = load_semantic_classes()
    verdicts = []
    for spec in tqdm(scenarios_for(args), desc="push_solvable", unit="scenario", file=sys.stdout):
        try:
            verdicts.append(judge(spec, classes, params, args.out))
        except ScenarioError as exc:
            print("push_solvable: %s: %s" % (spec, exc), file=sys.stderr)
            return 2
    text = report(verdicts, batches, params)
    print(text)
    if args.out:
        with open(os.path.join(args.out, "push_solvable.md"), "w") as f:
            f.write(text)
        with open(os.path.join(args.out, "push_solvable.json"), "w") as f:
            json.dump([dataclasses.asdict(v) for v in verdicts], f, indent=1)
        print("push_solvable: %s/push_solvable.{md,json}; one PNG per scenario" % args.out)
    return 0
