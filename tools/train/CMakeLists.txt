# choreoseg-features: dumps the learned beat activation's input features (the exact C++
# log filterbank) for a list of audio files, so training sees what the binary computes.
add_executable(choreoseg-features dump_features.cpp)
target_include_directories(choreoseg-features PRIVATE ${PROJECT_SOURCE_DIR}/audio/src)
target_link_libraries(choreoseg-features PRIVATE choreoseg_audio)
choreoseg_target_defaults(choreoseg-features)
set_target_properties(choreoseg-features PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# choreoseg-tempo-candidates: dumps the tempo-level candidates and their features, as the
# tracker computes them, for the level model's fit (fit_tempo_level.py).
add_executable(choreoseg-tempo-candidates dump_tempo_candidates.cpp)
target_include_directories(choreoseg-tempo-candidates PRIVATE ${PROJECT_SOURCE_DIR}/audio/src)
target_link_libraries(choreoseg-tempo-candidates PRIVATE choreoseg_audio)
choreoseg_target_defaults(choreoseg-tempo-candidates)
set_target_properties(choreoseg-tempo-candidates PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# choreoseg-bar-candidates: dumps the beats and the bar readings (meter, phase) the bar decision
# weighs with their features, for the learned bar-phase choice (fit_bar_phase.py).
add_executable(choreoseg-bar-candidates dump_bar_candidates.cpp)
target_include_directories(choreoseg-bar-candidates PRIVATE ${PROJECT_SOURCE_DIR}/audio/src)
target_link_libraries(choreoseg-bar-candidates PRIVATE choreoseg_audio)
choreoseg_target_defaults(choreoseg-bar-candidates)
set_target_properties(choreoseg-bar-candidates PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
