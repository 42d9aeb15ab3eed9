cmake_minimum_required(VERSION 3.25)

# C is enabled because VTK (pulled in by PCL's CMake config) probes a C compiler.
project(Vigil VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "CCTV operator workstation: photometric stereo, vanishing points, incident log")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(VIGIL_BUILD_TESTS "Build the CTest suites" ON)
option(VIGIL_BUILD_BENCH "Build the Google Benchmark programs (tests/bench)" ON)
option(VIGIL_BUILD_GUI "Build the Qt workstation and widgets" ON)
option(VIGIL_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(VIGIL_BUILD_FUZZ "Build the libFuzzer targets (tests/fuzz; clang, the fuzz preset)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(VigilHelpers)

# --- third-party -----------------------------------------------------------------------
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# Modules by name: ${OpenCV_LIBS} would bring highgui, which links Qt 5.
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d ml video)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)
# The incident store's PostgreSQL backend (issue 15); included only in engine/incidents/pg_backend.cpp.
pkg_check_modules(LIBPQ REQUIRED IMPORTED_TARGET libpq)
find_package(SQLite3 REQUIRED)

# PCL's config would find VTK, and Debian's VTK drags Qt 5 in: keep VTK out.
set(CMAKE_DISABLE_FIND_PACKAGE_VTK ON)
find_package(PCL 1.13 QUIET COMPONENTS common sample_consensus segmentation io)
unset(CMAKE_DISABLE_FIND_PACKAGE_VTK)

if(VIGIL_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Charts Concurrent Test LinguistTools)
  # AUTOMOC is switched on per Qt target (widgets/, app/gui/), not globally: the engine and
  # hw libraries get no Qt tooling at all.
endif()

if(VIGIL_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()

# --- the layers (engine <- hw <- widgets <- app) -------------------------------------
add_subdirectory(engine)
add_subdirectory(hw)
if(VIGIL_BUILD_GUI)
  add_subdirectory(widgets)
  add_subdirectory(translations)
endif()
add_subdirectory(app)
# install() rules and the Debian package (cpack -G DEB)
add_subdirectory(packaging)

if(VIGIL_BUILD_TESTS)
  add_subdirectory(tests/auto)
endif()
if(VIGIL_BUILD_TESTS OR VIGIL_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(VIGIL_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(tests/bench)
  add_subdirectory(tests/soak)
endif()
