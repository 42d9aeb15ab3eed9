# What an analysis puts into the incident log: the engine's own account of the verdict (in
# English, with its reason code and numbers), the VPs and colour clusters of the analysed
# frame, and the evidence images.
vigil_add_library(vigil_engine_record
  SOURCES analysis_record.cpp scene_evidence.cpp
  PUBLIC_DEPS vigil_engine_classify vigil_engine_incidents vigil_engine_vp vigil_engine_segment vigil_engine_core
              opencv_core
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
target_link_libraries(vigil_engine INTERFACE vigil_engine_record)
