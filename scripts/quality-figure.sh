#!/usr/bin/env bash
# Renders docs/quality/: for each scene of the error figure, the real-time frame (16 frames of
# the temporal pipeline, god rays off: the reference has none) and the path-traced reference
# at the same size, the false-colour difference (display space), and one table row of the
# numbers `nimbus compare` prints, with the reference's time. Needs ImageMagick's convert for
# the side-by-side strips.
# Usage: scripts/quality-figure.sh [build-dir] [spp] [width] [height]   (build, 128, 160, 90)
# REFS=dir: take the references from dir (SCENE-ref.exr and the noise volumes they were rendered
# with) instead of rendering them, and write SCENE-STRIP-strip.png (STRIP=after unless set); the
# reference panel is then the middle panel of the existing SCENE-strip.png (the reference is
# deterministic, so it is that very image) unless dir holds SCENE-reference.png, and the time
# column is left empty.
# KEEP=dir: keep the rendered references (SCENE-ref.exr, SCENE-reference.png) and their noise
# volumes in dir, for a later REFS=dir run.
# SETS="key=value ...": --set overrides for the real-time frames only (e.g. an older default).
set -euo pipefail
cd "$(dirname "$0")/.."
nimbus="${1:-build}/nimbus"
spp="${2:-128}" width="${3:-160}" height="${4:-90}"
[ -x "$nimbus" ] || { echo "quality-figure: no $nimbus; build first" >&2; exit 2; }
out=docs/quality
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"
refs="${REFS:-}"
if [ -n "$refs" ]; then
  noise="$refs"
else
  noise="$work"
  "$nimbus" bake-noise --out "$work" 2>/dev/null
fi
size="--width $width --height $height"
rt_sets=()
for kv in ${SETS:-}; do rt_sets+=(--set "$kv"); done
keep="${KEEP:-}"
[ -z "$keep" ] || { mkdir -p "$keep"; cp "$work"/*.nvol "$keep"/; }
echo "| scene | PSNR linear (dB) | PSNR display (dB) | mean relative luminance error | mean abs log-luminance error | difference white at (display) | reference time (s) |"
echo "|---|---|---|---|---|---|---|"
for scene in ${SCENES:-cumulus toward-sun rain sunset stratocumulus}; do
  "$nimbus" render --noise "$noise" --scene "$scene" $size --frames 16 --no-god-rays \
    ${rt_sets[@]+"${rt_sets[@]}"} --out "$work/$scene-rt.exr" 2>/dev/null
  "$nimbus" render --noise "$noise" --scene "$scene" $size --frames 16 --no-god-rays \
    ${rt_sets[@]+"${rt_sets[@]}"} --out "$work/$scene-realtime.png" 2>/dev/null
  strip="$out/$scene-strip.png"
  if [ -n "$refs" ]; then
    cp "$refs/$scene-ref.exr" "$work/$scene-ref.exr"
    if [ -f "$refs/$scene-reference.png" ]; then
      cp "$refs/$scene-reference.png" "$work/$scene-reference.png"
    else
      convert "$strip" -crop "$((width * 3))x$((height * 3))+$((width * 3))+0" +repage \
      -filter point -resize "${width}x${height}!" "$work/$scene-reference.png"
    fi
    strip="$out/$scene-${STRIP:-after}-strip.png" seconds=""
  else
    start=$(date +%s.%N)
    "$nimbus" reference --noise "$work" --scene "$scene" $size --spp "$spp" \
      --out "$work/$scene-ref.exr" --png "$work/$scene-reference.png" 2>/dev/null
    seconds=$(printf %.0f "$(echo "$(date +%s.%N) - $start" | bc)")
    [ -z "$keep" ] || cp "$work/$scene-ref.exr" "$work/$scene-reference.png" "$keep"/
  fi
  linear=$("$nimbus" compare "$work/$scene-ref.exr" "$work/$scene-rt.exr")
  display=$("$nimbus" compare "$work/$scene-ref.exr" "$work/$scene-rt.exr" --space display \
    --diff "$work/$scene-diff.png")
  value() { sed -n "s/^$1: \([-0-9.e+inf]*\).*/\1/p"; }
  echo "| $scene | $(value PSNR <<<"$linear") | $(value PSNR <<<"$display") |" \
       "$(value 'mean relative luminance error' <<<"$linear") |" \
       "$(value 'mean abs log-luminance error' <<<"$linear") |" \
       "$(sed -n 's/.*white = error \([0-9.e+-]*\) or more.*/\1/p' <<<"$display") |" \
       "$seconds |"
  convert "$work/$scene-realtime.png" "$work/$scene-reference.png" "$work/$scene-diff.png" +append \
    +repage -filter point -resize 300% +repage "$strip"
done
