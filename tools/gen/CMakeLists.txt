# The sample and synthetic-data generator: a library (so tests can call it without a
# process) and the `choreoseg-gen` program that writes the committed sample and dev corpora.
file(GLOB CHOREOSEG_GEN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM CHOREOSEG_GEN_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(choreoseg_gen STATIC ${CHOREOSEG_GEN_SOURCES})
# Headers are included as "gen/<name>.h".
target_include_directories(choreoseg_gen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(choreoseg_gen PUBLIC choreoseg_core choreoseg_motion Eigen3::Eigen CLI11::CLI11
                                           nlohmann_json::nlohmann_json PkgConfig::SNDFILE)
choreoseg_target_defaults(choreoseg_gen)

add_executable(choreoseg-gen main.cpp)
target_link_libraries(choreoseg-gen PRIVATE choreoseg_gen)
choreoseg_target_defaults(choreoseg-gen)
# Beside build/choreoseg, where data/sample/README.md and the scripts call it.
set_target_properties(choreoseg-gen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
