cmake_minimum_required(VERSION 3.18)
project(sinav VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SINAV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SINAV_BUILD_TESTS "Build the tests" ON)
option(SINAV_BUILD_BENCH "Build the benchmarks" ON)
option(SINAV_WITH_TORCH "Build the PPO trainer and policy inference (libtorch)" ON)
option(SINAV_WITH_PYTHON "Build the Python module (pybind11)" ON)
option(SINAV_FUZZ "Build the libFuzzer targets in fuzz/ (clang; implies ASan + UBSan)" OFF)

# Bit-for-bit determinism: no fused multiply-add contraction, no fast-math.
add_compile_options(-Wall -Wextra -ffp-contract=off)
if(SINAV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SINAV_FUZZ needs clang (CC=clang CXX=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

if(SINAV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# The core: simulator, planners, environment, configs and files. No libtorch here.
file(GLOB SINAV_CORE_SOURCES CONFIGURE_DEPENDS src/base/*.cc src/sim/*.cc src/plan/*.cc src/env/*.cc
     src/config/*.cc src/io/*.cc)
add_library(sinav_core ${SINAV_CORE_SOURCES})
target_include_directories(sinav_core PUBLIC include)
target_link_libraries(sinav_core PUBLIC Threads::Threads PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
# The recorded pedestrians (data/eth_ucy/); $SINAV_DATA_DIR overrides the directory at run time.
set_source_files_properties(src/io/eth_ucy.cc PROPERTIES
  COMPILE_DEFINITIONS SINAV_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# The actor-critic and its PPO update with hand-written gradients (no libtorch). Matrix products
# on oneDNN's sgemm (libdnnl-dev; docs/ppo.md says why), which libtorch loads too; OpenMP only to
# keep oneDNN on the calling thread.
find_package(PkgConfig REQUIRED)
find_package(OpenMP REQUIRED)
find_path(DNNL_INCLUDE_DIR oneapi/dnnl/dnnl.h REQUIRED)
find_library(DNNL_LIBRARY dnnl REQUIRED)
file(GLOB SINAV_NN_SOURCES CONFIGURE_DEPENDS src/nn/*.cc)
add_library(sinav_nn ${SINAV_NN_SOURCES})
target_include_directories(sinav_nn PUBLIC include PRIVATE src ${DNNL_INCLUDE_DIR})
target_link_libraries(sinav_nn PUBLIC sinav_core PRIVATE ${DNNL_LIBRARY} OpenMP::OpenMP_CXX)
# -fno-trapping-math and -fno-math-errno let the element-wise loops (selects in exp, sqrt in
# Adam) vectorise; they change no result (sinav reads neither the FP exception flags nor errno).
target_compile_options(sinav_nn PRIVATE -O3 -fno-trapping-math -fno-math-errno)
# The element-wise kernels once per instruction set (nn/isa.h picks one at run time).
set_source_files_properties(src/nn/kernels_avx512.cc PROPERTIES
  COMPILE_OPTIONS "-mavx512f;-mavx512bw;-mavx512dq;-mavx512vl;-mavx2;-mfma")
set_source_files_properties(src/nn/kernels_avx2.cc PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")

# Learning: the policy network, PPO, the trainer, checkpoints. The only part that sees libtorch.
if(SINAV_WITH_TORCH)
  find_package(Torch REQUIRED)
  file(GLOB SINAV_RL_SOURCES CONFIGURE_DEPENDS src/rl/*.cc)
  if(NOT SINAV_RL_SOURCES)
    message(FATAL_ERROR "SINAV_WITH_TORCH is on but src/rl/ has no sources")
  endif()
  add_library(sinav_rl ${SINAV_RL_SOURCES})
  target_include_directories(sinav_rl PUBLIC include PRIVATE src)
  target_link_libraries(sinav_rl PUBLIC sinav_core sinav_nn PRIVATE ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json)
  target_compile_definitions(sinav_rl PUBLIC SINAV_WITH_TORCH=1)
endif()

file(GLOB SINAV_CLI_SOURCES CONFIGURE_DEPENDS apps/*.cc)
add_executable(sinav ${SINAV_CLI_SOURCES})
target_link_libraries(sinav PRIVATE sinav_core nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_definitions(sinav PRIVATE SINAV_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
if(SINAV_WITH_TORCH)
  target_link_libraries(sinav PRIVATE sinav_rl)

endif()

# Figures and the HTML replay (cairo).
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
file(GLOB SINAV_VIZ_SOURCES CONFIGURE_DEPENDS src/viz/*.cc)
if(SINAV_VIZ_SOURCES)
  # The HTML replay's page and script are files in src/viz/assets/, compiled in as strings.
  set(SINAV_VIZ_ASSETS replay.html:replay_page replay.js:replay_script)
  foreach(asset ${SINAV_VIZ_ASSETS})
    string(REPLACE ":" ";" asset ${asset})
    list(GET asset 0 file)
    list(GET asset 1 name)
    set(input ${PROJECT_SOURCE_DIR}/src/viz/assets/${file})
    set(output ${CMAKE_CURRENT_BINARY_DIR}/assets/${name}.cc)
    add_custom_command(
      OUTPUT ${output}
      COMMAND ${CMAKE_COMMAND} -DINPUT=${input} -DOUTPUT=${output} -DNAME=${name}
              -P ${PROJECT_SOURCE_DIR}/cmake/embed_asset.cmake
      DEPENDS ${input} ${PROJECT_SOURCE_DIR}/cmake/embed_asset.cmake
      COMMENT "Embedding src/viz/assets/${file}")
    list(APPEND SINAV_VIZ_SOURCES ${output})
  endforeach()
  add_library(sinav_viz ${SINAV_VIZ_SOURCES})
  target_include_directories(sinav_viz PUBLIC include)
  target_link_libraries(sinav_viz PUBLIC sinav_core PRIVATE PkgConfig::CAIRO nlohmann_json::nlohmann_json)
  target_link_libraries(sinav PRIVATE sinav_viz)
endif()

# Evaluation: Table II metrics over episodes (no libtorch; a learned policy comes in as a callback).
file(GLOB SINAV_EVAL_SOURCES CONFIGURE_DEPENDS src/eval/*.cc)
if(SINAV_EVAL_SOURCES)
  add_library(sinav_eval ${SINAV_EVAL_SOURCES})
  target_include_directories(sinav_eval PUBLIC include)
  target_link_libraries(sinav_eval PUBLIC sinav_core PRIVATE nlohmann_json::nlohmann_json)
  target_link_libraries(sinav PRIVATE sinav_eval)
endif()

# The reports of `sinav reproduce` and `sinav sweep` (tables as Markdown and HTML, with figures).
file(GLOB SINAV_REPORT_SOURCES CONFIGURE_DEPENDS src/report/*.cc)
add_library(sinav_report ${SINAV_REPORT_SOURCES})
target_include_directories(sinav_report PUBLIC include)
target_link_libraries(sinav_report PUBLIC sinav_core PRIVATE sinav_eval sinav_viz nlohmann_json::nlohmann_json)
target_link_libraries(sinav PRIVATE sinav_report)

# The main job, `sinav reproduce` (training, evaluation, figures and the report): src/reproduce/.
if(SINAV_WITH_TORCH)
  file(GLOB SINAV_REPRODUCE_SOURCES CONFIGURE_DEPENDS src/reproduce/*.cc)
  add_library(sinav_reproduce ${SINAV_REPRODUCE_SOURCES})
  target_include_directories(sinav_reproduce PUBLIC include PRIVATE src)
  target_link_libraries(sinav_reproduce PUBLIC sinav_core sinav_rl sinav_eval sinav_viz sinav_report
                        PRIVATE nlohmann_json::nlohmann_json)
  target_link_libraries(sinav PRIVATE sinav_reproduce)
endif()

# The Python module (pybind11), python/.
if(SINAV_WITH_PYTHON AND EXISTS ${PROJECT_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(python)
endif()

if(SINAV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SINAV_BUILD_BENCH AND NOT SINAV_SANITIZE)
  add_subdirectory(bench)
endif()
if(SINAV_FUZZ)
  add_subdirectory(fuzz)
endif()
