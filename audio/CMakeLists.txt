# The shared core (BeatGrid, limits, JSON scans, median, quoting) is a library of its own.
add_subdirectory(core)

# Sources are globbed so that adding a file to the module needs no edit here.
file(GLOB CHOREOSEG_AUDIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(choreoseg_audio STATIC ${CHOREOSEG_AUDIO_SOURCES})
target_include_directories(choreoseg_audio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(choreoseg_audio PUBLIC choreoseg_core PkgConfig::AUBIO PkgConfig::SNDFILE PkgConfig::FFTW3 PkgConfig::SAMPLERATE)
choreoseg_target_defaults(choreoseg_audio)
# The onset analysis runs its FFTs in single precision (fftw3f): float input, twice the speed.
pkg_check_modules(FFTW3F REQUIRED IMPORTED_TARGET fftw3f)
target_link_libraries(choreoseg_audio PUBLIC PkgConfig::FFTW3F)
# aubio (with FFmpeg behind it) is dlopen()ed by the reference tracker only; --as-needed
# keeps it off the programs' load list so every run does not pay ~0.1 s to load it.
target_link_libraries(choreoseg_audio PUBLIC ${CMAKE_DL_LIBS})
target_link_options(choreoseg_audio INTERFACE "LINKER:--as-needed")
# The learned beat activation runs its network with Eigen; its shipped weights are embedded.
target_link_libraries(choreoseg_audio PUBLIC Eigen3::Eigen)
include(${CMAKE_CURRENT_SOURCE_DIR}/embed_beat_model.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/embed_bar_phase_model.cmake)
