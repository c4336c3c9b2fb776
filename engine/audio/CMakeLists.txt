# audio: the patient's view's confirmation sound (a short chime when a target is reached),
# played through ALSA (Debian's libasound2) on a thread of its own; silent where the machine
# has no audio device.
find_package(ALSA REQUIRED)
find_package(Threads REQUIRED)
file(GLOB ARMTRACKER_AUDIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(armtracker_audio STATIC ${ARMTRACKER_AUDIO_SOURCES})
target_include_directories(armtracker_audio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(armtracker_audio PRIVATE ALSA::ALSA Threads::Threads)
target_compile_options(armtracker_audio PRIVATE ${ARMTRACKER_WARNINGS})
