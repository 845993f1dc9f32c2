#!/usr/bin/env bash
# Regenerates every picture in docs/screenshots/ (the README's and the guide's) from the gallery,
# with the built binaries: scripts/screenshots.sh [BIN_DIR, default build/bin].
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
# Presentation mode as a class sees it on a 1080p projector: the window's own F11 (--presentation)
# on an offscreen screen of 1920 × 1080 (the offscreen platform's screen is 800 × 600 otherwise).
screen=$(mktemp --suffix=.json)
cat > "$screen" <<'JSON'
{"screens": [{"name": "Projector", "x": 0, "y": 0, "width": 1920, "height": 1080, "logicalDpi": 96, "logicalBaseDpi": 96, "dpr": 1}]}
JSON
QT_QPA_PLATFORM="offscreen:configfile=$screen" "$bin/fieldlab" resources/scenes/10-arenstorf.json --presentation \
  --screenshot "$out/window-presentation.png"
rm -f "$screen"
# Every lesson of the gallery, for docs/guide.md (and the README's table), drawn from the scene itself.
for scene in resources/scenes/*.json; do
  name=$(basename "$scene" .json)
  "$bin/fieldlab-cli" render "$scene" -o "$out/$name.png" --size 1200x750
done
