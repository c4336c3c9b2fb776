// Render speed, headless (EGL), 1280x720 with 4x MSAA: the default scene (the shipped human,
// PBR, shadow pass, floor grid, trails, gizmo) against a bare unlit draw of the same skinned
// mesh into the same target, in the same process, the two interleaved frame by frame; the
// default scene again with the camera orbiting every frame (the renderer's cached floor
// background redrawn each time); then the age of the newest tracker sample when the frame
// that shows it is complete, with the simulator streaming through the real pipeline. A plain
// harness: it prints figures, it asserts nothing.
//
//   build/tests/bench_render [--frames N] [--model FILE] [--samples N]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <string>
#include <thread>
#include <vector>

#include "armtracker/gfx/headless_context.hpp"
#include "armtracker/gfx/render_target.hpp"
#include "armtracker/gfx/renderer.hpp"
#include "armtracker/pipeline/pipeline.hpp"
#include "armtracker/view/arm_view.hpp"

using namespace armtracker;
using Clock = std::chrono::steady_clock;

namespace {

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5)];
}

// A moving pose so the skinning and shadows do real work each frame.
view::ArmPoseSample poseAt(int frame) {
  const double t = frame / 60.0;
  view::ArmPoseSample s;
  s.t_s = t;
  s.q_G_from_upperarm = Eigen::AngleAxisd(0.8 * std::sin(t), Eigen::Vector3d::UnitY()) *
                        Eigen::AngleAxisd(0.6 * std::sin(0.7 * t), Eigen::Vector3d::UnitZ());
  s.elbow_rad = 0.9 + 0.8 * std::sin(1.3 * t);
  return s;
}

// CPU time of the whole process (every llvmpipe thread), ms: on a shared machine it moves far
// less than wall time, so it is the fairer figure for comparing two ways of drawing.
double processCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

struct FrameTimes {
  std::vector<double> wall_ms, cpu_ms;
};

// One frame of `mode`, to completion (glFinish): wall and whole-process CPU time.
void timeFrame(gfx::Renderer& renderer, const gfx::FrameScene& scene, gfx::RenderTarget& target, gfx::ShadingMode mode,
               FrameTimes& times) {
  const double cpu_start_ms = processCpuMs();
  const auto start = Clock::now();
  renderer.draw(scene, target, mode);
  renderer.resolve(target);
  glFinish();
  times.wall_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  times.cpu_ms.push_back(processCpuMs() - cpu_start_ms);
}

// The two modes interleaved frame by frame on the same poses, so that whatever else the
// machine does in the meantime weighs on both alike; the ratio is the median of the
// per-frame ratios. Each mode has its own renderer and target, as two views would: a
// renderer keeps state per frame (the cached background, what it last resolved).
struct Comparison {
  FrameTimes full, bare;
  std::vector<double> wall_ratio, cpu_ratio;
};

struct View {
  explicit View(int samples) : target(1280, 720, samples) {}
  gfx::Renderer renderer;
  gfx::RenderTarget target;
};

