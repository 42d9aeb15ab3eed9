# widgets/: reusable Qt widgets that show things (engine results, camera frames, device
# states). They compute nothing: algorithms live in engine/, devices in hw/.
# One folder per concern, each one static library vigil_widgets_<folder> with its public
# headers in <folder>/include/vigil/widgets/<folder>/ (on the include path of that library
# and of what links it, nothing else): common/ (conversion, theme, display helpers),
# camera/ (the picture), tools/ (QGIS-style tools of the camera view: the ROI), overlays/
# (MeshLab-style decorations over the picture: needles, VPs, clusters, danger zones),
# alarms/ (the zone alarms' status and list), analysis/ (normal maps, verdict, its charts
# as the engine gives them), station/ (the rig's devices), review/, commissioning/,
# health/ and depth/ (the 3D view, vigil_widgets_cloud3d).

foreach(concern common camera tools overlays alarms analysis station review commissioning health depth)
  add_subdirectory(${concern})
endforeach()
