# The viewer's real window driven as a person drives it (real_window.hpp): an Xvfb server per
# test, real mouse and keys through xdotool, the screen through ImageMagick, and the window's
# test probe (engine/ui ui_probe.hpp) to find widgets by their labels and read what the panels
# showed. Each panel flow is tested start to end here.
if(NOT TARGET armtracker)
  return()
endif()
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
file(GLOB ARMTRACKER_WINDOW_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(window_tests ${ARMTRACKER_WINDOW_TESTS})
target_link_libraries(window_tests PRIVATE armtracker_core nlohmann_json::nlohmann_json PkgConfig::STB doctest::doctest)
target_include_directories(window_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_compile_options(window_tests PRIVATE ${ARMTRACKER_WARNINGS})
target_compile_definitions(window_tests PRIVATE ARMTRACKER_EXE="$<TARGET_FILE:armtracker>")
add_dependencies(window_tests armtracker)
# A window under llvmpipe takes both cores: one at a time, and not beside the CLI's windows.
doctest_discover_tests(window_tests PROPERTIES RESOURCE_LOCK xvfb)
