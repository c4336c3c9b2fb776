# engine/ depends on tracker/, never the reverse (docs/conventions.md, "Layers"). Its parts,
# each a library `armtracker_<part>` in its own directory:
#   model/      the parametric human generator (CPU mesh + skeleton -> .glb), no GL
#   assets/     glTF loading and writing (CPU skeleton and mesh), skinning reference, retargeting
#   animation/  keyframed rotations added to a .glb (the glTF export of a recording)
#   gfx/        OpenGL 3.3 core: contexts (EGL headless, GLFW window), shaders, the renderer
#   view/       the tracked arm as a scene: posed model, trails, gizmo, camera framing
#   ui/         Dear ImGui panels (calibration, tuning, device, recording, exercise), profiles, presets
#   viewer/     the viewer's session: the pipeline and its source, the panels' edits applied
#   exercise_report/  rehabilitation exercise reports (HTML, PDF, JSON, CSV, PNG; cairo)
#   history/    the patients' exercise sessions in SQLite, and progress.html drawn from them
#   audio/      the patient's view's confirmation chime (ALSA; silent without a device)
#   app/        the one `armtracker` executable and its subcommands (the viewer's frame and
#               loops included); no GL or GLFW calls: those stay in gfx/ (and ui/'s ImGui layer)
file(GLOB ARMTRACKER_ENGINE_PARTS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
set(ARMTRACKER_ENGINE_LIBS "")
foreach(dir ${ARMTRACKER_ENGINE_PARTS})
  get_filename_component(part ${dir} NAME)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt AND NOT part STREQUAL "app")
    add_subdirectory(${part})
    list(APPEND ARMTRACKER_ENGINE_LIBS armtracker_${part})
  endif()
endforeach()

# The command line is parsed by CLI11 (Debian's libcli11-dev, header-only): each subcommand
# declares its options and CLI11 makes the --help from them.
find_package(CLI11 2.1 CONFIG REQUIRED)
file(GLOB ARMTRACKER_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
# app/ includes no GL, GLFW or EGL header and makes no GL call (docs/conventions.md, "Layers"):
# gfx/ links them publicly, so only this check, at configure time, can refuse one.
file(GLOB ARMTRACKER_APP_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/app/*.hpp)
foreach(source ${ARMTRACKER_APP_FILES})
  file(STRINGS ${source} gl_lines
       REGEX "#include [<\"](GL/|GLFW/|EGL/|armtracker/gfx/gl\\.hpp)|(^|[^A-Za-z0-9_])(gl[A-Z][a-z][A-Za-z0-9]*\\(|GLFW_[A-Z]|GL_[A-Z])")
  if(gl_lines)
    message(FATAL_ERROR "${source}: GL or GLFW in app/ (it belongs in gfx/): ${gl_lines}")
  endif()
endforeach()
add_executable(armtracker ${ARMTRACKER_APP_SOURCES})
target_link_libraries(armtracker PRIVATE armtracker_core ${ARMTRACKER_ENGINE_LIBS} CLI11::CLI11)
target_compile_options(armtracker PRIVATE ${ARMTRACKER_WARNINGS})
