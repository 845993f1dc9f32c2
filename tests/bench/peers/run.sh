#!/usr/bin/env bash
# Installs the peers' Debian packages (libboost-dev, libgsl-dev, libsundials-dev) and FieldLab's own
# when they are missing, builds fieldlab-bench-peers (Release) into build-peers/ and runs it.
# Arguments go to the program, e.g. `tests/bench/peers/run.sh --quick > peers.md`.
# FIELDLAB_PEERS_BUILD_DIR overrides the build directory.
set -euo pipefail
cd "$(dirname "$0")/../../.."
source scripts/deps.sh
fieldlab_ensure_packages "${FIELDLAB_BUILD_PACKAGES[@]}" libboost-dev libgsl-dev libsundials-dev
dir=${FIELDLAB_PEERS_BUILD_DIR:-build-peers}
# Release whatever the directory held before: the figures are meant to be optimised code's.
cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$dir" --target fieldlab-bench-peers -j"$(nproc)" >&2
exec "$dir/bin/fieldlab-bench-peers" "$@"
