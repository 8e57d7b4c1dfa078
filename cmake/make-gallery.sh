#!/usr/bin/env bash
# Renders docs/gallery/: every shipped scene at 1280x720 (4 accumulated frames) and a few debug
# views of the default scene. Usage: cmake/make-gallery.sh [build-dir]   (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
nimbus="${1:-build}/nimbus"
[ -x "$nimbus" ] || { echo "make-gallery: no $nimbus; build first" >&2; exit 2; }
out=docs/gallery
noise=$(mktemp -d)
trap 'rm -rf "$noise"' EXIT
mkdir -p "$out"
"$nimbus" bake-noise --out "$noise"
for scene in scenes/*.json; do
  name=$(basename "$scene" .json)
  "$nimbus" render --noise "$noise" --scene "$scene" --width 1280 --height 720 --frames 4 \
    --out "$out/$name.png"
done
for view in weather density steps light-density; do
  "$nimbus" render --noise "$noise" --debug-view "$view" --width 640 --height 360 --frames 1 \
    --out "$out/debug-$view.png"
done
