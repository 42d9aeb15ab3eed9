# vigil-cli tested from outside, as tshark tests Wireshark's engine: exit codes, one-line
# errors, files written only on success. Each script uses the standard library only.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# vigil_add_cli_test(NAME SCRIPT [TIMEOUT seconds]): CTest cli/NAME runs SCRIPT on vigil-cli.
function(vigil_add_cli_test name script)
  cmake_parse_arguments(ARG "" "TIMEOUT" "" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_test(NAME cli/${name}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:vigil-cli>)
  set_tests_properties(cli/${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT}
                       ENVIRONMENT "VIGIL_SHARED_DATA=${PROJECT_SOURCE_DIR}/../shared/data")
endfunction()

vigil_add_cli_test(render_contract test_render_cli.py)
vigil_add_cli_test(vp_contract test_vp_cli.py TIMEOUT 600)
vigil_add_cli_test(normals_contract test_normals_cli.py)
vigil_add_cli_test(segment_contract test_segment_cli.py)
vigil_add_cli_test(hardware test_hw_cli.py)
vigil_add_cli_test(incidents_contract test_incidents_cli.py TIMEOUT 600)
vigil_add_cli_test(station_key test_station_key_cli.py TIMEOUT 300)
vigil_add_cli_test(enhance test_enhance_cli.py)
vigil_add_cli_test(zones test_zones_cli.py TIMEOUT 600)
vigil_add_cli_test(train_classifier test_train_classifier_cli.py TIMEOUT 900)
vigil_add_cli_test(cameras test_cameras_cli.py TIMEOUT 120)
vigil_add_cli_test(station test_station_cli.py TIMEOUT 120)
vigil_add_cli_test(rtsp test_rtsp_cli.py TIMEOUT 180)
if(TARGET vigil_engine_planes)
  vigil_add_cli_test(depth test_depth_cli.py TIMEOUT 300)
endif()
vigil_add_cli_test(incidents_postgres test_incidents_pg_cli.py TIMEOUT 300)
