#!/usr/bin/env bash
# Speed and quality of a Nimbus build against a baseline build, from one run on one machine.
#
# usage: scripts/speed-vs-baseline.sh BASELINE_BINARY [NEW_BINARY]
#   NEW_BINARY defaults to build/nimbus of this repository. Builds nothing.
#
# 1. Speed: `nimbus profile` of the default scene at each resolution, the two builds interleaved
#    (baseline, new, baseline, new, ... ROUNDS rounds), so a slow spell of a shared machine hits
#    both. Per build the median over rounds of the frame's and the cloud pass's median GPU time
#    (the cloud pass: every pass whose name begins with "cloud trace"); per round the ratio
#    baseline / new of the frame, and its median.
# 2. Quality: for every shipped scene (scenes/*.json) at QUALITY_SIZE, a converged reference
#    rendered by the NEW build (full resolution, --no-temporal, every optimise.* switch off as
#    `nimbus scene-keys` lists them, STEPS_FACTOR x the default march steps but at least
#    REF_MIN_STEPS-REF_MAX_STEPS, REF_FRAMES jittered
#    frames averaged), then each build's default frame (`render --out x.exr`, 8 frames) and its
#    PSNR against the reference by the NEW build's `nimbus compare` (linear RGB, peak: the
#    reference's largest value). Only the reference uses scene keys, so a baseline that lacks
#    newer keys still works; a scene the baseline cannot render shows "n/a".
#
# Prints both tables as Markdown and writes them to SPEED_OUT (default docs/bench/speed.md,
# replaced only when the run completes), and the GPU-time table as a bar chart beside it
# (speed.svg). Settings (environment):
#   ROUNDS=3  RESOLUTIONS="640x360 1280x720 1920x1080"  QUALITY_SIZE=320x180
#   REF_FRAMES=16  STEPS_FACTOR=4  REF_MIN_STEPS=192  REF_MAX_STEPS=512
#   SCENES="all shipped"  SKIP_SPEED=0  SKIP_QUALITY=0
#   SKIP_GPU_TIMES=0 (1: only the CPU-time table of step 1)
# Step 1 also measures the CPU time per frame of each build's `render` process (see cpu_ms),
# the steadier figure on a shared CPU.
# Frames per timing run fall with the resolution (8, 4, 2 measured after 1-2 warm-up) so the
# whole script stays around 20 minutes on a 2-core CPU with lavapipe.
set -euo pipefail

