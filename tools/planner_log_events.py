#!/usr/bin/env python3
"""Per run of an evaluate batch: outcome, solvable, solvable_at_end and counts of planner log events.

    python3 tools/planner_log_events.py OUT   # OUT: an evaluate --out folder, or a folder of bringup --out folders

The events are the planner's decisions that explain most random-suite failures: the push look-ahead skipped (goal in
unseen space) or concluding that no push opens a way ("as planned"), pushes turned to another face (and a push that
opens a way only after push_outcome_soonest weighed against the later ones), set-asides (and the ways round through
another object tried instead of a push as planned: kept, or ended),
too-heavy verdicts, jams and their retries, the rotate recovery before "no path" (and a plan found while turning),
line-ups with nowhere to go, back-offs while approaching (and stalls short of the object, refused back-offs, the
turns to face away from what the rim touches and the turns on the spot before an arc that would press it) and the
ways in given up (after the oscillation window, or after push_max_line_ups back-offs), and the looks past an object
before its first push (push_peek: started, no place to look from, done, given up), and the looks at what closes the
way (look_recovery: started, a path found on the way, nothing left to look at). An event is counted per log line
holding all of its strings. The last line counts, per event, the runs with it and (in brackets) how many of those
failed.
"""

import glob
import json
import os
import sys
from collections import Counter

EVENTS = {
    "as_planned": "there is no way round: pushing it as planned",
    "unseen_goal": "the goal is in unseen space",
    "other_face": "leaves no way past it; pushing it",
    "go_round": "going round it",
    "other_route": "trying that way",
    "other_route_kept": "can be got past (",
    "other_route_either": ") either: pushing object",
    "other_route_unopened": "was not found open",
    "too_heavy": " too heavy: ",
    "jammed": "jammed after moving",
    "wedged": "wedged",
    "retry": "pushing it again another way",
    "off_face": "off its faces instead",
    "onto_other_face": "onto another face instead",
    "soonest": "the soonest a way opens is pushing it",
    "ran_into": "ran into something",
    "look_round": "turning in place to look round",
    "path_after_turn": "a path again after turning",
    "no_stand": "cannot line up behind",
    "back_off_refused": "not backing off further",
    "back_off_turn": "in place to back off",
    "face_away": "to face away from it",
    "contact_turn": "turning on the spot first",
    "approach_back_off": "while approaching",
    "stall_short": " m short of object ",
    "no_way_in_window": "cannot be lined up behind (",
    "no_way_in_count": "cannot be lined up behind after",
    "peek": "before pushing it",
    "peek_no_place": "no place beside object",
    "peek_looked": ("looked past object", "(looked)"),
    "peek_given_up": "(push_peek_timeout)",
    "look": "(look 1 of at most",
    "looks": " of at most ",
    "look_path_again": ("looked at the obstacle", "(a path again)"),
    "look_nothing": "left to look at",
}


def count(log: str, event: str | tuple[str, ...]) -> int:
    """Lines of log holding every string of event."""
    parts = (event,) if isinstance(event, str) else event
    return sum(1 for line in log.splitlines() if all(p in line for p in parts))


def main(out: str) -> None:
    with_event, failed = Counter(), Counter()
    paths = glob.glob(os.path.join(out, "runs", "*", "run.json")) + glob.glob(os.path.join(out, "*", "run.json"))
    for path in sorted(paths):
        with open(path) as f:
            run = json.load(f)
        log_path = os.path.join(os.path.dirname(path), "logs", "planner_node.log")
        log = ""
        if os.path.exists(log_path):
            with open(log_path, errors="replace") as f:
                log = f.read()
        counts = {k: count(log, v) for k, v in EVENTS.items()}
        print(
            "%-10s %-5s solvable=%-5s at_end=%-5s %-30s %s"
            % (
                run["scenario"],
                run["success"],
                run.get("solvable"),
                run.get("solvable_at_end"),
                run["reason"][:30],
                " ".join("%s=%d" % (k, v) for k, v in counts.items() if v),
            )
        )
        for k, v in counts.items():
            if v:
                with_event[k] += 1
                failed[k] += 0 if run["success"] else 1
    summary = ", ".join("%s %d (%d)" % (k, with_event[k], failed[k]) for k in EVENTS)
    print("runs with the event (of them failed):", summary)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
