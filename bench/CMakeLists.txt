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

# The sgemm libraries side by side on one minibatch's products (docs/ppo.md, "The kernels"):
# OpenBLAS and oneDNN always, BLIS (libblis-dev) and libxsmm (libxsmm-dev) when installed.
pkg_check_modules(BENCH_OPENBLAS IMPORTED_TARGET openblas)
if(BENCH_OPENBLAS_FOUND)
  add_executable(sinav_bench_gemm gemm_candidates_bench.cc)
  target_include_directories(sinav_bench_gemm PRIVATE ${DNNL_INCLUDE_DIR})
  target_link_libraries(sinav_bench_gemm PRIVATE PkgConfig::BENCH_OPENBLAS ${DNNL_LIBRARY}
                        OpenMP::OpenMP_CXX benchmark::benchmark)
  find_path(BLIS_INCLUDE_DIR blis.h PATH_SUFFIXES x86_64-linux-gnu/blis-openmp
            x86_64-linux-gnu/blis-pthread x86_64-linux-gnu/blis-serial)
  find_library(BLIS_LIBRARY blis PATH_SUFFIXES blis-openmp blis-pthread blis-serial)
  if(BLIS_INCLUDE_DIR AND BLIS_LIBRARY)
    target_sources(sinav_bench_gemm PRIVATE blis_gemm.cc)  # opened at run time, not linked
    set_source_files_properties(blis_gemm.cc PROPERTIES
      INCLUDE_DIRECTORIES ${BLIS_INCLUDE_DIR}
      COMPILE_DEFINITIONS SINAV_BENCH_BLIS_LIBRARY="${BLIS_LIBRARY}")
    target_link_libraries(sinav_bench_gemm PRIVATE ${CMAKE_DL_LIBS})
    target_compile_definitions(sinav_bench_gemm PRIVATE SINAV_BENCH_BLIS=1)
  endif()
  pkg_check_modules(BENCH_XSMM IMPORTED_TARGET libxsmm)
  if(BENCH_XSMM_FOUND)
    target_link_libraries(sinav_bench_gemm PRIVATE PkgConfig::BENCH_XSMM)
    target_compile_definitions(sinav_bench_gemm PRIVATE SINAV_BENCH_XSMM=1)
  endif()
endif()
