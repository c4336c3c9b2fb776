# The tracker core: Eigen + the standard library only. It sees no engine include path and
# builds and tests on its own (STYLE.md §1).
file(GLOB_RECURSE ARMTRACKER_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(armtracker_core STATIC ${ARMTRACKER_CORE_SOURCES})
target_include_directories(armtracker_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(armtracker_core PUBLIC Eigen3::Eigen)
target_compile_options(armtracker_core PRIVATE ${ARMTRACKER_WARNINGS})
