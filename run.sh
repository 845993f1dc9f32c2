#!/usr/bin/env bash
# FieldLab's main job: installs what is missing, builds into build/, and opens the explorer on the
# default scene. Without a display it renders that scene to build/fieldlab-demo.png instead.
set -euo pipefail
cd "$(dirname "$0")"
source scripts/deps.sh
fieldlab_ensure_packages "${FIELDLAB_BUILD_PACKAGES[@]}"
# Only the two programs: the suites and the benchmarks are test.sh's.
FIELDLAB_BUILD_TARGETS="fieldlab fieldlab-cli" fieldlab_build build >/dev/null
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec build/bin/fieldlab "$@"
fi
build/bin/fieldlab-cli render resources/scenes/01-euler-spiral.json -o build/fieldlab-demo.png --size 1600x1000
echo "No display: the default scene is drawn in build/fieldlab-demo.png (open it with any image viewer)."
echo "With a display, ./run.sh opens the window. The solver demo as tables: build/bin/fieldlab-cli demo"
