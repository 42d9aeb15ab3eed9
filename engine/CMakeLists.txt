# engine/: the science and the data. Plain C++ on OpenCV, Eigen, PCL, SQLite, libsodium.
# No Qt target may appear in any link list here (tests/auto/engine checks the headers).
#
# One folder per concern (a COLMAP "area"), each with its own CMakeLists.txt defining a
# static library vigil_engine_<concern> and adding it to vigil_engine, the whole engine.

add_library(vigil_engine INTERFACE)

file(GLOB concern_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(list ${concern_lists})
  get_filename_component(dir ${list} DIRECTORY)
  add_subdirectory(${dir})
endforeach()
