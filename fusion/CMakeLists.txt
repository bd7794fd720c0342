# Segmentation: the two clocks joined (offset estimation, grid sync), the refiner, the cues
# and the methods. Sources are globbed so that adding a file needs no edit here.
file(GLOB CHOREOSEG_FUSION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(choreoseg_fusion STATIC ${CHOREOSEG_FUSION_SOURCES})
target_include_directories(choreoseg_fusion PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(choreoseg_fusion PUBLIC choreoseg_core choreoseg_motion Eigen3::Eigen)
choreoseg_target_defaults(choreoseg_fusion)

# The units built on segmentation, each a library of its own: synthesis from segmented
# primitives, and the scores that evaluate beats and boundaries against truth.
add_subdirectory(synth)
add_subdirectory(eval)
# The pipeline that joins audio, motion and fusion into one segmentation run.
add_subdirectory(pipeline)
