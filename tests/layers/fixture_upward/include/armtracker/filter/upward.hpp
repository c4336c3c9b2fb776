#pragma once
// A fixture for the layer check (tests/layers/check_layers.cmake), never compiled: a filter
// header that includes the tracking layer above it, which the check must refuse.
#include "armtracker/tracking/arm_tracker.hpp"
