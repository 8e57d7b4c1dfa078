#!/usr/bin/env bash
# Scores one setting of the lighting keys against existing path-traced references: renders the
# real-time frame of each scene of the error figure (160x90, 16 frames, god rays off, as
# scripts/quality-figure.sh does) with the given --set overrides and prints `nimbus compare`'s
# mean relative luminance error per scene and their mean, on one line.
# REFS holds SCENE-ref.exr for each scene and the noise volumes they were rendered with.
# Usage: scripts/octave-tune.sh REFS [KEY=VALUE]...   (BUILD=build, SCENES=the five)
set -euo pipefail
cd "$(dirname "$0")/.."
refs="${1:?usage: scripts/octave-tune.sh REFS [KEY=VALUE]...}"
shift
nimbus="${BUILD:-build}/nimbus"
[ -x "$nimbus" ] || { echo "octave-tune: no $nimbus; build first" >&2; exit 2; }
sets=()
for kv in "$@"; do sets+=(--set "$kv"); done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
line="" sum=0 n=0
for scene in ${SCENES:-cumulus toward-sun rain sunset stratocumulus}; do
  "$nimbus" render --noise "$refs" --scene "$scene" --width 160 --height 90 --frames 16 \
    --no-god-rays ${sets[@]+"${sets[@]}"} --out "$work/$scene.exr" 2>/dev/null
  err=$("$nimbus" compare "$refs/$scene-ref.exr" "$work/$scene.exr" |
    sed -n 's/^mean relative luminance error: \([-0-9.e+]*\).*/\1/p')
  line+="$scene $err  "
  sum=$(echo "$sum + $err" | bc -l) n=$((n + 1))
done
printf '%smean %.4f  %s\n' "$line" "$(echo "$sum / $n" | bc -l)" "$*"
