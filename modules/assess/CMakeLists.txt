crass_add_module(assess
  SOURCES
    src/synthetic.cpp
    src/synthetic_body.cpp
    src/body_sampling.cpp
    src/body_scanlines.cpp
    src/artificial_cavities.cpp
    src/assessment.cpp
    src/assessment_mesh.cpp
  PUBLIC_DEPS crass::core pcl_common pcl_kdtree pcl_search
  PRIVATE_DEPS crass::filters)

# The PNG plots of an assessment, drawn with VTK offscreen. A separate library so that
# crass::assess has no VTK dependency; static and not installed, since only the crass
# binary links it (the exported package does not find VTK).
find_package(VTK QUIET COMPONENTS
  ChartsCore CommonColor CommonCore CommonDataModel IOImage InteractionStyle
  RenderingContext2D RenderingContextOpenGL2 RenderingCore RenderingFreeType
  RenderingOpenGL2 ViewsContext2D)
if(VTK_FOUND)
  add_library(crass_assess_plots STATIC src/assessment_plots.cpp src/x_display.cpp)
  add_library(crass::assess_plots ALIAS crass_assess_plots)
  target_include_directories(crass_assess_plots PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
  target_link_libraries(crass_assess_plots PUBLIC crass::assess PRIVATE ${VTK_LIBRARIES})
  vtk_module_autoinit(TARGETS crass_assess_plots MODULES ${VTK_LIBRARIES})
  crass_set_warnings(crass_assess_plots)
  set(CRASS_HAVE_PLOTS ON CACHE INTERNAL "crass::assess_plots is built")
else()
  message(STATUS "VTK not found: crass assess --plots is disabled")
  set(CRASS_HAVE_PLOTS OFF CACHE INTERNAL "crass::assess_plots is built")
endif()
