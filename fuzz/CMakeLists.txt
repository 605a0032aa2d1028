# libFuzzer targets (clang only): configure with
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DSINAV_FUZZ=ON -DSINAV_WITH_TORCH=OFF \
#     -DSINAV_WITH_PYTHON=OFF -DSINAV_BUILD_TESTS=OFF -DSINAV_BUILD_BENCH=OFF
# and run scripts/fuzz.sh (docs/reliability.md).
# yaml-cpp too: the targets catch its exceptions to report them as findings.
foreach(target config scene set plan sweep_plan model_seal eth_ucy recording mixture planner)
  add_executable(fuzz_${target} fuzz_${target}.cc)
  target_link_libraries(fuzz_${target} PRIVATE sinav_core yaml-cpp)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
# The checkpoint decoder is torch-free (src/rl/checkpoint.cc); built here without the rest of rl.
add_executable(fuzz_checkpoint fuzz_checkpoint.cc ${PROJECT_SOURCE_DIR}/src/rl/checkpoint.cc)
target_include_directories(fuzz_checkpoint PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fuzz_checkpoint PRIVATE sinav_nn sinav_core)
target_link_options(fuzz_checkpoint PRIVATE -fsanitize=fuzzer)
