# libFuzzer targets, one per reader (docs/reliability.md). Built only in the
# sanitized build: CXX=clang++ cmake -DSTRIDER_SANITIZE=ON; tools/fuzz.sh
# configures that build and runs one target over its seed corpus.
file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${fuzz_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} ${CMAKE_CURRENT_SOURCE_DIR}/harness.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE strider_shot)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
