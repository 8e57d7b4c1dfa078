#!/usr/bin/env bash
# Renders docs/gallery/: every shipped scene at 1280x720 (16 frames of the temporal pipeline), a
# few debug views of the default scene, and a 48-frame moving-camera sequence of the default
# scene at 640x360 (an animated GIF and a strip of frames; needs ImageMagick's convert).
# Usage: cmake/make-gallery.sh [build-dir]   (default: build)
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
  "$nimbus" render --noise "$noise" --scene "$scene" --width 1280 --height 720 --frames 16 \
    --out "$out/$name.png"
done
for view in weather density steps light-density; do
  "$nimbus" render --noise "$noise" --debug-view "$view" --width 640 --height 360 --frames 1 \
    --out "$out/debug-$view.png"
done

# The atmosphere: a time-of-day strip of one view, twilight, overcast, cloud shadows from above,
# the two sky models (scene files beside them); 4 frames, to keep the renders affordable on a CPU.
for scene in docs/gallery/atmosphere/*.json; do
  "$nimbus" render --noise "$noise" --scene "$scene" --width 1280 --height 720 --frames 4 \
    --out "docs/gallery/atmosphere/$(basename "$scene" .json).png"
done
# The two sky models of one view side by side: Preetham left, the atmosphere right.
convert docs/gallery/atmosphere/sky-preetham.png docs/gallery/atmosphere/sky-atmosphere.png \
  -resize 640x360 +append docs/gallery/atmosphere/sky-models.png

# One image per cloud genus of the genera profile table (scene files beside them).
for scene in docs/gallery/genera/*.json; do
  "$nimbus" render --noise "$noise" --scene "$scene" --width 1280 --height 720 --frames 8 \
    --out "docs/gallery/genera/$(basename "$scene" .json).png"
done

# Moving camera: the default scene panning 1 degree a frame while the wind blows.
cat > "$noise/pan.json" <<'JSON'
{ "camera": { "pitch_deg": 10, "yaw_deg": -20 }, "sun": { "elevation_deg": 30, "azimuth_deg": 200 },
  "path": { "yaw_dps": 30 }, "wind": { "speed_mps": 40 } }
JSON
"$nimbus" render --noise "$noise" --scene "$noise/pan.json" --width 640 --height 360 --frames 48 \
  --out "$noise/pan_%02d.png"
convert -delay 4 -loop 0 "$noise"/pan_*.png -resize 480x270 -layers Optimize "$out/pan.gif"
convert "$noise/pan_08.png" "$noise/pan_24.png" "$noise/pan_40.png" "$noise/pan_47.png" +append \
  -resize 1280x "$out/pan-strip.png"

# Thunderstorm: 2 s of the storm scene in real time (four flashes of its seeded bolts) and one
# flash at 1280x720.
"$nimbus" render --noise "$noise" --scene scenes/storm.json --set time_s=3.4 --width 480 \
  --height 270 --frames 60 --out "$noise/storm_%02d.png"
convert -delay 3 -loop 0 "$noise"/storm_*.png -layers Optimize "$out/storm.gif"
"$nimbus" render --noise "$noise" --scene scenes/storm.json --set time_s=3.55 --width 1280 \
  --height 720 --frames 1 --no-temporal --out "$out/storm-flash.png"

# Weather over time: a front passing in the front scene's 48 frames (10 s each), as a GIF, and
# one 1280x720 still half-way through the transition.
"$nimbus" render --noise "$noise" --scene scenes/front.json --width 480 --height 270 --frames 48 \
  --out "$noise/front_%04d.png"
convert -delay 12 -loop 0 "$noise"/front_00*.png -colors 128 -layers Optimize "$out/front.gif"
"$nimbus" render --noise "$noise" --scene scenes/front.json --width 1280 --height 720 --frames 25 \
  --out "$out/front-mid.png"
