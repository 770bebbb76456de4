# crass-view and its library crass::viewer. Added by the top-level CMakeLists.txt only
# when VTK 9 (rendering, annotation, interaction, PNG) and X11 were found. Not
# installed as a library (the exported package stays free of VTK); the executable is.
set(CRASS_VIEWER_VTK_TARGETS
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::FiltersCore
  VTK::FiltersSources VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingAnnotation
  VTK::RenderingFreeType VTK::InteractionStyle VTK::IOImage)

add_library(crass_viewer STATIC
  src/colour_map.cpp
  src/scalar_colours.cpp
  src/palette.cpp
  src/layers.cpp
  src/camera.cpp
  src/run_report.cpp
  src/cavity_labels.cpp
  src/viewer_data.cpp
  src/viewer_options.cpp
  src/point_picking.cpp
  src/viewer_scene.cpp)
add_library(crass::viewer ALIAS crass_viewer)
target_include_directories(crass_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(crass_viewer PUBLIC cxx_std_17)
target_link_libraries(crass_viewer
  PUBLIC crass::pipeline crass::filters crass::io crass::x_display pcl_kdtree pcl_search
  PRIVATE yaml-cpp ${CRASS_VIEWER_VTK_TARGETS})
crass_set_warnings(crass_viewer)
# VTK's object factories (OpenGL2 render window, FreeType text) register from the
# translation units that include the VTK headers.
vtk_module_autoinit(TARGETS crass_viewer
  MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)

add_executable(crass-view src/crass_view.cpp)
target_link_libraries(crass-view PRIVATE crass::viewer)
crass_set_warnings(crass-view)
install(TARGETS crass-view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
