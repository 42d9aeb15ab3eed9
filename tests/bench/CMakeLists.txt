# Google Benchmark programs. Each reports medians and, for every BM_X with a BM_X_Baseline,
# the ratio baseline / X measured in the same process (bench_main.cpp). Run them all with
#   cmake --build --preset release --target bench && build/release/tests/bench/vigil_bench
add_executable(vigil_bench bench_main.cpp bench_render.cpp bench_segment.cpp bench_vp.cpp bench_photometric.cpp bench_incidents.cpp bench_enhance.cpp)
target_link_libraries(vigil_bench PRIVATE vigil_hw benchmark::benchmark opencv_core)
vigil_warnings(vigil_bench)
# The planes against PCL's own RANSAC (the one other PCL translation unit).
if(TARGET vigil_engine_planes)
  target_sources(vigil_bench PRIVATE bench_planes.cpp bench_planes_depth.cpp)
  target_link_libraries(vigil_bench PRIVATE vigil_engine_planes ${PCL_LIBRARIES})
  target_include_directories(vigil_bench SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_compile_definitions(vigil_bench PRIVATE ${PCL_DEFINITIONS})
endif()
add_custom_target(bench DEPENDS vigil_bench)

# The GUI thread's stalls over a run of the real window (a measurement, not a test: it prints
# its numbers). VIGIL_PROBE_SECONDS sets the length (default 60):
#   QT_QPA_PLATFORM=offscreen build/release/tests/bench/vigil_latency_probe
if(TARGET vigil_gui AND TARGET vigil_qt_test_support)
  add_executable(vigil_latency_probe latency_probe.cpp)
  target_link_libraries(vigil_latency_probe PRIVATE vigil_gui vigil_qt_test_support vigil_test_support Qt6::Test
                                                    GTest::gtest)
  vigil_warnings(vigil_latency_probe)
  add_dependencies(bench vigil_latency_probe)
endif()

# The 3D view's redraw while turning (needs an X display with OpenGL: run under xvfb-run).
if(TARGET vigil_widgets_cloud3d)
  add_executable(vigil_bench_cloud_view bench_main.cpp bench_cloud_view.cpp)
  target_link_libraries(vigil_bench_cloud_view PRIVATE vigil_widgets_cloud3d benchmark::benchmark opencv_core)
  vigil_warnings(vigil_bench_cloud_view)
  add_dependencies(bench vigil_bench_cloud_view)
endif()

# The incident log with several writers at once (issue 15): one writer process, and the driver
# that runs 8 of them against a PostgreSQL server of its own (or an SQLite file), checks that
# every reported commit is there and the chain verifies, and with --crash kills writers and
# the server (pg_ctl stop -m immediate) mid-write:
#   python3 tests/bench/pg_writers.py build/release [--writers 8 --count 500] [--crash 10]
add_executable(vigil_incident_writer incident_writer.cpp)
target_link_libraries(vigil_incident_writer PRIVATE vigil_app_common vigil_engine)
vigil_warnings(vigil_incident_writer)
add_dependencies(bench vigil_incident_writer)

# The review page of 100 from 100,000 incidents on PostgreSQL (with its plan) against SQLite:
#   build/release/tests/bench/vigil_bench_pg
if(TARGET vigil_test_pg)  # the tests' server fixture (tests/auto)
  add_executable(vigil_bench_pg bench_main.cpp bench_pg_review.cpp)
  target_link_libraries(vigil_bench_pg PRIVATE vigil_engine vigil_test_pg vigil_test_support benchmark::benchmark
                                               SQLite::SQLite3 opencv_core)
  vigil_warnings(vigil_bench_pg)
  add_dependencies(bench vigil_bench_pg)
endif()
