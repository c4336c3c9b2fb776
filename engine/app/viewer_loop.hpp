#pragma once
// The viewer's two loops over one frame (viewer_frame.hpp; docs/conventions.md, "Panels and
// the frame loop"): input → the frame (newest tracker state → pose → scene → UI) → present,
// then the panels' edits are applied (between frames). The window's loop takes the mouse and
// keys and swaps; the headless one has no input and captures frames onto a contact sheet. The
// pipeline's worker produces states on its own thread; a frame only reads the newest one, the
// history ring and the diagnostics ring.
#include <memory>
#include <string>

#include "armtracker/pipeline/pipeline.hpp"
#include "armtracker/viewer/viewer_session.hpp"
#include "view_options.hpp"

namespace armtracker::cli {

struct ViewerRun {
  double seconds = 0.0;         // stop after this long (wall clock); 0 = until closed / the source ends
  int sheet_frames = 12;        // headless: frames on the contact sheet
  std::string sheet_file = "armtracker-view.png";
  bool panels = true;           // draw the ImGui panels (window: P toggles them)
};
// The exercise (ViewerSession: the Exercise tab or view --exercise) is drawn by the frame in
// both loops alike: its targets, guide and path in the scene, the patient's view (ui/patient_view.hpp)
// over the 3-D view; a newly started session hides the panels (P shows them again).

// Frame timing measured over a run (printed at the end, and what the benchmark reports).
struct FrameStats {
  std::size_t frames = 0;
  double frame_ms_mean = 0.0, frame_ms_p99 = 0.0;
  // Age of the newest sample (since its arrival) when the frame showing it is submitted, ms.
  double sample_age_ms_p50 = 0.0, sample_age_ms_p99 = 0.0;
};

// The session must be connected; it may be reconnected by the panels during the run.
FrameStats runViewerWindow(viewer::ViewerSession& session, const ArmTrackingParams& params, const ViewOptions& options,
                           const ViewerRun& run);
FrameStats runViewerHeadless(viewer::ViewerSession& session, const ArmTrackingParams& params, const ViewOptions& options,
                             const ViewerRun& run);
void printFrameStats(const FrameStats& stats, const pipeline::PipelineStats& pipeline_stats);

}  // namespace armtracker::cli
