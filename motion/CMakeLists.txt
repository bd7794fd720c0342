# Sources are globbed so that adding a file to the module needs no edit here.
file(GLOB CHOREOSEG_MOTION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(choreoseg_motion STATIC ${CHOREOSEG_MOTION_SOURCES})
target_include_directories(choreoseg_motion PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(choreoseg_motion PUBLIC choreoseg_core Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)
choreoseg_target_defaults(choreoseg_motion)
