# Evaluation: beat and boundary scores against truth, and the reader of the time lists that
# truth and predictions come in. It needs only the core (BeatGrid for beat-relative
# tolerances), so a scorer can be linked without the analysis it scores. Sources are globbed.
file(GLOB CHOREOSEG_EVAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(choreoseg_eval STATIC ${CHOREOSEG_EVAL_SOURCES})
target_include_directories(choreoseg_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(choreoseg_eval PUBLIC choreoseg_core)
choreoseg_target_defaults(choreoseg_eval)
