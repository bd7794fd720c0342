# Synthesis: a new dance for a new song from segmented primitives (the primitive library,
# the song's slots, the planner, the renderer and the quality report). It reads
# segmentations, so it links the segmentation library; nothing in segmentation links it.
# Sources are globbed.
file(GLOB CHOREOSEG_SYNTH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(choreoseg_synth STATIC ${CHOREOSEG_SYNTH_SOURCES})
target_include_directories(choreoseg_synth PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(choreoseg_synth PUBLIC choreoseg_fusion choreoseg_motion choreoseg_core Eigen3::Eigen)
choreoseg_target_defaults(choreoseg_synth)
