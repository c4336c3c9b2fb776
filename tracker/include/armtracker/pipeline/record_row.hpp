#pragma once
// What the recorder writes for one live sample (io/recorder.hpp): its raw readings as the
// worker received them and the state the tracker published for it. The viewer's and `track
// --device`'s recordings and the tests that replay them build their rows here, so a recording
// made live always has the columns a replay reads.
#include "armtracker/io/recorder.hpp"
#include "armtracker/pipeline/arm_state.hpp"
#include "armtracker/pipeline/sample_source.hpp"

namespace armtracker::pipeline {

io::RecordRow recordRow(const ArmState& state, const RawSample& sample);

}  // namespace armtracker::pipeline
