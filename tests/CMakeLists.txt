find_package(GTest REQUIRED)
include(GoogleTest)

# Support code every suite may use: locating shared data, running the CLI.
file(GLOB CHOREOSEG_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(choreoseg_test_support STATIC ${CHOREOSEG_TEST_SUPPORT})
target_include_directories(choreoseg_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(choreoseg_test_support PUBLIC GTest::gtest)
# Private: absolute paths in every suite's flags would keep ccache from sharing test
# objects between checkouts; suites ask source_dir() and choreoseg_binary() instead.
target_compile_definitions(choreoseg_test_support PRIVATE
  CHOREOSEG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CHOREOSEG_BINARY="$<TARGET_FILE:choreoseg>")
choreoseg_target_defaults(choreoseg_test_support)

# One executable per folder: tests/<suite>/*.cpp -> choreoseg_<suite>_tests.
function(choreoseg_test_suite suite)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(choreoseg_${suite}_tests ${sources})
  target_link_libraries(choreoseg_${suite}_tests PRIVATE ${ARGN} choreoseg_test_support GTest::gtest_main)
  choreoseg_target_defaults(choreoseg_${suite}_tests)
  gtest_discover_tests(choreoseg_${suite}_tests
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS ${suite})
endfunction()

# The shared core alone: no audio analysis, motion or fusion behind it.
choreoseg_test_suite(core choreoseg_core)
choreoseg_test_suite(audio choreoseg_audio)
# White-box tests of the decoder's stream handling need its private header.
target_include_directories(choreoseg_audio_tests PRIVATE ${PROJECT_SOURCE_DIR}/audio/src)
choreoseg_test_suite(motion choreoseg_motion)
choreoseg_test_suite(fusion choreoseg_fusion)
# Beat and boundary scores and the truth-file reader.
choreoseg_test_suite(eval choreoseg_eval nlohmann_json::nlohmann_json)
choreoseg_test_suite(tools choreoseg_cli)
# The sample generator (tools/gen) is a library of its own; its tests link it.
if(TARGET choreoseg_gen)
  choreoseg_test_suite(gen choreoseg_gen choreoseg_cli)
endif()
# The segmentation pipeline, called with typed requests on a generated sample.
if(TARGET choreoseg_gen)
  choreoseg_test_suite(pipeline choreoseg_pipeline choreoseg_eval choreoseg_gen)
endif()
# End-to-end tests run the built binary, so it must exist first.
choreoseg_test_suite(cli choreoseg_cli nlohmann_json::nlohmann_json)
if(TARGET choreoseg_cli_tests)
  add_dependencies(choreoseg_cli_tests choreoseg)
endif()
# Synthesis: the planner alone, and the `synth` command end to end.
choreoseg_test_suite(synth choreoseg_synth choreoseg_cli nlohmann_json::nlohmann_json)
add_dependencies(choreoseg_synth_tests choreoseg)

# End-to-end tests of the HTML report in headless Chromium (skip themselves when it is absent).
add_subdirectory(browser)
