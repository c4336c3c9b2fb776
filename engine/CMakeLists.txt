# engine/ depends on tracker/, never the reverse. For now it holds the application: the one
# `armtracker` executable and its subcommands. The renderer, asset loading and UI panels of
# the engine issue join it here.
file(GLOB ARMTRACKER_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_executable(armtracker ${ARMTRACKER_APP_SOURCES})
target_link_libraries(armtracker PRIVATE armtracker_core)
target_compile_options(armtracker PRIVATE ${ARMTRACKER_WARNINGS})
