# The PDF report of one incident (QPdfWriter), shared by vigil and vigil-cli (export --pdf).
# Qt Gui only, no widgets: its input is a plain struct read from the store, its images are
# decoded from the stored evidence here.
vigil_add_library(vigil_report
  SOURCES evidence_images.h evidence_images.cpp incident_report.h incident_report.cpp
          report_from_store.h report_from_store.cpp
  PUBLIC_DEPS Qt6::Gui vigil_engine_incidents vigil_engine_photometric opencv_core
  PRIVATE_DEPS opencv_imgproc)
target_include_directories(vigil_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
