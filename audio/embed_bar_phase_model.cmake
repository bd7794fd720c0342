# Compiles the shipped bar-phase weights (a small text file) into choreoseg_audio, so the binary
# finds them wherever it runs. Re-runs when the weights file changes.
set(CHOREOSEG_BAR_MODEL ${PROJECT_SOURCE_DIR}/data/models/bar_phase_v1.txt)
set(CHOREOSEG_BAR_MODEL_CPP ${CMAKE_CURRENT_BINARY_DIR}/bar_phase_model_embedded.cpp)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CHOREOSEG_BAR_MODEL})
file(READ ${CHOREOSEG_BAR_MODEL} bar_model_text)
file(CONFIGURE OUTPUT ${CHOREOSEG_BAR_MODEL_CPP} CONTENT
"// Generated from data/models/bar_phase_v1.txt by audio/embed_bar_phase_model.cmake; do not edit.
namespace choreoseg::audio {
extern const char kShippedBarPhaseModel[];
const char kShippedBarPhaseModel[] = R\"bar_model(@bar_model_text@)bar_model\";
}  // namespace choreoseg::audio
" @ONLY)
target_sources(choreoseg_audio PRIVATE ${CHOREOSEG_BAR_MODEL_CPP})
