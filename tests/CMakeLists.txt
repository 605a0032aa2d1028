find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)

# Every *_test.cc under base/, sim/, plan/, env/ and io/ is a core test (no libtorch).
file(GLOB SINAV_CORE_TEST_SOURCES CONFIGURE_DEPENDS base/*_test.cc sim/*_test.cc plan/*_test.cc
     env/*_test.cc io/*_test.cc)
add_executable(sinav_core_tests ${SINAV_CORE_TEST_SOURCES})
# src/ too: tests/io reaches the io layer's private reader (io/yaml_strict.h, on yaml-cpp).
target_include_directories(sinav_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(sinav_core_tests PRIVATE sinav_core yaml-cpp GTest::gtest_main rapidcheck)
target_compile_definitions(sinav_core_tests PRIVATE SINAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
include(GoogleTest)
# The property tests (rapidcheck) draw their cases from a fixed seed under ctest, so that a run of
# the suite gives the same result every time; run the binary with RC_PARAMS unset to search
# afresh (a random search found ORCA's translation equivariance off by 1.3e-6 m/s at rapidcheck
# seed 2225359887397733277, cancellation in linear_program3, fixed 2026-12-18; the world is a
# regression test in tests/sim/properties_test.cc).
gtest_discover_tests(sinav_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "RC_PARAMS=seed=1")

# The fused actor-critic and its PPO update (no libtorch; also under the sanitizers).
file(GLOB SINAV_NN_TEST_SOURCES CONFIGURE_DEPENDS nn/*_test.cc)
add_executable(sinav_nn_tests ${SINAV_NN_TEST_SOURCES})
target_include_directories(sinav_nn_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(sinav_nn_tests PRIVATE sinav_nn GTest::gtest_main)
gtest_discover_tests(sinav_nn_tests DISCOVERY_TIMEOUT 60)
# The finite-difference checks and the kernels' tests on each narrower path (nn/isa.h).
foreach(isa avx2 baseline)
  add_test(NAME nn_tests_${isa} COMMAND sinav_nn_tests)
  set_tests_properties(nn_tests_${isa} PROPERTIES ENVIRONMENT SINAV_NN_ISA=${isa})
endforeach()

# The CLI, run as a user would.
add_test(NAME cli_tests COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:sinav> ${PROJECT_SOURCE_DIR})
add_test(NAME sweep_tests COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/sweep_test.sh $<TARGET_FILE:sinav> ${PROJECT_SOURCE_DIR})
add_test(NAME layers COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/layers/layers_test.py ${PROJECT_SOURCE_DIR})
add_test(NAME function_length COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/layers/function_length_test.py ${PROJECT_SOURCE_DIR})
add_test(NAME reliability_tests COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/reliability_test.sh $<TARGET_FILE:sinav> ${PROJECT_SOURCE_DIR})

# Learning tests (libtorch): tests/rl/*_test.cc, and the reproduce pipeline's tests/reproduce/.
if(SINAV_WITH_TORCH)
  file(GLOB SINAV_RL_TEST_SOURCES CONFIGURE_DEPENDS rl/*_test.cc reproduce/*_test.cc)
  if(SINAV_RL_TEST_SOURCES)
    add_executable(sinav_rl_tests ${SINAV_RL_TEST_SOURCES})
    target_include_directories(sinav_rl_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(sinav_rl_tests PRIVATE sinav_rl sinav_reproduce ${TORCH_LIBRARIES} GTest::gtest_main)
    target_compile_definitions(sinav_rl_tests PRIVATE SINAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(sinav_rl_tests DISCOVERY_TIMEOUT 120)
    # The gradients against libtorch autograd once more on each narrower kernel path of src/nn
    # (SINAV_NN_ISA, nn/isa.h; a path wider than the CPU's runs its widest).
    foreach(isa avx2 baseline)
      add_test(NAME fused_vs_torch_${isa} COMMAND sinav_rl_tests --gtest_filter=FusedVsTorch.*)
      set_tests_properties(fused_vs_torch_${isa} PROPERTIES ENVIRONMENT SINAV_NN_ISA=${isa})
    endforeach()
  endif()
endif()

# Evaluation, figures and reports: tests/{eval,viz,report}/*_test.cc (no libtorch).
file(GLOB SINAV_APP_TEST_SOURCES CONFIGURE_DEPENDS eval/*_test.cc viz/*_test.cc report/*_test.cc)
if(SINAV_APP_TEST_SOURCES)
  add_executable(sinav_eval_tests ${SINAV_APP_TEST_SOURCES})
  target_include_directories(sinav_eval_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(sinav_eval_tests PRIVATE sinav_core GTest::gtest_main)
  if(TARGET sinav_eval)
    target_link_libraries(sinav_eval_tests PRIVATE sinav_eval)
  endif()
  if(TARGET sinav_viz)
    # src/ too: the viz tests reach the drawing helpers the figures and the replay share.
    target_include_directories(sinav_eval_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(sinav_eval_tests PRIVATE sinav_viz PkgConfig::CAIRO nlohmann_json::nlohmann_json)
  endif()
  target_link_libraries(sinav_eval_tests PRIVATE sinav_report)
  target_compile_definitions(sinav_eval_tests PRIVATE SINAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(sinav_eval_tests DISCOVERY_TIMEOUT 60)
endif()
add_test(NAME viz_html_chromium COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viz/html_chromium_test.sh $<TARGET_FILE:sinav_eval_tests>)

# `sinav reproduce` end to end on a tiny budget (needs the trainer).
if(SINAV_WITH_TORCH)
  add_test(NAME reproduce_end_to_end COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/reproduce_test.sh $<TARGET_FILE:sinav> ${PROJECT_SOURCE_DIR})
  set_tests_properties(reproduce_end_to_end PROPERTIES TIMEOUT 900)
  # The shipped Slurm array recipe on a one-node cluster on localhost (docs/sweeps.md); exit 77,
  # a skip, when Slurm is not installed or does not start (`ctest -R slurm -V` says why).
  add_test(NAME slurm_sweep COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/slurm_test.sh $<TARGET_FILE:sinav> ${PROJECT_SOURCE_DIR})
  set_tests_properties(slurm_sweep PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
endif()
