# Generators: synthetic scans and the artificial cavities cut out of them (with the
# cavity list `crass cut` writes). Nothing here measures a fill.
crass_add_module(assess_generators
  SOURCES
    src/synthetic.cpp
    src/synthetic_body.cpp
    src/body_sampling.cpp
    src/body_scanlines.cpp
    src/artificial_cavities.cpp
    src/cavity_list.cpp
  PUBLIC_DEPS crass::core pcl_common pcl_kdtree pcl_search
  PRIVATE_DEPS crass::filters crass::io yaml-cpp)

# The metric: a fill of artificial cavities against the removed points (or of real
# holes against the scan's faces). It reads the generators' cavity descriptions.
crass_add_module(assess
  SOURCES
    src/statistics.cpp
    src/analytic_surface.cpp
    src/assessment.cpp
    src/assessment_table.cpp
    src/assessment_mesh.cpp
  PUBLIC_DEPS crass::assess_generators crass::core pcl_common pcl_kdtree pcl_search
  PRIVATE_DEPS crass::filters)

# The X display that VTK renders through (crass/assess/x_display.h), shared by the plots
# below and by crass-view: static and not installed, like its two users.
find_package(X11 QUIET)
if(TARGET X11::X11)
  add_library(crass_x_display STATIC src/x_display.cpp)
  add_library(crass::x_display ALIAS crass_x_display)
  target_include_directories(crass_x_display PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
  target_compile_features(crass_x_display PUBLIC cxx_std_17)
  target_link_libraries(crass_x_display PRIVATE X11::X11)
  crass_set_warnings(crass_x_display)
endif()

# The PNG plots of an assessment, drawn with VTK offscreen. A separate library so that
# crass::assess has no VTK dependency; static and not installed, since only the crass
# binary links it (the exported package does not find VTK).
find_package(VTK QUIET COMPONENTS
  ChartsCore CommonColor CommonCore CommonDataModel IOImage InteractionStyle
  RenderingContext2D RenderingContextOpenGL2 RenderingCore RenderingFreeType
  RenderingOpenGL2 ViewsContext2D)
if(VTK_FOUND AND TARGET crass::x_display)
  add_library(crass_assess_plots STATIC src/assessment_plots.cpp)
  add_library(crass::assess_plots ALIAS crass_assess_plots)
  target_include_directories(crass_assess_plots PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
  target_link_libraries(crass_assess_plots PUBLIC crass::assess PRIVATE crass::x_display ${VTK_LIBRARIES})
  vtk_module_autoinit(TARGETS crass_assess_plots MODULES ${VTK_LIBRARIES})
  crass_set_warnings(crass_assess_plots)
  set(CRASS_HAVE_PLOTS ON CACHE INTERNAL "crass::assess_plots is built")
else()
  message(STATUS "VTK or X11 not found: crass assess --plots is disabled")
  set(CRASS_HAVE_PLOTS OFF CACHE INTERNAL "crass::assess_plots is built")
endif()
