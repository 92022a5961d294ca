#!/usr/bin/env bash
# Builds the libFuzzer targets with clang and runs each for a bounded time on a copy of
# its seed corpus. Usage: scripts/fuzz.sh SECONDS_PER_TARGET JOBS
# Skipped with a message where clang++ is missing.
set -euo pipefail
seconds=${1:-30}
jobs=${2:-2}
if ! command -v clang++ >/dev/null; then
  echo "fuzz: clang++ not found, skipped"
  exit 0
fi

# target, seed corpus, dictionary (or -), maximum input length
targets=(
  "scene tests/fuzz/corpus tests/fuzz/scene.dict 4096"
  "wkt tests/fuzz/corpus-wkt tests/fuzz/wkt.dict 4096"
  "clip tests/fuzz/corpus-clip - 2048"
  "png tests/fuzz/corpus-png tests/fuzz/png.dict 4096"
  "ifs tests/fuzz/corpus-ifs tests/fuzz/scene.dict 2048"
  "obj tests/fuzz/corpus-obj - 4096"
  "gltf tests/fuzz/corpus-gltf tests/fuzz/gltf.dict 8192"
  "glut_events tests/fuzz/corpus-glut-events - 4096"
  "animation tests/fuzz/corpus-animation tests/fuzz/animation.dict 4096"
)

CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Debug -DRASTRUM_FUZZ=ON \
  -DRASTRUM_BUILD_BENCH=OFF -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" >/dev/null
names=()
for t in "${targets[@]}"; do
  read -r name _ _ _ <<<"$t"
  names+=("rastrum_fuzz_$name")
done
cmake --build build-fuzz -j "$jobs" --target "${names[@]}"

# One target on a fresh copy of its corpus; its log stays in build-fuzz.
run_target() {
  local name corpus dict max_len
  read -r name corpus dict max_len <<<"$1"
  local work=build-fuzz/corpus-$name
  rm -rf "$work" && mkdir -p "$work" && cp "$corpus"/* "$work"/
  local args=(-max_total_time="$seconds" -rss_limit_mb=2048 -max_len="$max_len")
  [ "$dict" != - ] && args+=(-dict="$dict")
  local log=build-fuzz/fuzz-$name.log
  if ! "build-fuzz/bin/rastrum_fuzz_$name" "${args[@]}" "$work" 2>"$log"; then
    tail -50 "$log"
    echo "fuzz: rastrum_fuzz_$name failed (log: $log)" >&2
    return 1
  fi
  echo "fuzz $name: $(tail -1 "$log")"
}

# The targets run `jobs` at a time (each fuzzer is one process on one core).
pids=()
failed=0
for t in "${targets[@]}"; do
  run_target "$t" &
  pids+=($!)
  if [ ${#pids[@]} -ge "$jobs" ]; then
    wait "${pids[0]}" || failed=1
    pids=("${pids[@]:1}")
  fi
done
for p in "${pids[@]}"; do
  wait "$p" || failed=1
done
exit $failed
