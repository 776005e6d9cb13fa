#!/usr/bin/env bash
# make demo: scenario paper_1 headless end to end (own loopback master on a free port).
# Prints the outcome and the path of the trajectory picture; extra arguments go to bringup
# (e.g. tools/demo.sh --perception cnn).
set -eo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# shellcheck disable=SC1091
source "$ROOT/tools/env.sh"
exec rosrun swipebot_bringup bringup --scenario paper_1 --port 0 --out "$ROOT/runs/demo-paper_1" "$@"
