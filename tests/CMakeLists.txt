find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/test_*.cpp)
add_executable(strider_tests ${test_sources} test_support.cpp)
# tests/ for test_support.h; the root for the header-only tools/bench_stats.h.
target_include_directories(strider_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR})
# OpenEXR itself (under OpenImageIO) reads the EXR headers back, as a compositor would.
pkg_check_modules(OPENEXR REQUIRED IMPORTED_TARGET OpenEXR)
target_link_libraries(strider_tests PRIVATE strider_shot strider_nn PkgConfig::OPENEXR GTest::gtest GTest::gtest_main)
target_compile_definitions(strider_tests PRIVATE
  STRIDER_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  STRIDER_BINARY="$<TARGET_FILE:strider>")
add_dependencies(strider_tests strider strider-bench)
# GoogleTest and Eigen parsed once for all test sources, which compile in
# unity batches like the stage libraries (docs/build.md): a test file's
# helpers therefore have names of their own, or live in a shared header.
target_precompile_headers(strider_tests PRIVATE <gtest/gtest.h> ${strider_pch_headers})
strider_unity(strider_tests 6)
# ctest's limit per test: 600 s, and 1,800 s in the ASan + UBSan build, where
# the same work takes 10-30x longer (docs/reliability.md). A hang still ends.
if(STRIDER_SANITIZE)
  set(strider_test_timeout 1800)
else()
  set(strider_test_timeout 600)
endif()
gtest_discover_tests(strider_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${strider_test_timeout})

# numpy cross-check of the motion .npz (skips, exit 77, when Debian's python3-numpy is absent).
add_test(NAME NumpyCrossCheck.MotionNpz
  COMMAND sh -c "test -f ${CMAKE_SOURCE_DIR}/../shared/mocap/cmu/asfamc/16_15.amc || { echo no shared CMU data: skipping; exit 77; } && $<TARGET_FILE:strider> features ${CMAKE_SOURCE_DIR}/../shared/mocap/cmu/asfamc/16_15.amc -o npz_check.npz -q && /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/check_npz.py npz_check.npz")
set_tests_properties(NumpyCrossCheck.MotionNpz PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)

# PyTorch cross-check of every layer and both models (skips, exit 77, without Debian's python3-torch).
add_test(NAME TorchCrossCheck.LayersAndModels
  COMMAND sh -c "$<TARGET_FILE:strider-bench> nn-dump torch_dump && /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/torch_check.py check torch_dump")
set_tests_properties(TorchCrossCheck.LayersAndModels PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# Kill trials: renders and batches killed with SIGKILL at random
# moments, rerun, compared byte for byte with an uninterrupted run; the
# script runs 20 and more by hand (docs/reliability.md "Faults").
# Three trials each in the release suite; in the sanitized build, where
# each trial's uninterrupted run and rerun take 10-30x longer, one trial of
# the same shot with one subject instead of two.
if(STRIDER_SANITIZE)
  set(kill_trial_count 1)
  set(kill_trial_shot kill_trial_one_subject.toml)
else()
  set(kill_trial_count 3)
  set(kill_trial_shot kill_trial.toml)
endif()
foreach(mode render batch)
  add_test(NAME KillTrials.${mode}
    COMMAND ${CMAKE_COMMAND} -E env STRIDER_BINARY=$<TARGET_FILE:strider>
      bash ${CMAKE_SOURCE_DIR}/tools/kill_trials.sh ${kill_trial_count} ${mode} ${CMAKE_CURRENT_SOURCE_DIR}/faults/${kill_trial_shot})
  set_tests_properties(KillTrials.${mode} PROPERTIES TIMEOUT ${strider_test_timeout})
endforeach()
