# The CTest suites: one GoogleTest binary per file, named <lib>/<name> (vigil_add_test).
add_library(vigil_test_support STATIC support/test_main.cpp support/temp_dir.cpp)
target_include_directories(vigil_test_support PUBLIC support)
target_link_libraries(vigil_test_support PUBLIC GTest::gtest)
# The PostgreSQL server of the suites that run against both incident-store backends.
add_library(vigil_test_pg STATIC support/pg_test_server.cpp)
target_include_directories(vigil_test_pg PUBLIC support)
target_compile_definitions(vigil_test_pg PRIVATE
  VIGIL_PG_TEST_SERVER="${PROJECT_SOURCE_DIR}/tests/pg/pg_test_server.sh")

add_subdirectory(engine)
add_subdirectory(hw)
add_subdirectory(cli)
add_subdirectory(packaging)
if(VIGIL_BUILD_GUI)
  add_subdirectory(widgets)
  add_subdirectory(gui)
  add_subdirectory(review)
endif()

find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layering/includes
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.py ${PROJECT_SOURCE_DIR})
# No source file over 600 lines (issue 13).
add_test(NAME layering/file_sizes
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_file_sizes.py ${PROJECT_SOURCE_DIR})
add_test(NAME layering/include_paths
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_include_paths.py
                 ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/compile_commands.json)
