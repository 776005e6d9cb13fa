#!/usr/bin/env bash
# One-time, idempotent set-up of a Debian 12 machine for SwipeBot:
#   1. the Debian packages in tools/apt-packages.txt (ROS 1, PCL, OMPL, ...),
#   2. the project venv .venv (from /usr/bin/python3 --system-site-packages,
#      so rospy/cv_bridge/tf2 stay visible) with the pins of requirements.txt.
# Re-running it does nothing when everything is in place. Building is
# tools/build.sh's job. On Ubuntu 20.04 + ROS Noetic use rosdep instead (README).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PATH="/usr/bin:/bin:/usr/sbin:/sbin:$PATH"

mapfile -t wanted < <(grep -v '^\s*#' "$ROOT/tools/apt-packages.txt" | sed '/^\s*$/d')
missing=()
for pkg in "${wanted[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$pkg")
  fi
done
if ((${#missing[@]})); then
  echo "setup: installing ${#missing[@]} Debian packages: ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "setup: Debian packages present"
fi

VENV="$ROOT/.venv"
STAMP="$VENV/.requirements.sha256"
want_hash="$(sha256sum "$ROOT/requirements.txt" | cut -d' ' -f1)"
if [ ! -x "$VENV/bin/python3" ]; then
  echo "setup: creating venv $VENV"
  /usr/bin/python3 -m venv --system-site-packages "$VENV"
fi
if [ "$(cat "$STAMP" 2>/dev/null)" != "$want_hash" ]; then
  # torch 2.14.1 for x86_64 is a CUDA build: about 5.6 GB in the venv, plus the
  # wheels pip unpacks on the way. Say so before pip fails half-way with ENOSPC.
  need_kb=$((7 * 1024 * 1024))
  free_kb="$(df -Pk "$ROOT" | awk 'NR == 2 {print $4}')"
  if [ -n "$free_kb" ] && [ "$free_kb" -lt "$need_kb" ]; then
    echo "setup: only $((free_kb / 1024)) MiB free on the disk of $ROOT;" \
      "the venv (torch) needs about $((need_kb / 1024)) MiB. Free some space and re-run." >&2
    exit 1
  fi
  echo "setup: installing requirements.txt into the venv (torch is large: a few minutes)"
  # --no-cache-dir: a wheel cache would hold a second copy of the CUDA libraries.
  "$VENV/bin/python3" -m pip install -q --no-cache-dir --disable-pip-version-check \
    -r "$ROOT/requirements.txt"
  # numpy must stay Debian's (a numpy 2 wheel breaks cv_bridge and cv2).
  if "$VENV/bin/python3" -m pip show -q numpy 2>/dev/null | grep -q "Location: $VENV"; then
    echo "setup: removing a venv-local numpy; Debian's python3-numpy is used" >&2
    "$VENV/bin/python3" -m pip uninstall -y -q numpy
  fi
  "$VENV/bin/python3" -c "import torch, torchvision, pybullet, numpy, rospy, cv2" 
  echo "$want_hash" > "$STAMP"
else
  echo "setup: venv up to date"
fi
