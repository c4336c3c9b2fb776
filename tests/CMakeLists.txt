find_package(doctest REQUIRED)
include(doctest)

# ctest runs each doctest case by name (doctest_discover_tests), and CMake splits a name at a
# ';' into two that match no case: such a test would "pass" without running. Refused here.
file(GLOB_RECURSE ARMTRACKER_ALL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${ARMTRACKER_ALL_TEST_SOURCES})
  file(STRINGS ${source} split_names REGEX "TEST_CASE\\(\"[^\"]*;")
  if(split_names)
    message(FATAL_ERROR "${source}: a test case name holds a ';', which ctest would split (use ','): ${split_names}")
  endif()
endforeach()

# Data that lives outside the repository (never copied in): tests that need it skip with a
# message when it is absent, so the suite passes on a bare clone.
get_filename_component(ARMTRACKER_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" ABSOLUTE)

# tracker/'s folders include one another in one direction (docs/conventions.md, "Layers"); the
# second test shows the check refuses an upward include (a fixture filter header that includes
# tracking), by the message it must give.
add_test(NAME "layers: every include in tracker/ goes to a lower layer"
         COMMAND ${CMAKE_COMMAND} -DTRACKER_DIR=${CMAKE_SOURCE_DIR}/tracker -P ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.cmake)
add_test(NAME "layers: the check refuses a filter header that includes the tracking layer"
         COMMAND ${CMAKE_COMMAND} -DTRACKER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/layers/fixture_upward
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.cmake)
set_tests_properties("layers: the check refuses a filter header that includes the tracking layer" PROPERTIES
  PASS_REGULAR_EXPRESSION "upward.hpp: #include \"armtracker/tracking/arm_tracker.hpp\": filter \\(layer 1\\) may include only lower layers, and tracking is layer 3")

file(GLOB_RECURSE ARMTRACKER_TRACKER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tracker/*.cpp)
add_executable(tracker_tests ${ARMTRACKER_TRACKER_TESTS})
target_link_libraries(tracker_tests PRIVATE armtracker_core doctest::doctest)
target_include_directories(tracker_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(tracker_tests PRIVATE ${ARMTRACKER_WARNINGS})
target_compile_definitions(tracker_tests PRIVATE
  ARMTRACKER_SHARED_DIR="${ARMTRACKER_SHARED_DIR}"
  ARMTRACKER_BINARY_DIR="${CMAKE_BINARY_DIR}")
doctest_discover_tests(tracker_tests)

# End-to-end tests of the command line (exit codes, messages, files written).
file(GLOB ARMTRACKER_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
if(ARMTRACKER_CLI_TESTS)
  add_executable(cli_tests ${ARMTRACKER_CLI_TESTS})
  target_link_libraries(cli_tests PRIVATE armtracker_core doctest::doctest)
  target_include_directories(cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(cli_tests PRIVATE ${ARMTRACKER_WARNINGS})
  target_compile_definitions(cli_tests PRIVATE
    ARMTRACKER_EXE="$<TARGET_FILE:armtracker>"
    ARMTRACKER_SHARED_DIR="${ARMTRACKER_SHARED_DIR}")
  add_dependencies(cli_tests armtracker)
  # One Xvfb at a time: parallel xvfb-run -a can race for a display number (docs/toolchain.md,
  # "Windows under Xvfb").
  doctest_discover_tests(cli_tests PROPERTIES RESOURCE_LOCK xvfb)
endif()

# Benchmarks are plain harnesses that print ns/op and ratios to a baseline run in the same
# process; they are built with the suite but never run as tests.
if(ARMTRACKER_BUILD_BENCHMARKS)
  add_executable(bench_filters bench/bench_filters.cpp)
  target_link_libraries(bench_filters PRIVATE armtracker_core)
  target_compile_options(bench_filters PRIVATE ${ARMTRACKER_WARNINGS})
  add_executable(bench_link bench/bench_link.cpp)
  target_link_libraries(bench_link PRIVATE armtracker_core)
  target_compile_options(bench_link PRIVATE ${ARMTRACKER_WARNINGS})
  if(TARGET armtracker_view)
    add_executable(bench_render bench/bench_render.cpp)
    target_link_libraries(bench_render PRIVATE armtracker_view)
    target_compile_options(bench_render PRIVATE ${ARMTRACKER_WARNINGS})
  endif()
endif()

# Every other area's tests live in their own directory with their own CMakeLists.txt
# (tests/<area>/: device, engine, assets, ...): each is added here.
file(GLOB ARMTRACKER_TEST_AREAS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area ${ARMTRACKER_TEST_AREAS})
  if(IS_DIRECTORY ${area} AND EXISTS ${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
