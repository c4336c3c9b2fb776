# The viewer's session (engine/viewer) without drawing: sources connected and switched, live
# tuning, the recorder's hooks, profiles, the Exercise tab's sessions and their reports, all
# through ViewerSession::views() and apply() as the frame loop calls them.
file(GLOB ARMTRACKER_VIEWER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(viewer_tests ${ARMTRACKER_VIEWER_TESTS})
target_link_libraries(viewer_tests PRIVATE armtracker_viewer doctest::doctest)
target_include_directories(viewer_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_compile_options(viewer_tests PRIVATE ${ARMTRACKER_WARNINGS})
target_compile_definitions(viewer_tests PRIVATE ARMTRACKER_BINARY_DIR="${CMAKE_BINARY_DIR}")
doctest_discover_tests(viewer_tests)
