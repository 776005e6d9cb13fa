#!/usr/bin/env bash
# Build the catkin workspace (source space src/, build space build/, devel
# space devel/). This is what `catkin_make` does -- CMake on src/ with catkin's
# toplevel.cmake, then make -- called directly, because catkin_make refuses a
# base path that holds a package.xml and the root holds the 'swipebot'
# metapackage manifest (see package.xml).
#
# Environment knobs (for parallel work in one checkout):
#   BUILD_DIR, DEVEL_DIR   where to build (default build/, devel/; build-*/ and
#                          devel-*/ beside them are ignored by git and lint)
#   PACKAGES               ';'-separated whitelist (default: all packages)
#   JOBS                   make -j (default: number of cores)
# Extra arguments go to make (e.g. a target: tools/build.sh tests).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PATH="$ROOT/.venv/bin:/usr/bin:/bin:$PATH"
cd "$ROOT"
BUILD_DIR="${BUILD_DIR:-$ROOT/build}"
DEVEL_DIR="${DEVEL_DIR:-$ROOT/devel}"
JOBS="${JOBS:-$(nproc)}"
if [ ! -e src/CMakeLists.txt ]; then
  ln -s /usr/share/catkin/cmake/toplevel.cmake src/CMakeLists.txt  # = catkin_init_workspace
fi
mkdir -p "$BUILD_DIR"
cmake -S src -B "$BUILD_DIR" \
  -DCATKIN_DEVEL_PREFIX="$DEVEL_DIR" \
  -DCMAKE_INSTALL_PREFIX="${INSTALL_DIR:-$ROOT/install}" \
  -DCATKIN_WHITELIST_PACKAGES="${PACKAGES:-}" \
  -DPYTHON_EXECUTABLE="$ROOT/.venv/bin/python3" \
  -DCMAKE_BUILD_TYPE="${CMAKE_BUILD_TYPE:-RelWithDebInfo}" \
  -DCMAKE_EXPORT_COMPILE_COMMANDS=ON > "$BUILD_DIR/cmake_configure.log" 2>&1 \
  || { cat "$BUILD_DIR/cmake_configure.log"; exit 1; }
make -C "$BUILD_DIR" --no-print-directory -j"$JOBS" "$@"
