# The command-line program. Subcommands live one per file (cmd_*.cpp) in a library,
# so tests can link the shared helpers (atomic output, exit codes) without a process.
file(GLOB CHOREOSEG_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/choreoseg/*.cpp)
list(REMOVE_ITEM CHOREOSEG_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/choreoseg/main.cpp)
add_library(choreoseg_cli STATIC ${CHOREOSEG_CLI_SOURCES})
target_include_directories(choreoseg_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(choreoseg_cli PUBLIC choreoseg_pipeline choreoseg_audio choreoseg_motion choreoseg_fusion choreoseg_synth choreoseg_eval
                                           CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(choreoseg_cli PUBLIC CHOREOSEG_VERSION="${PROJECT_VERSION}")
choreoseg_target_defaults(choreoseg_cli)

add_executable(choreoseg choreoseg/main.cpp)
target_link_libraries(choreoseg PRIVATE choreoseg_cli)
choreoseg_target_defaults(choreoseg)
# The binary sits at build/choreoseg, where the README and scripts call it.
set_target_properties(choreoseg PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Further tools (sample generator, benchmarks) add their own subdirectory with a CMakeLists.txt.
file(GLOB CHOREOSEG_TOOL_DIRS CONFIGURE_DEPENDS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${CHOREOSEG_TOOL_DIRS})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
