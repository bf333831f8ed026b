cmake_minimum_required(VERSION 3.22)
project(strider VERSION 0.1.0 LANGUAGES CXX)

# Release with -O3 -march=native unless the user says otherwise (DESIGN.md, "Layout").
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# A portable baseline by default (DESIGN.md "Layout"): the build runs on any
# x86-64-v3 CPU (Haswell, Zen 1 and later), and the matrix products also
# carry an AVX-512 version chosen at run time (src/nn/gemm_kernels.h).
# STRIDER_NATIVE=ON tunes everything for this CPU instead; STRIDER_ARCH names
# another baseline (tools/check_isa_goldens.sh builds x86-64-v2 and v4).
option(STRIDER_NATIVE "Compile with -march=native instead of the portable STRIDER_ARCH" OFF)
set(STRIDER_ARCH "x86-64-v3" CACHE STRING "the -march baseline of a portable build")
option(STRIDER_BUILD_TESTS "Build the test suite" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
if(STRIDER_NATIVE)
  add_compile_options(-march=native)
  set(STRIDER_BUILD_ARCH native)
else()
  add_compile_options(-march=${STRIDER_ARCH})
  set(STRIDER_BUILD_ARCH ${STRIDER_ARCH})
endif()
# Sanitized build (clang): AddressSanitizer and UndefinedBehaviorSanitizer on
# everything, plus libFuzzer's coverage hooks so the fuzz targets in
# tests/fuzz/ link against the same libraries (docs/reliability.md).
option(STRIDER_SANITIZE "Build with ASan + UBSan and the libFuzzer targets (clang)" OFF)
if(STRIDER_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "STRIDER_SANITIZE needs clang (CXX=clang++): libFuzzer ships with it")
  endif()
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  # Arithmetic no fuzz target runs on a file's bytes goes without coverage
  # hooks, still checked by ASan and UBSan (the list says which and why).
  option(STRIDER_COVERAGE_EVERYWHERE "coverage hooks in every translation unit, the arithmetic too" OFF)
  if(NOT STRIDER_COVERAGE_EVERYWHERE)
    add_compile_options(-fsanitize-coverage-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz/coverage_ignorelist.txt)
  endif()
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter -Wno-missing-field-initializers)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 at -O3 warns of overflows inside libstdc++'s std::string and
  # Eigen's fixed-size vectors that cannot happen (more often once a
  # precompiled header puts <string> first); ASan checks every access for real.
  add_compile_options(-Wno-restrict -Wno-maybe-uninitialized -Wno-stringop-overflow -Wno-array-bounds)
endif()

# ---- dependencies: Debian packages, see DESIGN.md "Dependencies" ----
find_package(PkgConfig REQUIRED)
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# The OpenImageIO CMake config names a missing /usr/include/opencv4 on Debian 12: use pkg-config.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
find_path(GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)
find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)

# ---- the library: one static library per stage, dependencies flow one way ----
# Eigen's headers are most of what a stage's source costs to compile: each
# stage parses them once, as a precompiled header (docs/build.md). nn/ has
# none: its AVX-512 kernels include Eigen under another name.
set(strider_pch_headers <Eigen/Dense> <Eigen/Geometry> <algorithm> <filesystem> <functional> <map> <string> <vector>)
# Unity builds: a stage's sources compile in batches of a few files, so the
# Eigen and toml++ templates they share are instantiated once per batch, not
# once per file (docs/build.md has the measurement). A fresh build of the
# strider binary is what a new user waits for; -DSTRIDER_UNITY=OFF compiles
# file by file, which rebuilds less after an edit to one source.
# The sanitized build batches too, but no batch mixes the files the coverage
# ignore list (tests/fuzz/coverage_ignorelist.txt) names with those it does
# not: each batch is a UNITY_GROUP, `*_nocov_*` for the former, and the list
# names those batches' unity sources as well. The list's `src:` globs stay
# the one place that says which files go without coverage hooks.
option(STRIDER_UNITY "compile each stage's sources in unity batches" ON)
set(strider_nocov_regexes "")
if(STRIDER_SANITIZE AND NOT STRIDER_COVERAGE_EVERYWHERE)
  file(STRINGS ${CMAKE_SOURCE_DIR}/tests/fuzz/coverage_ignorelist.txt strider_nocov_globs REGEX "^src:")
  foreach(glob ${strider_nocov_globs})
    string(REGEX REPLACE "^src:" "" glob "${glob}")
    string(REPLACE "." "\\." glob "${glob}")
    string(REPLACE "*" ".*" glob "${glob}")
    list(APPEND strider_nocov_regexes "^${glob}$")
  endforeach()
