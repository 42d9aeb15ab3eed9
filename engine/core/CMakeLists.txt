vigil_add_library(vigil_engine_core
  SOURCES error.cpp progress.cpp vanishing_point.cpp light.cpp version.cpp output_folder.cpp display_text.cpp atomic_file.cpp
          parallel_tasks.cpp
  PUBLIC_DEPS opencv_core Eigen3::Eigen
  PRIVATE_DEPS opencv_imgcodecs)
# Public headers of every concern live in engine/include/vigil/<concern>/.
target_include_directories(vigil_engine_core PUBLIC ${PROJECT_SOURCE_DIR}/engine/include)
target_compile_definitions(vigil_engine_core PRIVATE VIGIL_VERSION_STRING="${PROJECT_VERSION}")
target_link_libraries(vigil_engine INTERFACE vigil_engine_core)
