# Shared build settings and the helpers every layer uses.

# vigil_warnings(TARGET): the project's warning set on one target.
function(vigil_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local>
                                           -Wnon-virtual-dtor -Wcast-align)
  if(VIGIL_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# vigil_add_library(NAME SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# A static library; public headers under ${CMAKE_CURRENT_SOURCE_DIR}/include when it exists.
function(vigil_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  endif()
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  vigil_warnings(${name})
endfunction()

# vigil_add_test(LIB NAME SOURCES ... DEPS ... [QT]): one GoogleTest binary per test file,
# registered with CTest as <lib>/<name> (like COLMAP_ADD_TEST). QT tests run offscreen.
function(vigil_add_test lib name)
  cmake_parse_arguments(ARG "QT" "TIMEOUT" "SOURCES;DEPS" ${ARGN})
  set(target tst_${lib}_${name})
  add_executable(${target} ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE ${ARG_DEPS} vigil_test_support GTest::gtest)
  vigil_warnings(${target})
  add_test(NAME ${lib}/${name} COMMAND ${target})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  set_tests_properties(${lib}/${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT})
  if(ARG_QT)
    # Their own application data (incident log, zones files), never the user's.
    set_tests_properties(${lib}/${name} PROPERTIES ENVIRONMENT
      "QT_QPA_PLATFORM=offscreen;XDG_DATA_HOME=${CMAKE_BINARY_DIR}/test-data/${lib}_${name}")
  endif()
endfunction()
