# The segmentation pipeline: a typed request in, a typed result out (run_segmentation.h).
# The command-line program and any other caller share it; it knows no flags and no JSON
# output, only the files it reads (beats JSON, boundary model). Sources are globbed.
file(GLOB CHOREOSEG_PIPELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(choreoseg_pipeline STATIC ${CHOREOSEG_PIPELINE_SOURCES})
target_include_directories(choreoseg_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                            PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(choreoseg_pipeline PUBLIC choreoseg_fusion choreoseg_synth choreoseg_audio choreoseg_motion choreoseg_core
                                                nlohmann_json::nlohmann_json)
choreoseg_target_defaults(choreoseg_pipeline)
