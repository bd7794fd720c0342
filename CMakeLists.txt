cmake_minimum_required(VERSION 3.22)
project(choreoseg VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Segment dance motion capture into choreographic primitives using its soundtrack")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CHOREOSEG_WERROR "Treat warnings in choreoseg's own targets as errors" ON)
option(CHOREOSEG_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(CHOREOSEG_BUILD_TESTS "Build the GoogleTest suites" ON)
option(CHOREOSEG_BUILD_BENCHMARKS "Build the benchmark tools (needs libbenchmark-dev)" OFF)
option(CHOREOSEG_USE_CCACHE "Compile through ccache when it is installed" ON)
option(CHOREOSEG_UNITY_BUILD "Compile each target as a few merged sources (a cold build, as CI's)" OFF)
# Sources per merged file: every merge parses the heavy headers (nlohmann-json, CLI11, Eigen,
# GoogleTest) once instead of once per source; 16 still leaves both cores a file to compile.
set(CHOREOSEG_UNITY_BATCH_FILES 16)
if(CHOREOSEG_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE ${CHOREOSEG_UNITY_BATCH_FILES})
endif()

# Rebuilds (CI's second, sanitizer build; several checkouts of one tree) reuse objects.
if(CHOREOSEG_USE_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(CHOREOSEG_CCACHE ccache)
  if(CHOREOSEG_CCACHE)
    # base_dir rewrites the checkout's absolute paths relative to the build directory, so
    # two checkouts in different folders (CI's clean clone, worktrees) share the objects.
    set(CMAKE_C_COMPILER_LAUNCHER env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} ${CHOREOSEG_CCACHE})
    set(CMAKE_CXX_COMPILER_LAUNCHER env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} ${CHOREOSEG_CCACHE})
  endif()
endif()

# -O1 as the sanitizers' documentation advises, and line tables only: every frame of a report
# keeps its file:line, and the build compiles and links in far less time than -O2 -g.
set(CHOREOSEG_SANITIZE_OPT_FLAGS -O1 -g1 CACHE STRING "Optimisation and debug flags of the sanitizer build (after the build type's)")
if(CHOREOSEG_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
                      ${CHOREOSEG_SANITIZE_OPT_FLAGS})
  # GCC 12 reports false maybe-uninitialized warnings inside libstdc++'s <regex> and
  # <functional> once ASan instruments them; keep them visible but not fatal here.
  add_compile_options(-Wno-error=maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(AUBIO REQUIRED IMPORTED_TARGET aubio)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
pkg_check_modules(SAMPLERATE REQUIRED IMPORTED_TARGET samplerate)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)

# Warnings apply to our own targets only, never to the Debian headers we include.
function(choreoseg_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(CHOREOSEG_UNITY_BUILD AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # Merged, every source is an included file, where GCC takes a test fixture in an
    # anonymous namespace for a header's mistake.
    target_compile_options(${target} PRIVATE -Wno-subobject-linkage)
  endif()
  if(CHOREOSEG_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

add_subdirectory(audio)
add_subdirectory(motion)
add_subdirectory(fusion)
add_subdirectory(tools)

if(CHOREOSEG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
