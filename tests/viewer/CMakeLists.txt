add_executable(test_viewer
  test_colour_map.cpp test_scalar_colours.cpp test_palette.cpp test_layers.cpp test_camera.cpp
  test_viewer_options.cpp test_run_report.cpp test_cavity_labels.cpp test_viewer_data.cpp
  test_point_picking.cpp test_viewer_scene.cpp test_crass_view.cpp)
target_link_libraries(test_viewer PRIVATE crass::viewer crass::assess_generators VTK::IOImage VTK::CommonDataModel
                      crass_test_main)
target_compile_definitions(test_viewer PRIVATE CRASS_VIEW_BINARY="$<TARGET_FILE:crass-view>")
add_dependencies(test_viewer crass-view)
crass_set_warnings(test_viewer)

# Tests that need no display, one CTest test each ("viewer." + the Catch name).
catch_discover_tests(test_viewer TEST_SPEC "~[display]" TEST_PREFIX "viewer.")
# The rendering tests, under Xvfb when there is no display (see with_display.sh).
add_test(NAME viewer.screenshot
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/with_display.sh $<TARGET_FILE:test_viewer> "[display]")
