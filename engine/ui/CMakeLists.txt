# ui: Dear ImGui panels (calibration wizard, noise tuning, device, recording), the ImGui layer
# for the window and the headless EGL path, and the JSON profiles and presets. Panels read a
# snapshot and return requested changes (docs/conventions.md, "Panels and the frame loop"); the
# logic behind them lives in tracker/, and what makes the snapshot and applies the changes (the
# viewer's session, with its threads and I/O) in engine/viewer.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(nlohmann_json 3 REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
file(GLOB_RECURSE ARMTRACKER_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(armtracker_ui STATIC ${ARMTRACKER_UI_SOURCES})
target_include_directories(armtracker_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# libimgui.a holds the glfw and opengl3 backends and needs stb (docs/toolchain.md, "Dear ImGui");
# a static archive resolves only against what follows it, so glfw, GL and stb come after it.
target_link_libraries(armtracker_ui PUBLIC armtracker_gfx armtracker_core nlohmann_json::nlohmann_json PkgConfig::IMGUI glfw
                      OpenGL::OpenGL PkgConfig::STB)
target_compile_options(armtracker_ui PRIVATE ${ARMTRACKER_WARNINGS})
# The panels' text (imgui_layer.hpp): DejaVu Sans from fonts-dejavu-core. Without it the build
# still works and the viewer says, at run time, that it uses ImGui's built-in font.
find_file(ARMTRACKER_UI_FONT DejaVuSans.ttf PATHS /usr/share/fonts/truetype/dejavu NO_DEFAULT_PATH)
if(ARMTRACKER_UI_FONT)
  target_compile_definitions(armtracker_ui PRIVATE ARMTRACKER_UI_FONT="${ARMTRACKER_UI_FONT}")
else()
  message(STATUS "ui: DejaVuSans.ttf not found (apt-get install fonts-dejavu-core): the panels use ImGui's built-in font")
endif()
