# The 3D view of clouds and planes: VTK's Qt-free modules behind one widget (cloud_view_3d.cpp
# is the only file that includes VTK). Debian 12's VTK 9.1 builds its Qt widget for Qt 5, so
# the view renders off-screen into an image that the Qt 6 widget paints.
# What it draws (cloud_scene.h, plain data) is its own header-only library, built with or
# without VTK, so that the app makes its scenes either way.
add_library(vigil_widgets_cloud_scene INTERFACE)
target_include_directories(vigil_widgets_cloud_scene INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vigil_widgets_cloud_scene INTERFACE Qt6::Gui)

find_package(VTK 9.1 QUIET COMPONENTS CommonCore CommonDataModel FiltersCore FiltersSources RenderingCore
             RenderingOpenGL2 RenderingUI)
if(NOT VTK_FOUND)
  message(STATUS "VTK not found: no 3D cloud view (the Depth tab shows the planes as text)")
  return()
endif()
vigil_add_library(vigil_widgets_cloud3d
  SOURCES include/vigil/widgets/depth/cloud_scene.h include/vigil/widgets/depth/cloud_view_3d.h cloud_view_3d.cpp
  PUBLIC_DEPS vigil_widgets_cloud_scene Qt6::Widgets
  PRIVATE_DEPS ${VTK_LIBRARIES})
set_target_properties(vigil_widgets_cloud3d PROPERTIES AUTOMOC ON)
# VTK's object factories (the OpenGL2 render window, mappers) register per module.
vtk_module_autoinit(TARGETS vigil_widgets_cloud3d MODULES ${VTK_LIBRARIES})
