# tracker/'s layers (docs/conventions.md, "Layers"): each folder of tracker/include/armtracker
# and tracker/src includes only folders of a lower layer, so the tracker reads bottom-up and has
# no cycle. Run by ctest:
#   cmake -DTRACKER_DIR=<tracker/> -P check_layers.cmake
# Fails naming every file and include that goes the wrong way, and any folder in no layer.

# Lowest first; folders on one line are one layer and do not include one another.
set(ARMTRACKER_LAYERS
  "math sensors kinematics"  # numbers, sensor samples, the arm's geometry (eqs. 5–8)
  "filter"                   # orientation filters (eqs. 1–4 and the robust UKF)
  "calibration"              # T-pose, potentiometer, gyro, magnetometer, lever arm
  "tracking"                 # ArmTracker: the one tracking path; ArmRecording, ArmTrack
  "exercise"                 # exercises scored on the tracked arm
  "device"                   # the UM7, the Wixel link, the virtual device's pty
  "sim"                      # the simulator (arm, sensors, patient), streamed to a virtual device
  "io"                       # files and formats of all the above
  "pipeline"                 # threads, sources, published states
  "stream export tuning eval")  # what is built on the pipeline and the tracker

if(NOT TRACKER_DIR)
  message(FATAL_ERROR "check_layers.cmake: give -DTRACKER_DIR=<the tracker folder>")
endif()

set(rank 0)
foreach(layer ${ARMTRACKER_LAYERS})
  string(REPLACE " " ";" folders "${layer}")
  foreach(folder ${folders})
    set(rank_${folder} ${rank})
  endforeach()
  math(EXPR rank "${rank} + 1")
endforeach()

set(problems "")
file(GLOB folders_in_include LIST_DIRECTORIES true RELATIVE ${TRACKER_DIR}/include/armtracker ${TRACKER_DIR}/include/armtracker/*)
file(GLOB folders_in_src LIST_DIRECTORIES true RELATIVE ${TRACKER_DIR}/src ${TRACKER_DIR}/src/*)
foreach(folder ${folders_in_include} ${folders_in_src})
  if((IS_DIRECTORY ${TRACKER_DIR}/include/armtracker/${folder} OR IS_DIRECTORY ${TRACKER_DIR}/src/${folder})
     AND NOT DEFINED rank_${folder})
    list(APPEND problems "folder '${folder}' is in no layer (add it to ARMTRACKER_LAYERS and docs/conventions.md)")
  endif()
endforeach()

file(GLOB_RECURSE sources ${TRACKER_DIR}/include/armtracker/*/*.hpp ${TRACKER_DIR}/src/*/*.cpp ${TRACKER_DIR}/src/*/*.hpp)
set(checked 0)
foreach(source ${sources})
  file(RELATIVE_PATH relative ${TRACKER_DIR} ${source})
  string(REGEX REPLACE "^(include/armtracker|src)/([a-z_]+)/.*" "\\2" folder "${relative}")
  if(NOT DEFINED rank_${folder})
    continue()  # reported above
  endif()
  file(STRINGS ${source} includes REGEX "^#include \"armtracker/[a-z_]+/")
  foreach(line ${includes})
    string(REGEX REPLACE "^#include \"armtracker/([a-z_]+)/.*" "\\1" target "${line}")
    if(target STREQUAL folder)
      continue()
    endif()
    if(NOT DEFINED rank_${target})
      list(APPEND problems "${relative}: ${line}: '${target}' is in no layer")
    elseif(NOT rank_${target} LESS rank_${folder})
      list(APPEND problems "${relative}: ${line}: ${folder} (layer ${rank_${folder}}) may include only lower layers, and ${target} is layer ${rank_${target}}")
    endif()
    math(EXPR checked "${checked} + 1")
  endforeach()
endforeach()

if(problems)
  list(LENGTH problems count)
  string(REPLACE ";" "\n  " text "${problems}")
  message(FATAL_ERROR "tracker/ layers: ${count} include(s) against the layers:\n  ${text}")
endif()
message(STATUS "tracker/ layers: ${checked} includes across folders, all downward")
