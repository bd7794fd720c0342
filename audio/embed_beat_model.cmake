# Compiles the shipped beat activation weights into choreoseg_audio, so the binary finds
# them wherever it runs. Re-runs when the weights file changes.
set(CHOREOSEG_BEAT_MODEL ${PROJECT_SOURCE_DIR}/data/models/beat_tcn_v1.bin)
set(CHOREOSEG_BEAT_MODEL_CPP ${CMAKE_CURRENT_BINARY_DIR}/beat_model_embedded.cpp)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CHOREOSEG_BEAT_MODEL})
if(EXISTS ${CHOREOSEG_BEAT_MODEL})
  file(READ ${CHOREOSEG_BEAT_MODEL} beat_model_hex HEX)
else()
  # No weights: --tracker net then fails at start-up saying the shipped model is unusable.
  message(WARNING "${CHOREOSEG_BEAT_MODEL} is missing; --tracker net needs --beat-model")
  set(beat_model_hex "")
endif()
string(LENGTH "${beat_model_hex}" beat_model_hex_len)
math(EXPR beat_model_size "${beat_model_hex_len} / 2")
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," beat_model_bytes "${beat_model_hex}")
file(CONFIGURE OUTPUT ${CHOREOSEG_BEAT_MODEL_CPP} CONTENT
"// Generated from data/models/beat_tcn_v1.bin by audio/embed_beat_model.cmake; do not edit.
#include <cstddef>
namespace choreoseg::audio {
extern const unsigned char kShippedBeatModel[];
extern const std::size_t kShippedBeatModelSize;
const unsigned char kShippedBeatModel[] = {@beat_model_bytes@ 0};
const std::size_t kShippedBeatModelSize = @beat_model_size@;
}  // namespace choreoseg::audio
" @ONLY)
target_sources(choreoseg_audio PRIVATE ${CHOREOSEG_BEAT_MODEL_CPP})
