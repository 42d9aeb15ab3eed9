# Issue 8: "English and French complete (no unfinished entry)". lupdate refreshes a copy of
# the French catalogue from the sources' tr() strings as they are now (the same project file
# as the update_translations target); a string added or changed in the code and not yet
# translated comes out unfinished, and the test fails naming how many.
# Inputs: LUPDATE, PROJECT (lupdate's project as qt_add_translations writes it at configure
# time, .cmake), GENERATOR (Qt's script that turns it into lupdate's JSON, which the build
# itself only makes for the update_translations target), TS (the catalogue), WORK (scratch).
file(MAKE_DIRECTORY ${WORK})
file(COPY_FILE ${TS} ${WORK}/vigil_fr.ts)
execute_process(COMMAND ${CMAKE_COMMAND} -DIN_FILE=${PROJECT} -DOUT_FILE=${WORK}/project.json
                        -P ${GENERATOR}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the lupdate project could not be made (${rc}):\n${out}\n${err}")
endif()
execute_process(COMMAND ${LUPDATE} -project ${WORK}/project.json -no-obsolete -locations none
                        -ts ${WORK}/vigil_fr.ts
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "lupdate failed (${rc}):\n${out}\n${err}")
endif()
file(READ ${WORK}/vigil_fr.ts catalogue)
string(REGEX MATCHALL "type=\"unfinished\"" unfinished "${catalogue}")
list(LENGTH unfinished count)
string(REGEX MATCHALL "<message" messages "${catalogue}")
list(LENGTH messages total)
message(STATUS "French catalogue: ${total} strings, ${count} unfinished")
if(total LESS 100)
  message(FATAL_ERROR "lupdate found only ${total} strings: the sources were not read")
endif()
if(count GREATER 0)
  message(FATAL_ERROR "${count} of ${total} strings have no French translation: run "
                      "`cmake --build --preset release --target update_translations` and translate "
                      "the unfinished entries of translations/vigil_fr.ts")
endif()
# An entry marked done but empty (a plural's forms left blank) shows English too.
string(REGEX MATCHALL "<numerusform></numerusform>|<translation></translation>" empty "${catalogue}")
list(LENGTH empty emptyCount)
if(emptyCount GREATER 0)
  message(FATAL_ERROR "${emptyCount} French translations are empty (plural forms or entries marked done "
                      "without text) in translations/vigil_fr.ts")
endif()
