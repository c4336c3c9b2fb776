# The confirmation chime: its samples (pitch, level, edges) and the player, which is silent and
# says why where the machine has no audio device.
if(NOT TARGET armtracker_audio)
  return()
endif()
file(GLOB ARMTRACKER_AUDIO_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(audio_tests ${ARMTRACKER_AUDIO_TESTS})
target_link_libraries(audio_tests PRIVATE armtracker_audio doctest::doctest)
target_compile_options(audio_tests PRIVATE ${ARMTRACKER_WARNINGS})
doctest_discover_tests(audio_tests)
