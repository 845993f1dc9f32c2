#!/usr/bin/env bash
# FieldLab's main job: installs what is missing, builds into build/, and runs the demo.
set -euo pipefail
cd "$(dirname "$0")"
source scripts/deps.sh
fieldlab_ensure_packages "${FIELDLAB_BUILD_PACKAGES[@]}"
fieldlab_build build >/dev/null
echo "Built into build/bin/. The explorer window is not there yet; here is the demo of the solver core:"
echo
exec build/bin/fieldlab-cli demo "$@"