usage="usage: scripts/speed-vs-baseline.sh BASELINE_BINARY [NEW_BINARY]"
if [ $# -lt 1 ] || [ $# -gt 2 ] || [ "${1:-}" = "-h" ] || [ "${1:-}" = "--help" ]; then
  echo "$usage" >&2
  exit 2
fi
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
baseline=$1
new=${2:-$repo/build/nimbus}
for bin in "$baseline" "$new"; do
  if [ ! -x "$bin" ] || [ -d "$bin" ]; then
    echo "speed-vs-baseline: '$bin' is not an executable; $usage" >&2
    exit 2
  fi
done
baseline=$(realpath "$baseline")
new=$(realpath "$new")

ROUNDS=${ROUNDS:-3}
RESOLUTIONS=${RESOLUTIONS:-640x360 1280x720 1920x1080}
QUALITY_SIZE=${QUALITY_SIZE:-320x180}
REF_FRAMES=${REF_FRAMES:-16}
STEPS_FACTOR=${STEPS_FACTOR:-4}
REF_MIN_STEPS=${REF_MIN_STEPS:-192}
REF_MAX_STEPS=${REF_MAX_STEPS:-512}
SCENES=${SCENES:-$(for f in "$repo"/scenes/*.json; do basename "$f" .json; done)}
SKIP_SPEED=${SKIP_SPEED:-0}
SKIP_QUALITY=${SKIP_QUALITY:-0}
SPEED_OUT=${SPEED_OUT:-$repo/docs/bench/speed.md}
for n in "$ROUNDS" "$REF_FRAMES" "$STEPS_FACTOR" "$REF_MIN_STEPS" "$REF_MAX_STEPS"; do
  case $n in '' | *[!0-9]* | 0) echo "speed-vs-baseline: ROUNDS, REF_FRAMES, STEPS_FACTOR, REF_MIN_STEPS and REF_MAX_STEPS must be whole numbers >= 1" >&2; exit 2 ;; esac
done
if [ "$REF_MIN_STEPS" -gt 512 ] || [ "$REF_MAX_STEPS" -gt 1024 ] || [ "$REF_MIN_STEPS" -gt "$REF_MAX_STEPS" ]; then
  echo "speed-vs-baseline: need REF_MIN_STEPS <= 512, REF_MAX_STEPS <= 1024 and REF_MIN_STEPS <= REF_MAX_STEPS (march.* ranges)" >&2
  exit 2
fi
if [ ! -d "$(dirname "$SPEED_OUT")" ]; then
  echo "speed-vs-baseline: folder of SPEED_OUT '$SPEED_OUT' does not exist" >&2
  exit 2
fi

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
trap 'exit 130' INT TERM  # so that the EXIT trap cleans up after a signal too
report=$tmp/report.md

say() { echo "$@" | tee -a "$report"; }
median() { sort -g | awk '{ v[NR] = $1 } END { if (NR == 0) print "nan"; else if (NR % 2) print v[(NR + 1) / 2]; else print (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
# The median column of `nimbus profile`'s table: fields are name..., median, min, max, share, cpu.
frame_ms() { awk '$1 == "frame" { print $(NF - 4) }' "$1"; }
cloud_ms() { awk '/^cloud trace/ { s += $(NF - 4); n++ } END { if (n) print s; else print "nan" }' "$1"; }
# Measured frames and warm-up per resolution: fewer as frames get dearer.
frames_for() {
  local px=$(( ${1%x*} * ${1#*x} ))
  if [ $px -le 230400 ]; then echo "8 2"; elif [ $px -le 921600 ]; then echo "4 1"; else echo "2 1"; fi
}

say "Baseline: \`$(basename "$baseline")\`; new: \`$(basename "$new")\`."
say "Device: $("$new" devices 2>/dev/null | sed -n 's/^selected: //p' | head -n1)."
say "Date: $(date -u +%Y-%m-%d). One run of \`scripts/speed-vs-baseline.sh\`, builds interleaved."
say ""

# CPU seconds of a whole `render` process (user + system, lavapipe's worker threads included),
# in ms: bash's `time` reports the children's CPU time.
cpu_ms() {
  local TIMEFORMAT='%3U %3S'
  { time "$@" >/dev/null 2>&1; } 2>&1 | awk '{ printf "%.0f\n", ($1 + $2) * 1000 }'
}

if [ "$SKIP_SPEED" = 0 ]; then
  # On a shared CPU the wall-clock (GPU-timer) times swing by a third between identical runs;
  # the CPU time a frame costs swings far less. Per build and resolution:
  # (cpu(N + 1 frames) - cpu(1 frame)) / N, which leaves out start-up and the noise bake; the
  # fastest of the rounds (contention only ever adds time).
  say "## Speed: default scene, CPU time per frame"
  say ""
  say "| resolution | frames x rounds | baseline CPU ms/frame | new CPU ms/frame | ratio per round | ratio of the fastest |"
  say "|---|---:|---:|---:|---|---:|"
  for res in $RESOLUTIONS; do
    read -r frames warmup <<<"$(frames_for "$res")"
    : >"$tmp/a_cpu"; : >"$tmp/b_cpu"; : >"$tmp/cpu_ratio"
    for ((round = 1; round <= ROUNDS; ++round)); do
      for side in a b; do
        bin=$baseline; [ $side = b ] && bin=$new
        echo "cpu: $res round $round/$ROUNDS $( [ $side = a ] && echo baseline || echo new )" >&2
        args=(render --width "${res%x*}" --height "${res#*x}" --out "$tmp/cpu.png")
        one=$(cpu_ms "$bin" "${args[@]}" --frames 1)
        many=$(cpu_ms "$bin" "${args[@]}" --frames $((frames + 1)))
        echo $(( (many - one) / frames )) >>"$tmp/${side}_cpu"
      done
      awk -v a="$(tail -n1 "$tmp/a_cpu")" -v b="$(tail -n1 "$tmp/b_cpu")" 'BEGIN { printf "%.2f\n", a / b }' >>"$tmp/cpu_ratio"
    done
    a_best=$(sort -g "$tmp/a_cpu" | head -n1); b_best=$(sort -g "$tmp/b_cpu" | head -n1)
    say "| $res | $frames x $ROUNDS | $a_best | $b_best | $(paste -sd' ' "$tmp/cpu_ratio") | $(awk -v a="$a_best" -v b="$b_best" 'BEGIN { printf "%.2f", a / b }') |"
  done
  say ""
  say "Machine load (1-minute average) at the end: $(cut -d' ' -f1 /proc/loadavg)."
  say ""
fi

if [ "$SKIP_SPEED" = 0 ] && [ "${SKIP_GPU_TIMES:-0}" = 0 ]; then
  say "## Speed: default scene, median GPU time"
  say ""
  say "| resolution | frames x rounds | baseline frame ms | new frame ms | baseline cloud ms | new cloud ms | frame ratio per round | median ratio |"
  say "|---|---:|---:|---:|---:|---:|---|---:|"
  for res in $RESOLUTIONS; do
    read -r frames warmup <<<"$(frames_for "$res")"
    : >"$tmp/a_frame"; : >"$tmp/b_frame"; : >"$tmp/a_cloud"; : >"$tmp/b_cloud"; : >"$tmp/ratio"
    for ((round = 1; round <= ROUNDS; ++round)); do
      for side in a b; do
        bin=$baseline; [ $side = b ] && bin=$new
        echo "speed: $res round $round/$ROUNDS $( [ $side = a ] && echo baseline || echo new )" >&2
        "$bin" profile --width "${res%x*}" --height "${res#*x}" --frames "$frames" --warmup "$warmup" >"$tmp/profile_$side.txt"
        frame_ms "$tmp/profile_$side.txt" >>"$tmp/${side}_frame"
        cloud_ms "$tmp/profile_$side.txt" >>"$tmp/${side}_cloud"
      done
      awk -v a="$(tail -n1 "$tmp/a_frame")" -v b="$(tail -n1 "$tmp/b_frame")" 'BEGIN { printf "%.2f\n", a / b }' >>"$tmp/ratio"
    done
    say "| $res | $frames x $ROUNDS | $(median <"$tmp/a_frame") | $(median <"$tmp/b_frame") | $(median <"$tmp/a_cloud") | $(median <"$tmp/b_cloud") | $(paste -sd' ' "$tmp/ratio") | $(median <"$tmp/ratio") |"
    echo "$res $(median <"$tmp/a_frame") $(median <"$tmp/b_frame") $(median <"$tmp/ratio")" >>"$tmp/chart"
  done
  # The chart: per resolution, both builds' median frame as bars (scaled to the slowest), the
  # ratio above them; written beside SPEED_OUT as its .svg.
  awk 'BEGIN { n = 0; top = 0 }
    { res[n] = $1; a[n] = $2; b[n] = $3; r[n] = $4; if ($2 > top) top = $2; if ($3 > top) top = $3; n++ }
    END {
      w = 120 * n + 80; h = 300
      printf "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" font-family=\"sans-serif\" font-size=\"12\">\n", w, h
      printf "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n"
      printf "<text x=\"10\" y=\"18\">default frame, median GPU ms: baseline (grey) and new (blue)</text>\n"
      for (i = 0; i < n; i++) {
        x = 60 + 120 * i; ha = 200 * a[i] / top; hb = 200 * b[i] / top
        printf "<rect x=\"%d\" y=\"%.1f\" width=\"40\" height=\"%.1f\" fill=\"#999\"/>\n", x, 250 - ha, ha
        printf "<rect x=\"%d\" y=\"%.1f\" width=\"40\" height=\"%.1f\" fill=\"#3b7dd8\"/>\n", x + 42, 250 - hb, hb
        printf "<text x=\"%d\" y=\"%.1f\">%.0f</text><text x=\"%d\" y=\"%.1f\">%.0f</text>\n", x, 246 - ha, a[i], x + 42, 246 - hb, b[i]
        printf "<text x=\"%d\" y=\"268\">%s</text><text x=\"%d\" y=\"284\">%.2fx</text>\n", x + 10, res[i], x + 28, r[i]
      }
      print "</svg>"
    }' "$tmp/chart" >"$tmp/chart.svg"
  say ""
  say "Ratio: baseline frame time / new frame time in the same round (above 1: the new build is faster)."
  say ""
fi

if [ "$SKIP_QUALITY" = 0 ]; then
  qw=${QUALITY_SIZE%x*}; qh=${QUALITY_SIZE#*x}
  keys=$("$new" scene-keys)
  default_of() { awk -F'|' -v k="\`$1\`" '{ gsub(/ /, "", $2) } $2 == k { gsub(/ /, "", $5); print $5 }' <<<"$keys"; }
  min_steps=$(default_of march.min_steps); max_steps=$(default_of march.max_steps)
  for n in "$min_steps" "$max_steps"; do
    case $n in '' | *[!0-9]*)
      echo "speed-vs-baseline: cannot read the default march steps from '$new scene-keys'" >&2; exit 1 ;;
    esac
  done
  # STEPS_FACTOR x the new build's default steps, but never fewer than REF_MIN_STEPS and
  # REF_MAX_STEPS (default 192 and 512: 4 x 50b4465's 48 and 128), so that a build whose default
  # takes fewer steps is not judged against a less converged reference.
  ref_min=$((min_steps * STEPS_FACTOR)); ref_max=$((max_steps * STEPS_FACTOR))
  [ "$ref_min" -ge "$REF_MIN_STEPS" ] || ref_min=$REF_MIN_STEPS
  [ "$ref_max" -ge "$REF_MAX_STEPS" ] || ref_max=$REF_MAX_STEPS
  ref_sets=()
  switches=""
  for key in $(awk -F'|' '{ gsub(/[ `]/, "", $2) } $2 ~ /^optimise\./ { print $2 }' <<<"$keys"); do
    ref_sets+=(--set "$key=false")
    switches="$switches \`$key\`"
  done
  ref_sets+=(--set "march.min_steps=$ref_min" --set "march.max_steps=$ref_max")
  say "## Quality: PSNR against a converged reference, $QUALITY_SIZE"
  say ""
  say "Reference (new build): full resolution (\`--no-temporal\`), off:$switches; march steps"
  say "$ref_min-$ref_max ($STEPS_FACTOR x the default of $min_steps-$max_steps, at least $REF_MIN_STEPS-$REF_MAX_STEPS), $REF_FRAMES jittered frames averaged. Each build's"
  say "default frame: \`render --scene S --width $qw --height $qh --out x.exr\` (8 frames). PSNR by the new build's"
  say "\`nimbus compare\` on linear RGB, peak the reference's largest value. Higher is better."
  say ""
  say "| scene | baseline dB | new dB | new - baseline |"
  say "|---|---:|---:|---:|"
  psnr_of() { "$new" compare "$1" "$2" | awk '/^PSNR:/ { print $2 }'; }
  for scene in $SCENES; do
    echo "quality: $scene (reference, $REF_FRAMES frames)" >&2
    "$new" render --scene "$scene" --width "$qw" --height "$qh" --frames "$REF_FRAMES" --no-temporal \
      "${ref_sets[@]}" --out "$tmp/ref_$scene.exr" >/dev/null
    result=()
    for bin in "$baseline" "$new"; do
      if "$bin" render --scene "$scene" --width "$qw" --height "$qh" --out "$tmp/frame_$scene.exr" >/dev/null 2>&1; then
        result+=("$(psnr_of "$tmp/ref_$scene.exr" "$tmp/frame_$scene.exr")")
      else
        result+=("n/a")
      fi
    done
    delta=$(awk -v a="${result[0]}" -v b="${result[1]}" 'BEGIN { if (a ~ /^[0-9.]+$/ && b ~ /^[0-9.]+$/) printf "%+.2f", b - a; else print "n/a" }')
    say "| $scene | ${result[0]} | ${result[1]} | $delta |"
  done
  say ""
fi

cp "$report" "$SPEED_OUT.tmp" && mv "$SPEED_OUT.tmp" "$SPEED_OUT"
echo "wrote $SPEED_OUT" >&2
if [ -s "$tmp/chart.svg" ]; then
  cp "$tmp/chart.svg" "${SPEED_OUT%.md}.svg.tmp" && mv "${SPEED_OUT%.md}.svg.tmp" "${SPEED_OUT%.md}.svg"
  echo "wrote ${SPEED_OUT%.md}.svg" >&2
fi
