# exercise_report: the session report of an exercise (tracker/exercise): report.html,
# report.pdf and plot.png, all drawn by one chart module onto cairo surfaces (SVG, PDF, image),
# summary.json (nlohmann_json) and samples.csv, so that `armtracker exercise` writes it without
# a window or a GL context.
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-svg cairo-pdf cairo-png)
file(GLOB ARMTRACKER_EXERCISE_REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(armtracker_exercise_report STATIC ${ARMTRACKER_EXERCISE_REPORT_SOURCES})
target_include_directories(armtracker_exercise_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(armtracker_exercise_report PUBLIC armtracker_core PRIVATE nlohmann_json::nlohmann_json PkgConfig::CAIRO)
target_compile_options(armtracker_exercise_report PRIVATE ${ARMTRACKER_WARNINGS})