endif()
# Batches of 6 for the stage libraries; 4 for the front ends, whose seven
# heavy CLI sources then split 4 + 3 over two cores instead of 6 + 1.
function(strider_unity target batch)
  if(NOT STRIDER_UNITY)
    return()
  endif()
  set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${batch})
  if(NOT strider_nocov_regexes)
    return()
  endif()
  set_target_properties(${target} PROPERTIES UNITY_BUILD_MODE GROUP)
  set(count_cov 0)
  set(count_nocov 0)
  get_target_property(srcs ${target} SOURCES)
  foreach(src ${srcs})
    get_filename_component(path ${src} ABSOLUTE)
    get_source_file_property(skip ${path} SKIP_UNITY_BUILD_INCLUSION)
    if(skip OR NOT path MATCHES "\\.cpp$")
      continue()
    endif()
    set(kind cov)
    foreach(re ${strider_nocov_regexes})
      if(path MATCHES "${re}")
        set(kind nocov)
      endif()
    endforeach()
    math(EXPR batch_index "${count_${kind}} / ${batch}")
    math(EXPR count_${kind} "${count_${kind}} + 1")
    set_source_files_properties(${path} PROPERTIES UNITY_GROUP ${target}_${kind}_${batch_index})
  endforeach()
endfunction()
function(strider_stage name)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${name}/*.cpp)
  add_library(strider_${name} STATIC ${srcs})
  target_include_directories(strider_${name} PUBLIC ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(strider_${name} PUBLIC ${ARGN})
  # nn/ compiles file by file: each matrix-kernel file is built for its own ISA.
  if(NOT name STREQUAL "nn")
    target_precompile_headers(strider_${name} PRIVATE ${strider_pch_headers})
    strider_unity(strider_${name} 6)
  endif()
endfunction()

# core/parallel.h is the process's one thread pool, on TBB (Embree's own);
# Eigen's threading is off so no second pool ever starts (DESIGN.md
# "Threads and state").
strider_stage(core Eigen3::Eigen PkgConfig::LIBZIP Threads::Threads TBB::tbb nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus)
target_include_directories(strider_core PUBLIC ${GLM_INCLUDE_DIR})
target_compile_definitions(strider_core PUBLIC EIGEN_DONT_PARALLELIZE GLM_FORCE_XYZW_ONLY
  STRIDER_SOURCE_DIR="${CMAKE_SOURCE_DIR}" STRIDER_VERSION="${PROJECT_VERSION}")
strider_stage(control strider_core tomlplusplus::tomlplusplus)
strider_stage(motion strider_control tomlplusplus::tomlplusplus)
# nn/ is headers (layers are templates over the scalar type) plus the matrix
# product kernels, one translation unit per ISA; its products and
# per-(batch, head) loops run on core's pool.
strider_stage(nn strider_core)
# Without exceptions (the kernels throw none): clang would otherwise emit
# std::bad_alloc's inline constructor, from Eigen's throw path, as a weak
# symbol built for AVX-512 that the linker may pick for the whole program
# (tools/check_isa_goldens.sh checks the object for such symbols).
set_source_files_properties(${CMAKE_SOURCE_DIR}/src/nn/gemm_kernels_avx512.cpp PROPERTIES COMPILE_OPTIONS "-march=x86-64-v4;-fno-exceptions")
if(STRIDER_SANITIZE)
  # Eigen's product loops without ASan's instrumentation: each kernel call
  # checks its three regions with ASan's interface instead (gemm_kernels_impl.h).
  foreach(isa avx512 baseline)
    set_property(SOURCE ${CMAKE_SOURCE_DIR}/src/nn/gemm_kernels_${isa}.cpp APPEND PROPERTY COMPILE_OPTIONS -fno-sanitize=address)
    set_property(SOURCE ${CMAKE_SOURCE_DIR}/src/nn/gemm_kernels_${isa}.cpp APPEND PROPERTY COMPILE_DEFINITIONS STRIDER_GEMM_ASAN_REGIONS)
  endforeach()
endif()
strider_stage(synth strider_motion strider_nn)
strider_stage(body strider_motion)
strider_stage(render strider_core embree TBB::tbb)
strider_stage(compose strider_render strider_body tinygltf ${CMAKE_DL_LIBS})
target_include_directories(strider_compose PUBLIC /usr/include/stb)
# OpenImageIO lives in a module of its own, loaded with the first image
# (src/compose/image_module.h): commands that write no image never load its
# libraries. It sits beside the strider binary, which looks there first.
add_library(strider_oiio MODULE src/compose/oiio/oiio_module.cpp)
target_include_directories(strider_oiio PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(strider_oiio PRIVATE PkgConfig::OIIO)
set_target_properties(strider_oiio PROPERTIES PREFIX lib LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
  CXX_VISIBILITY_PRESET hidden)
add_dependencies(strider_compose strider_oiio)
set_property(SOURCE ${CMAKE_SOURCE_DIR}/src/compose/image_module.cpp tools/bench_nn.cpp PROPERTY SKIP_UNITY_BUILD_INCLUSION ON)
set_property(SOURCE ${CMAKE_SOURCE_DIR}/src/compose/image_module.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  STRIDER_IMAGE_MODULE_NAME="$<TARGET_FILE_NAME:strider_oiio>" STRIDER_IMAGE_MODULE_PATH="$<TARGET_FILE:strider_oiio>")
strider_stage(shot strider_motion strider_synth strider_body strider_render strider_compose)

# ---- executables ----
# The flags both front ends share (cli_flags.cpp) are built once. CLI11 is a
# header-only parser whose headers cost more to compile than most of
# strider's sources: each front end parses them once, as a precompiled header.
add_library(strider_cli STATIC tools/cli_flags.cpp)
target_include_directories(strider_cli PUBLIC ${CLI11_INCLUDE_DIR} ${CMAKE_SOURCE_DIR})
target_link_libraries(strider_cli PUBLIC strider_motion)
target_precompile_headers(strider_cli PRIVATE <CLI/CLI.hpp> ${strider_pch_headers})

add_executable(strider tools/strider_main.cpp tools/cli_models.cpp tools/cli_control.cpp tools/cli_synth.cpp tools/cli_body.cpp tools/cli_render.cpp tools/cli_metrics.cpp)
target_link_libraries(strider PRIVATE strider_cli strider_shot)
target_precompile_headers(strider REUSE_FROM strider_cli)
strider_unity(strider 4)

add_executable(strider-bench tools/strider_bench.cpp tools/bench_nn.cpp tools/bench_footsteps.cpp tools/bench_synth.cpp tools/bench_body.cpp tools/bench_shot.cpp tools/bench_threads.cpp)
target_link_libraries(strider-bench PRIVATE strider_cli strider_shot)
target_precompile_headers(strider-bench REUSE_FROM strider_cli)
strider_unity(strider-bench 4)
set_property(SOURCE tools/bench_nn.cpp APPEND PROPERTY COMPILE_DEFINITIONS STRIDER_BUILD_ARCH="${STRIDER_BUILD_ARCH}")

if(STRIDER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  if(STRIDER_SANITIZE)
    add_subdirectory(tests/fuzz)
  endif()
endif()
