#!/usr/bin/env bash
# Runs every corpus program through the rastrum build and the Mesa build, compares their
# frames with gl_image_compare and prints one line per program. Fails when a program
# crashes, writes fewer frames than asked, prints other text than the Mesa build (standard
# output only), or has more unexplained pixels than tolerances.txt allows.
#
# run_corpus.sh --programs "a;b;..." --rastrum DIR --mesa DIR --compare EXE
#               --tolerances FILE --work DIR [--only NAME]
set -u

programs="" rastrum_dir="" mesa_dir="" compare="" tolerances="" work="" only=""
while [ $# -gt 0 ]; do
  case "$1" in
    --programs) programs="$2"; shift 2 ;;
    --rastrum) rastrum_dir="$2"; shift 2 ;;
    --mesa) mesa_dir="$2"; shift 2 ;;
    --compare) compare="$2"; shift 2 ;;
    --tolerances) tolerances="$2"; shift 2 ;;
    --work) work="$2"; shift 2 ;;
    --only) only="$2"; shift 2 ;;
    *) echo "run_corpus.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
for v in programs rastrum_dir mesa_dir compare tolerances work; do
  if [ -z "${!v}" ]; then echo "run_corpus.sh: --${v%_dir} is required" >&2; exit 2; fi
done

# The runs change directory: every path is made absolute first.
mkdir -p "$work"
rastrum_dir=$(realpath "$rastrum_dir") mesa_dir=$(realpath "$mesa_dir")
compare=$(realpath "$compare") tolerances=$(realpath "$tolerances") work=$(realpath "$work")

# Frames, a fixed clock step and one thread each, so the two builds share the 2 cores and
# every run is reproducible.
step_ms=40
run_one() {  # run_one BINARY OUTDIR FRAMES LOG
  mkdir -p "$2"
  rm -f "$2"/frame-*.png
  (cd "$2" && RASTRUM_GLUT_FRAMES="$3" RASTRUM_GLUT_WRITE=all \
     RASTRUM_GLUT_OUTPUT="$2/frame-%04d.png" RASTRUM_GLUT_STEP_MS=$step_ms \
     RASTRUM_GLUT_THREADS=1 LP_NUM_THREADS=1 timeout 60 "$1" >"$4" 2>"$4.err")
}

mkdir -p "$work"
markdown="$work/results.md"
failures=0
start=$(date +%s)
printf '%-30s %6s %8s %8s %11s %4s %9s  %s\n' program frames ">1" ">8" unexplained max tolerance status
{
  echo "| program | frames | pixels > 1 | pixels > 8 | unexplained | max diff | tolerance |"
  echo "|---|---:|---:|---:|---:|---:|---:|"
} >"$markdown"

IFS=';' read -r -a names <<<"$programs"
for name in "${names[@]}"; do
  [ -n "$only" ] && [ "$name" != "$only" ] && continue
  line=$(grep -E "^$name[[:space:]]" "$tolerances" | head -n 1)
  if [ -z "$line" ]; then
    printf '%-30s %s\n' "$name" "FAIL: no line in tolerances.txt"
    failures=$((failures + 1))
    continue
  fi
  read -r _ frames allowed _ <<<"$line"
  dir="$work/$name"
  run_one "$rastrum_dir/$name" "$dir/rastrum" "$frames" "$dir/rastrum.log" &
  pid_r=$!
  run_one "$mesa_dir/$name" "$dir/mesa" "$frames" "$dir/mesa.log" &
  pid_m=$!
  wait $pid_r; rc_r=$?
  wait $pid_m; rc_m=$?
  status="ok"
  if [ $rc_r -ne 0 ]; then status="FAIL: rastrum build exited with $rc_r"; fi
  if [ $rc_m -ne 0 ]; then status="FAIL: Mesa build exited with $rc_m"; fi
  over1=0 over8=0 unexplained=0 max=0 compared=0
  if [ "$status" = ok ]; then
    for ((f = 0; f < frames; ++f)); do
      frame=$(printf 'frame-%04d.png' "$f")
      if [ ! -f "$dir/rastrum/$frame" ] || [ ! -f "$dir/mesa/$frame" ]; then
        status="FAIL: $frame missing"
        break
      fi
      if ! out=$("$compare" "$dir/rastrum/$frame" "$dir/mesa/$frame" \
                 --diff-out "$dir/diff-$(printf '%04d' "$f").png" 2>&1); then
        status="FAIL: $out"
        break
      fi
      compared=$((compared + 1))
      for kv in $out; do
        key=${kv%%=*} value=${kv#*=}
        case $key in
          over1) over1=$((over1 + value)) ;;
          over8) over8=$((over8 + value)) ;;
          unexplained) unexplained=$((unexplained + value)) ;;
          max) [ "$value" -gt "$max" ] && max=$value ;;
        esac
      done
    done
  fi
  # What a program prints (a feedback or selection buffer, queried state) must be the
  # same text from both builds.
  if [ "$status" = ok ] && ! cmp -s "$dir/rastrum.log" "$dir/mesa.log"; then
    status="FAIL: printed output differs"
    diff "$dir/mesa.log" "$dir/rastrum.log" | head -n 20 | sed 's/^/    /'
  fi
  if [ "$status" = ok ] && [ "$unexplained" -gt "$allowed" ]; then
    status="FAIL: $unexplained unexplained pixels, tolerance $allowed"
  fi
  [ "$status" = ok ] || failures=$((failures + 1))
  printf '%-30s %6s %8s %8s %11s %4s %9s  %s\n' "$name" "$compared" "$over1" "$over8" \
    "$unexplained" "$max" "$allowed" "$status"
  echo "| $name | $compared | $over1 | $over8 | $unexplained | $max | $allowed |" >>"$markdown"
done

echo "corpus: ${#names[@]} programs, $failures failing, $(( $(date +%s) - start )) s"
echo "frames, difference pictures and the table in Markdown: $work"
[ $failures -eq 0 ]
