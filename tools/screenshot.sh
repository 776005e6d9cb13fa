#!/usr/bin/env bash
# An rviz screenshot of a running scenario under Xvfb (software GL):
#   tools/screenshot.sh [SCENARIO] [SECONDS] [OUT.png]
# Starts the stack with --rviz at real-time factor 1 on a private display, waits until the
# goal is sent and then SECONDS more of wall time (the robot is then mid-run), grabs the
# screen with imagemagick's `import`, and stops the stack.
set -eo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SCENARIO="${1:-paper_1}"
WAIT="${2:-15}"
OUT="${3:-$ROOT/docs/images/rviz_${SCENARIO}.png}"
# shellcheck disable=SC1091
source "$ROOT/tools/env.sh"
mkdir -p "$(dirname "$OUT")"
DISPLAY_NUM=97
Xvfb ":$DISPLAY_NUM" -screen 0 1400x900x24 -nolisten tcp >/dev/null 2>&1 &
XVFB=$!
trap 'kill "$BRINGUP" 2>/dev/null || true; wait "$BRINGUP" 2>/dev/null || true; kill "$XVFB" 2>/dev/null || true' EXIT
export DISPLAY=":$DISPLAY_NUM" LIBGL_ALWAYS_SOFTWARE=1
LOG="$(mktemp)"
rosrun swipebot_bringup bringup --scenario "$SCENARIO" --rviz --real-time-factor 1 --port 0 \
  --timeout 600 --out "$ROOT/runs/screenshot-$SCENARIO" >"$LOG" 2>&1 &
BRINGUP=$!
for _ in $(seq 240); do
  grep -q "sent" "$LOG" && break
  kill -0 "$BRINGUP" 2>/dev/null || { cat "$LOG"; exit 1; }
  sleep 0.5
done
sleep "$WAIT"
import -window root "$OUT"
echo "screenshot: $OUT"
kill -INT "$BRINGUP"
