# Issue 17: the installed files, not the build tree. The CLI reference and the man pages
# follow the programs' --help; the desktop entry and AppStream file validate; an install
# under any prefix finds its shared files, moved or not, and never the source's.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

add_test(NAME packaging/install_prefix
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_install_prefix.py
                 ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} $<TARGET_FILE:vigil-cli>)
set_tests_properties(packaging/install_prefix PROPERTIES TIMEOUT 300)

if(TARGET vigil)
  add_test(NAME packaging/cli_reference
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/docs/cli_reference.py
                   $<TARGET_FILE:vigil-cli> $<TARGET_FILE:vigil> --check)
  set_tests_properties(packaging/cli_reference PROPERTIES TIMEOUT 120)
endif()

find_program(APPSTREAMCLI appstreamcli)
find_program(DESKTOP_FILE_VALIDATE desktop-file-validate)
if(APPSTREAMCLI AND DESKTOP_FILE_VALIDATE)
  add_test(NAME packaging/desktop_metadata
           COMMAND sh -c "\"$1\" validate --no-net \"$3/org.vigilproject.Vigil.metainfo.xml\" && \"$2\" \"$3/org.vigilproject.Vigil.desktop\""
                   sh ${APPSTREAMCLI} ${DESKTOP_FILE_VALIDATE} ${PROJECT_SOURCE_DIR}/packaging/desktop)
else()
  message(STATUS "appstreamcli or desktop-file-validate missing (packaging/install-deps.sh): "
                 "packaging/desktop_metadata not registered")
endif()
