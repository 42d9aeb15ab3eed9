# vigil-cli tested from outside, as tshark tests Wireshark's engine: exit codes, one-line
# errors, files written only on success.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME cli/render_contract
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_render_cli.py $<TARGET_FILE:vigil-cli>)
set_tests_properties(cli/render_contract PROPERTIES TIMEOUT 300)
add_test(NAME cli/vp_contract
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_vp_cli.py $<TARGET_FILE:vigil-cli>)
set_tests_properties(cli/vp_contract PROPERTIES TIMEOUT 600
                     ENVIRONMENT "VIGIL_SHARED_DATA=${PROJECT_SOURCE_DIR}/../shared/data")
add_test(NAME cli/normals_contract
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_normals_cli.py $<TARGET_FILE:vigil-cli>)
set_tests_properties(cli/normals_contract PROPERTIES TIMEOUT 300)
add_test(NAME cli/segment_contract
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_segment_cli.py $<TARGET_FILE:vigil-cli>)
set_tests_properties(cli/segment_contract PROPERTIES TIMEOUT 300)

add_test(NAME cli/hardware
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_hw_cli.py $<TARGET_FILE:vigil-cli>)
set_tests_properties(cli/hardware PROPERTIES TIMEOUT 300)

add_test(NAME cli/incidents_contract
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_incidents_cli.py $<TARGET_FILE:vigil-cli>)
set_tests_properties(cli/incidents_contract PROPERTIES TIMEOUT 600)
add_test(NAME cli/enhance
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_enhance_cli.py $<TARGET_FILE:vigil-cli>)
set_tests_properties(cli/enhance PROPERTIES TIMEOUT 300)
