# history: the patients' exercise sessions in an SQLite database (Debian's libsqlite3, its C
# API behind a small RAII wrapper) and the progress page drawn from them (progress.html). It is
# file I/O at the edge, so it lives in engine/ beside exercise_report and keeps SQLite out of
# armtracker_core (docs/conventions.md, "Layers"); the viewer links it to list past sessions.
find_package(SQLite3 REQUIRED)
file(GLOB ARMTRACKER_HISTORY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(armtracker_history STATIC ${ARMTRACKER_HISTORY_SOURCES})
target_include_directories(armtracker_history PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(armtracker_history PUBLIC armtracker_core SQLite::SQLite3)
target_compile_options(armtracker_history PRIVATE ${ARMTRACKER_WARNINGS})
