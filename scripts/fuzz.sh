#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) in build-fuzz and runs each for
# SECONDS (default 60) on a copy of its seed corpus in fuzz/corpus/. Exits non-zero when a target
# finds a crash, a hang (> 10 s per input) or a sanitizer report; the reproducer is left in
# build-fuzz/findings/TARGET/. Usage: scripts/fuzz.sh [SECONDS] [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(config scene set plan sweep_plan model_seal eth_ucy recording mixture planner checkpoint)
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSINAV_FUZZ=ON \
  -DSINAV_WITH_TORCH=OFF -DSINAV_WITH_PYTHON=OFF -DSINAV_BUILD_TESTS=OFF \
  -DSINAV_BUILD_BENCH=OFF >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target "${targets[@]/#/fuzz_}" >/dev/null
status=0
for t in "${targets[@]}"; do
  work="build-fuzz/corpus/$t"
  findings="build-fuzz/findings/$t"
  rm -rf "$work" && mkdir -p "$work" "$findings"
  cp fuzz/corpus/"$t"/* "$work"/
  echo "fuzz_$t: ${seconds} s"
  if ! build-fuzz/fuzz/fuzz_"$t" "$work" -max_total_time="$seconds" -max_len=65536 -timeout=10 \
      -rss_limit_mb=2048 -artifact_prefix="$findings/" -print_final_stats=1 \
      >"$findings/log.txt" 2>&1; then
    echo "fuzz_$t FOUND A PROBLEM: $(ls "$findings" | grep -v log.txt | head -3)"
    tail -30 "$findings/log.txt"
    status=1
  else
    grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$findings/log.txt" | tr '\n' ' '
    echo
  fi
done
exit "$status"
