#!/usr/bin/env bash
# FieldLab's test command: installs what is missing, builds into build/, runs the whole suite.
set -euo pipefail
cd "$(dirname "$0")"
source scripts/deps.sh
fieldlab_ensure_packages "${FIELDLAB_BUILD_PACKAGES[@]}"
fieldlab_build build
cd build
QT_QPA_PLATFORM=offscreen ctest --output-on-failure -j"$(nproc)" "$@"