Comparison compareModes(View& full, View& bare, const view::ArmView& arm_view, int frames, bool orbit) {
  auto camera = arm_view.defaultCamera();
  std::vector<view::ArmPoseSample> history;
  Comparison c;
  FrameTimes warm_up;
  for (int f = -5; f < frames; ++f) {  // 5 warm-up frames
    history.push_back(poseAt(f + 5));
    if (history.size() > 240) history.erase(history.begin());
    if (orbit) camera.orbit(0.01f, 0.0f);
    const gfx::FrameScene scene = arm_view.scene(history.back(), history, camera);
    timeFrame(full.renderer, scene, full.target, gfx::ShadingMode::kFull, f < 0 ? warm_up : c.full);
    timeFrame(bare.renderer, scene, bare.target, gfx::ShadingMode::kUnlitBaseline, f < 0 ? warm_up : c.bare);
    if (f >= 0) {
      c.wall_ratio.push_back(c.full.wall_ms.back() / c.bare.wall_ms.back());
      c.cpu_ratio.push_back(c.full.cpu_ms.back() / c.bare.cpu_ms.back());
    }
  }
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 60;
  int samples = 4;
  std::string model = view::defaultModelPath().string();
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--frames")) frames = std::max(1, std::atoi(argv[i + 1]));
    if (!std::strcmp(argv[i], "--model")) model = argv[i + 1];
    if (!std::strcmp(argv[i], "--samples")) samples = std::max(1, std::atoi(argv[i + 1]));
  }
  gfx::HeadlessContext context;
  View full(samples), bare(samples);
  gfx::Renderer& renderer = full.renderer;
  gfx::RenderTarget& target = full.target;
  const view::ArmView arm_view(model, ArmGeometry{});
  std::printf("bench_render: %s; %s\nmodel %s: %zu triangles; 1280x720, 4x MSAA, %d frames each\n", context.platform().c_str(),
              context.renderer().c_str(), model.c_str(), arm_view.triangleCount(), frames);

  const Comparison c = compareModes(full, bare, arm_view, frames, false);
  const Comparison orbiting = compareModes(full, bare, arm_view, frames, true);
  const double full_ms = percentile(c.full.wall_ms, 0.5), bare_ms = percentile(c.bare.wall_ms, 0.5);
  std::printf("%-44s %9s %9s %8s %12s\n", "", "median ms", "p99 ms", "fps", "CPU ms/frame");
  std::printf("%-44s %9.2f %9.2f %8.1f %12.2f\n", "default scene (PBR, shadows, floor, trails)", full_ms,
              percentile(c.full.wall_ms, 0.99), 1000.0 / full_ms, percentile(c.full.cpu_ms, 0.5));
  const double orbit_ms = percentile(orbiting.full.wall_ms, 0.5);
  std::printf("%-44s %9.2f %9.2f %8.1f %12.2f\n", "  ... camera orbiting (background redrawn)", orbit_ms,
              percentile(orbiting.full.wall_ms, 0.99), 1000.0 / orbit_ms, percentile(orbiting.full.cpu_ms, 0.5));
  std::printf("%-44s %9.2f %9.2f %8.1f %12.2f\n", "baseline: bare unlit draw of the same mesh", bare_ms,
              percentile(c.bare.wall_ms, 0.99), 1000.0 / bare_ms, percentile(c.bare.cpu_ms, 0.5));
  std::printf("ratio default / baseline, median of per-frame pairs: %.2f wall, %.2f CPU (aim <= 2)\n",
              percentile(c.wall_ratio, 0.5), percentile(c.cpu_ratio, 0.5));

  // Sample age: the simulator streams at 100 Hz through the pipeline while frames render.
  pipeline::PipelineParams params;
  pipeline::SimulatorSourceParams sim;
  sim.motion.duration_s = 20.0;
  pipeline::Pipeline pipeline(params, [sim] { return std::make_unique<pipeline::SimulatorSource>(sim); });
  pipeline.start();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  std::vector<double> ages_ms, done_ages_ms, frame_ms;
  std::vector<pipeline::ArmState> history_states;
  const auto camera = arm_view.defaultCamera();
  const auto run_start = Clock::now();
  while (Clock::now() - run_start < std::chrono::seconds(4)) {
    const auto start = Clock::now();
    const pipeline::ArmState state = pipeline.latest();
    pipeline.historySeconds(history_states, 4.0);
    std::vector<view::ArmPoseSample> history;
    for (const auto& h : history_states) history.push_back({h.t_s, h.q_G_from_upperarm, h.elbow_rad});
    renderer.draw(arm_view.scene({state.t_s, state.q_G_from_upperarm, state.elbow_rad}, history, camera), target);
    renderer.resolve(target);
    glFlush();  // submitted
    const auto submitted = Clock::now();
    glFinish();
    const auto done = Clock::now();
    frame_ms.push_back(std::chrono::duration<double, std::milli>(done - start).count());
    if (state.sample_counter > 0) {
      ages_ms.push_back(std::chrono::duration<double, std::milli>(submitted - state.arrival_time).count());
      done_ages_ms.push_back(std::chrono::duration<double, std::milli>(done - state.arrival_time).count());
    }
  }
  pipeline.stop();
  const double period_ms = percentile(frame_ms, 0.5);
  std::printf("live: %zu frames with the pipeline running, frame period %.1f ms (median)\n"
              "  newest sample's age when its frame is submitted: p50 %.1f ms, p99 %.1f ms (aim: < one frame period)\n"
              "  ... and when the frame is complete (glFinish):   p50 %.1f ms, p99 %.1f ms\n",
              frame_ms.size(), period_ms, percentile(ages_ms, 0.5), percentile(ages_ms, 0.99), percentile(done_ages_ms, 0.5),
              percentile(done_ages_ms, 0.99));
  return 0;
}
