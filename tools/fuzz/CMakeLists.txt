# libFuzzer targets for every reader (issue 7). Off by default; they need clang:
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCHOREOSEG_BUILD_FUZZERS=ON
# tools/fuzz/run.sh does this and runs one target for a given time (docs/fuzzing.md).
option(CHOREOSEG_BUILD_FUZZERS "Build the libFuzzer targets in tools/fuzz (needs clang)" OFF)
if(NOT CHOREOSEG_BUILD_FUZZERS)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "CHOREOSEG_BUILD_FUZZERS needs clang: configure with CC=clang CXX=clang++")
endif()

set(CHOREOSEG_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined
                              -fno-omit-frame-pointer)
# The libraries under test get coverage instrumentation and the sanitizers; anything linking
# them (the fuzzers, and tests built in this tree) gets the sanitizer runtimes.
foreach(lib choreoseg_core choreoseg_audio choreoseg_motion choreoseg_fusion choreoseg_synth choreoseg_eval choreoseg_pipeline choreoseg_cli)
  if(TARGET ${lib})
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link ${CHOREOSEG_FUZZ_SANITIZERS})
    target_link_options(${lib} INTERFACE -fsanitize=address,undefined)
  endif()
endforeach()

# One executable per fuzz_<name>.cpp; run.sh and the corpus folders use <name>.
file(GLOB CHOREOSEG_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${CHOREOSEG_FUZZ_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE choreoseg_audio choreoseg_motion choreoseg_fusion choreoseg_eval)
  # The batch manifest reader lives in the CLI's library; only its target waits for that.
  if(name STREQUAL "fuzz_batch_manifest")
    target_link_libraries(${name} PRIVATE choreoseg_cli)
  endif()
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${CHOREOSEG_FUZZ_SANITIZERS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${CHOREOSEG_FUZZ_SANITIZERS})
  choreoseg_target_defaults(${name})
endforeach()
