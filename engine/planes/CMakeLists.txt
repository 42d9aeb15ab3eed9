# 3D planes (SPEC.md "3D planes"): sequential RANSAC on point clouds from depth sensors or
# files. PCL reads PCD and PLY, in cloud_io.cpp only (its headers are heavy); the RANSAC
# itself is plain Eigen. Without PCL (it is found QUIET) the concern is left out and
# vigil-cli has no `planes` command.
if(NOT PCL_FOUND)
  message(STATUS "PCL not found: the planes concern and `vigil-cli planes` are not built")
  return()
endif()
vigil_add_library(vigil_engine_planes
  SOURCES plane_extraction.cpp plane_fit.cpp plane_outline.cpp vp_agreement.cpp cloud_io.cpp
  PUBLIC_DEPS vigil_engine_core Eigen3::Eigen
  PRIVATE_DEPS opencv_imgcodecs ${PCL_LIBRARIES})
target_include_directories(vigil_engine_planes SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(vigil_engine_planes PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(vigil_engine INTERFACE vigil_engine_planes)
