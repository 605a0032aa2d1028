find_package(benchmark REQUIRED)

# One world step for 8 ... 2048 humans, and brute force vs grid (docs/simulator.md).
add_executable(sinav_bench_sim sim_bench.cc)
target_link_libraries(sinav_bench_sim PRIVATE sinav_core benchmark::benchmark)

# Env steps/s, k = 0 and 15, single env and a 16-env VecEnv on 1 and 2 threads (README).
add_executable(sinav_bench_env env_bench.cc)
target_link_libraries(sinav_bench_env PRIVATE sinav_core benchmark::benchmark)

# The fused actor-critic: inference, one minibatch's gradient on 1 and 2 threads, Adam (docs/ppo.md).
add_executable(sinav_bench_nn nn_bench.cc)
target_include_directories(sinav_bench_nn PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(sinav_bench_nn PRIVATE sinav_nn benchmark::benchmark)

# The oracle's and the predictive robot's plans on the recorded scenes (docs/recorded.md).
add_executable(sinav_bench_planner planner_bench.cc)
target_link_libraries(sinav_bench_planner PRIVATE sinav_core benchmark::benchmark)

# A model's action for one observation: fused runner vs TorchScript, circle and recorded rows
# (docs/ppo.md, "Inference"). Needs libtorch.
if(TARGET sinav_rl)
  add_executable(sinav_bench_inference inference_bench.cc)
  target_include_directories(sinav_bench_inference PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(sinav_bench_inference PRIVATE sinav_rl ${TORCH_LIBRARIES} benchmark::benchmark)
endif()
