# Fuzzing (issue 19): one entry point per parser of outside input (fuzz_targets.h), driven
#  - by libFuzzer under clang (VIGIL_BUILD_FUZZ, the `fuzz` preset): fuzz_<target>, run by
#    tests/fuzz/run_fuzz.sh;
#  - by the corpus replay test under any compiler (fuzz/corpus_replay), so every seed and
#    every input of a fixed crash is checked in CI without clang.
if(NOT TARGET vigil_engine_planes)
  message(STATUS "PCL not found: no fuzz targets and no corpus replay (the cloud parsers need it)")
  return()
endif()
add_library(vigil_fuzz_targets STATIC fuzz_targets.cpp fuzz_devices_options.cpp)
target_include_directories(vigil_fuzz_targets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/app/cli)  # the CLI's option parsers (header-only)
# Only the concerns with parsers (not the whole engine and simulator: the clang build stays small).
target_link_libraries(vigil_fuzz_targets PUBLIC vigil_engine_zones vigil_engine_planes vigil_engine_photometric
                      vigil_engine_incidents vigil_hw_usb vigil_hw_station_config opencv_imgcodecs opencv_imgproc)
vigil_warnings(vigil_fuzz_targets)

set(vigil_fuzz_corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

if(VIGIL_BUILD_FUZZ)
  # entry point name -> target (fuzz_targets.h)
  set(vigil_fuzz_entries stationFile:station_file zonesFile:zones_file pcdCloud:pcd_cloud plyCloud:ply_cloud depthPng:depth_png
      evidenceFile:evidence_file relayReplies:relay_replies cliOptions:cli_options
      diligentFolder:diligent_folder photometricSet:photometric_set displayedText:display_text)
  foreach(pair ${vigil_fuzz_entries})
    string(REPLACE ":" ";" parts ${pair})
    list(GET parts 0 entry)
    list(GET parts 1 name)
    add_executable(fuzz_${name} fuzz_main.cpp)
    target_compile_definitions(fuzz_${name} PRIVATE VIGIL_FUZZ_ENTRY=${entry})
    target_link_libraries(fuzz_${name} PRIVATE vigil_fuzz_targets)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    list(APPEND vigil_fuzz_all fuzz_${name})
  endforeach()
  add_custom_target(fuzz_all DEPENDS ${vigil_fuzz_all})
endif()

if(VIGIL_BUILD_TESTS)
  vigil_add_test(fuzz corpus_replay SOURCES tst_fuzz_corpus.cpp DEPS vigil_fuzz_targets TIMEOUT 120)
  target_compile_definitions(tst_fuzz_corpus_replay PRIVATE VIGIL_FUZZ_CORPUS="${vigil_fuzz_corpus}")
  # Seeds of the targets vigil-cli does not write (make_seeds.sh runs both).
  add_executable(vigil-fuzz-seeds make_seeds.cpp)
  target_link_libraries(vigil-fuzz-seeds PRIVATE vigil_fuzz_targets vigil_hw_sim)
  vigil_warnings(vigil-fuzz-seeds)
endif()
