# engine/: the science and the data. Plain C++ on OpenCV, Eigen, PCL, SQLite, libsodium.
# No Qt target may appear in any link list below (checked by tests/auto/layering).

vigil_add_library(vigil_engine_core
  SOURCES core/error.cpp core/progress.cpp core/vanishing_point.cpp core/light.cpp core/version.cpp core/output_folder.cpp
  PUBLIC_DEPS opencv_core Eigen3::Eigen
  PRIVATE_DEPS opencv_imgcodecs)
target_compile_definitions(vigil_engine_core PRIVATE VIGIL_VERSION_STRING="${PROJECT_VERSION}")

vigil_add_library(vigil_engine_geometry
  SOURCES geometry/pinhole_camera.cpp
  PUBLIC_DEPS vigil_engine_core)

# The whole engine, for the layers above.
add_library(vigil_engine INTERFACE)
target_link_libraries(vigil_engine INTERFACE vigil_engine_core vigil_engine_geometry)
