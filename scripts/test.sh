#!/usr/bin/env bash
# The test command: installs dependencies, builds, runs every test (CTest, the Python package's
# with the peers of ../shared/peers/python when they are there), then builds the core
# without libtorch and Python, with AddressSanitizer + UndefinedBehaviorSanitizer, and runs those
# tests again (SINAV_SKIP_SANITIZE=1 skips that part), then fuzzes the config, scene, --set,
# calibration-plan, sweep-plan, model-seal, ETH/UCY and checkpoint readers, recordings through
# SINAV_DATA_DIR, scenario names and the planners' inputs for SINAV_FUZZ_SECONDS (default 10) each
# with clang's libFuzzer (SINAV_FUZZ_SECONDS=0 skips it; docs/reliability.md).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
(cd build && ctest --output-on-failure -j"$(nproc)")
# The Python package (python/tests): the module built into build/python, Debian's interpreter;
# with the real Gymnasium and Stable-Baselines3 when ../shared/peers/python (or $SINAV_PEERS)
# holds them, required then (docs/python.md), and once more without them, on the stand-ins.
PEERS="${SINAV_PEERS:-../shared/peers/python}"
if [ -d "$PEERS" ]; then
  SINAV_REQUIRE_PEERS=1 PYTHONPATH="build/python:$(readlink -f "$PEERS")" \
    /usr/bin/python3 -m pytest -q -rs python/tests
fi
PYTHONPATH=build/python /usr/bin/python3 -m pytest -q python/tests
if [ "${SINAV_SKIP_SANITIZE:-0}" != "1" ]; then
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSINAV_SANITIZE=ON \
    -DSINAV_WITH_TORCH=OFF -DSINAV_WITH_PYTHON=OFF >/dev/null
  cmake --build build-asan -j"$(nproc)"
  # fontconfig's process-lifetime cache (under cairo's text) is not a leak of ours.
  (cd build-asan && LSAN_OPTIONS="suppressions=$PWD/../tests/lsan.supp" \
    ctest --output-on-failure -j"$(nproc)")
fi
if [ "${SINAV_FUZZ_SECONDS:-10}" != "0" ]; then
  scripts/fuzz.sh "${SINAV_FUZZ_SECONDS:-10}"
fi
