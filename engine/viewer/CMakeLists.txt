# viewer: the viewer's session (viewer_session.hpp), what the panels act on: the running
# pipeline and its source, the virtual device's streaming thread, the calibration wizard,
# auto-tune, the recorder's hooks, the exercise with its report and history. It owns threads
# and does I/O, so it sits above ui/, whose panels do neither: ui/ draws a snapshot and returns
# edits, and this library makes the snapshot and applies the edits.
find_package(nlohmann_json 3 REQUIRED)
file(GLOB ARMTRACKER_VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(armtracker_viewer STATIC ${ARMTRACKER_VIEWER_SOURCES})
target_include_directories(armtracker_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(armtracker_viewer PUBLIC armtracker_ui armtracker_core
                      PRIVATE armtracker_exercise_report armtracker_history nlohmann_json::nlohmann_json)
target_compile_options(armtracker_viewer PRIVATE ${ARMTRACKER_WARNINGS})
