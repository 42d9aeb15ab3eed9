vigil_add_test(engine zones_file SOURCES tst_zone_file.cpp DEPS vigil_engine opencv_imgproc)
vigil_add_test(engine zones_occupancy SOURCES tst_occupancy.cpp DEPS vigil_engine opencv_imgproc)
# Two minutes of the simulated station at 15 fps (rendered at 320x240).
vigil_add_test(engine zones_station SOURCES tst_station_zones.cpp DEPS vigil_engine vigil_hw opencv_imgproc
               TIMEOUT 900)
