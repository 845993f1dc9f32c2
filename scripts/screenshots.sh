#!/usr/bin/env bash
# Regenerates the pictures in docs/screenshots/ from the gallery, with the built binaries.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/bin}
out=docs/screenshots
mkdir -p "$out"
export QT_QPA_PLATFORM=offscreen
"$bin/fieldlab" --screenshot "$out/window.png"
"$bin/fieldlab" resources/scenes/15-drawn-field.json --screenshot "$out/window-drawn-field.png"
# Van der Pol with its phase-plane layers switched on (the lesson itself shows them off).
phase=$(mktemp --suffix=.json)
sed 's/"show": {/"show": {"nullclines": true, "equilibria": true, "periods": true,/' \
  resources/scenes/07-van-der-pol.json > "$phase"
"$bin/fieldlab" "$phase" --screenshot "$out/window-van-der-pol-phase.png"
rm -f "$phase"
for scene in 01-euler-spiral 03-stiff-drift 10-arenstorf 20-cloth 21-bouncing-ball; do
  "$bin/fieldlab-cli" render "resources/scenes/$scene.json" -o "$out/$scene.png" --size 1200x750
done
