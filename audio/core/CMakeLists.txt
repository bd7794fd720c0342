# The shared core every module may use: the BeatGrid value type, the input limits, the JSON
# scans, the median and the quoting of input in error messages. It depends on the standard
# library alone, so motion, fusion and the tools read a BeatGrid without linking the audio
# analysis (aubio, libsndfile, FFTW). Sources are globbed.
file(GLOB CHOREOSEG_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(choreoseg_core STATIC ${CHOREOSEG_CORE_SOURCES})
target_include_directories(choreoseg_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
choreoseg_target_defaults(choreoseg_core)
