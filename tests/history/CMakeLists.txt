# The history database (engine/history): schema creation and the migration from version 1, a
# reader and a killed writer in other processes, the progress page, and `armtracker exercise
# --patient` / `armtracker history` end to end. The tests build old and foreign files with
# SQLite's C API directly, so they link it too.
find_package(SQLite3 REQUIRED)
file(GLOB ARMTRACKER_HISTORY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(history_tests ${ARMTRACKER_HISTORY_TESTS})
target_link_libraries(history_tests PRIVATE armtracker_history SQLite::SQLite3 doctest::doctest)
target_include_directories(history_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_options(history_tests PRIVATE ${ARMTRACKER_WARNINGS})
target_compile_definitions(history_tests PRIVATE ARMTRACKER_EXE="$<TARGET_FILE:armtracker>")
add_dependencies(history_tests armtracker)
doctest_discover_tests(history_tests)
