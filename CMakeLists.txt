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

# Bit-for-bit determinism: no fused multiply-add contraction, no fast-math.
add_compile_options(-Wall -Wextra -ffp-contract=off)
if(SINAV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# The core: simulator, environment, configs and files. No libtorch here.
add_library(sinav_core
  src/sim/orca.cc
  src/sim/neighbors.cc
  src/sim/sim.cc
  src/sim/robot.cc
  src/sim/events.cc
  src/sim/world.cc
  src/sim/thread_pool.cc
  src/env/scenario.cc
  src/env/episode.cc
  src/io/yaml_strict.cc
  src/io/scenario_yaml.cc
  src/io/trajectory_csv.cc
)
target_include_directories(sinav_core PUBLIC include)
target_link_libraries(sinav_core PUBLIC Threads::Threads PRIVATE yaml-cpp)

add_executable(sinav
  apps/sinav.cc
  apps/commands.cc
  apps/simulate_command.cc
)
target_link_libraries(sinav PRIVATE sinav_core nlohmann_json::nlohmann_json CLI11::CLI11)

if(SINAV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SINAV_BUILD_BENCH AND NOT SINAV_SANITIZE)
  add_subdirectory(bench)
endif()
