#!/usr/bin/env bash
# W7 end to end: whole processes, files read from and written to local disk.
#
#   bench/w7_end_to_end.sh [BUILD_DIR [WORK_DIR]]
#
# Writes the W7 picture as PGM and PNG (rastrum_w7_input), then times each command as the
# workload definition asks: one warm-up run, then the median of 3 runs, nothing subtracted.
# ImageMagick runs on the PGM (the definition's anchors, PBM or null: output) and on the
# PNG with PNG output (the same files rastrum reads and writes). The fraction of white
# pixels in every output is printed as a check.
set -euo pipefail

build=$(cd "${1:-build}" && pwd)
work=${2:-$(mktemp -d)}
mkdir -p "$work"

# The Debian binary by its own name: another `convert` earlier on PATH may be a wrapper.
if command -v convert-im6.q16 >/dev/null 2>&1; then
  im=convert-im6.q16
else
  im=convert
fi

"$build/bin/rastrum_w7_input" "$work"

now_ns() { date +%s%N; }

# median_ms CMD...: one warm-up, three timed runs, prints the median in milliseconds.
median_ms() {
  "$@" >/dev/null 2>&1
  local times=()
  for _ in 1 2 3; do
    local t0 t1
    t0=$(now_ns)
    "$@" >/dev/null 2>&1
    t1=$(now_ns)
    times+=($(((t1 - t0) / 1000)))
  done
  printf '%s\n' "${times[@]}" | sort -n | sed -n 2p | awk '{ printf "%.1f", $1 / 1000 }'
}

white_fraction() { "$im" "$1" -format '%[fx:mean]' info:; }

report() {  # name, milliseconds, output file (or -)
  local name=$1 ms=$2 out=$3 white=-
  [[ $out != - ]] && white=$(white_fraction "$out")
  local rate
  rate=$(awk -v ms="$ms" 'BEGIN { printf "%.1f", 16.777216 / (ms / 1000) }')
  printf '%-36s %9s ms %8s Mpixel/s   white %s\n' "$name" "$ms" "$rate" "$white"
}

cd "$work"
echo "W7 end to end in $work ($("$im" -version | head -1 | cut -d' ' -f2-3))"
report imagemagick-FS-monochrome \
  "$(median_ms "$im" w7.pgm -dither FloydSteinberg -monochrome im_fs.pbm)" im_fs.pbm
report imagemagick-threshold50 "$(median_ms "$im" w7.pgm -threshold 50% im_th.pbm)" im_th.pbm
report imagemagick-FS-monochrome-to-null \
  "$(median_ms "$im" w7.pgm -dither FloydSteinberg -monochrome null:)" -
report imagemagick-threshold50-to-null "$(median_ms "$im" w7.pgm -threshold 50% null:)" -
report imagemagick-FS-monochrome-png \
  "$(median_ms "$im" w7.png -dither FloydSteinberg -monochrome im_fs.png)" im_fs.png

rastrum="$build/bin/rastrum"
if [[ -x $rastrum ]] && "$rastrum" dither --help >/dev/null 2>&1; then
  report rastrum-dither-floyd-steinberg \
    "$(median_ms "$rastrum" dither w7.png -o rastrum_fs.png --method floyd-steinberg --levels 2)" \
    rastrum_fs.png
else
  echo "rastrum-dither-floyd-steinberg: $rastrum has no dither command, not measured"
fi
