# The camera picture: the view with its tools and overlays' interfaces, and the strip of
# the station's cameras.
vigil_add_library(vigil_widgets_camera
  SOURCES
    include/vigil/widgets/camera/camera_tool.h
    include/vigil/widgets/camera/camera_overlay.h
    include/vigil/widgets/camera/camera_view.h camera_view.cpp
    include/vigil/widgets/camera/camera_strip.h camera_strip.cpp
  PUBLIC_DEPS vigil_widgets_common Qt6::Widgets)
set_target_properties(vigil_widgets_camera PROPERTIES AUTOMOC ON)
