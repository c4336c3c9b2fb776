#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>

#include "armtracker/exercise/reach.hpp"
#include "armtracker/exercise/session.hpp"
#include "armtracker/pipeline/shared_exercise_session.hpp"

namespace ex = armtracker::exercise;
using armtracker::ArmGeometry;
using armtracker::ArmSide;

namespace {

constexpr double kDtS = 0.01;  // 100 Hz, the tracker's rate

// Wrist at rest, hanging straight down: no target (elevation ≥ 30°) is near it.
const Eigen::Vector3d kRest(0.0, 0.0, -0.55);

ex::ExerciseInput at(double t, const Eigen::Vector3d& wrist) {
  ex::ExerciseInput in;
  in.t_s = t;
  in.wrist_G_m = wrist;
  return in;
}

// A simulated patient: waits `wait_s` after each target appears, then holds the wrist at its
// centre (plus `offset`) until the exercise moves on; stops after `max_s`.
void play(ex::ReachExercise& reach, double wait_s, const Eigen::Vector3d& offset, double max_s) {
  for (int i = 0; i * kDtS <= max_s && !reach.finished(); ++i) {
    const double t = i * kDtS;
    const auto active = reach.activeTarget();
    // The first sample after the target appeared at or after wait_s (1e-9: the grid's rounding).
    const bool go = active && t - *reach.results()[*active].shown_t_s >= wait_s - 1e-9;
    reach.update(at(t, go ? reach.results()[*active].target.position_G_m + offset : kRest));
  }
}

}  // namespace

TEST_CASE("reach: targets lie in the reachable shell, outside the torso, reproducibly") {
  for (const ArmSide side : {ArmSide::kRight, ArmSide::kLeft}) {
    for (int level = 1; level <= 3; ++level) {
      ArmGeometry g;
      g.side = side;
      ex::ReachParams p = ex::reachParamsForLevel(level);
      p.seed = 42;
      p.target_count = 50;
      const auto targets = ex::placeReachTargets(p, g);
      REQUIRE(targets.size() == 50);
      for (const auto& t : targets) {
        const double d = t.position_G_m.norm();
        CHECK(d >= p.min_distance_fraction * 0.55 - 1e-12);
        CHECK(d <= p.max_distance_fraction * 0.55 + 1e-12);
        CHECK_FALSE(ex::insideTorso(t.position_G_m, side, p.body, p.target_radius_m + p.torso_clearance_m));
        // On the arm's own side or in front: the lateral coordinate times s is never deep medial.
        CHECK(ex::lateralSign(side) * t.position_G_m.x() > -0.55);
      }
      CHECK(ex::placeReachTargets(p, g)[7].position_G_m == targets[7].position_G_m);
      p.seed = 43;
      CHECK(ex::placeReachTargets(p, g)[7].position_G_m != targets[7].position_G_m);
    }
  }
  // Left targets mirror the right ones for the same seed (x → −x).
  ex::ReachParams p;
  ArmGeometry left;
  left.side = ArmSide::kLeft;
  const auto r = ex::placeReachTargets(p, ArmGeometry{});
  const auto l = ex::placeReachTargets(p, left);
  CHECK(l[3].position_G_m.x() == doctest::Approx(-r[3].position_G_m.x()));
  CHECK(l[3].position_G_m.y() == doctest::Approx(r[3].position_G_m.y()));
}

TEST_CASE("reach: a wrist that visits every target scores each with its reach time") {
  for (int level = 1; level <= 3; ++level) {
    CAPTURE(level);
    ex::ReachExercise reach(ex::reachParamsForLevel(level), ArmGeometry{});
    const double wait_s = 1.0;
    // 1 cm off centre: inside every level's radius (≥ 4 cm).
    play(reach, wait_s, Eigen::Vector3d(0.0, 0.01, 0.0), 200.0);
    const ex::ReachParams& p = reach.params();
    REQUIRE(reach.finished());
    CHECK(reach.touchedCount() == p.target_count);
    CHECK(reach.missedCount() == 0);
    int expected_score = 0;
    for (const auto& r : reach.results()) {
      REQUIRE(r.touched_t_s);
      // The wrist enters on the first sample at wait_s and the hold completes hold_s later
      // (both on the 10 ms grid; 1e-6 for the grid's rounding).
      CHECK(*r.reachTime_s() == doctest::Approx(wait_s).epsilon(1e-6));
      CHECK(*r.touched_t_s - *r.entered_t_s == doctest::Approx(p.hold_s).epsilon(1e-6));
      const int points = static_cast<int>(std::lround(50.0 + 50.0 * (1.0 - wait_s / p.time_limit_s)));
      CHECK(r.points == points);
      expected_score += points;
    }
    CHECK(reach.score() == expected_score);
  }
}

TEST_CASE("reach: a wrist that misses, or does not hold long enough, scores nothing") {
  ex::ReachParams p = ex::reachParamsForLevel(1);
  ex::ReachExercise still(p, ArmGeometry{});
  play(still, 1e9, Eigen::Vector3d::Zero(), 200.0);  // never goes
  REQUIRE(still.finished());
  CHECK(still.touchedCount() == 0);
  CHECK(still.missedCount() == p.target_count);
  CHECK(still.score() == 0);
  // Each target times out after exactly time_limit_s and the next appears then.
  for (std::size_t i = 0; i < still.results().size(); ++i) {
    CHECK(*still.results()[i].ended_t_s - *still.results()[i].shown_t_s == doctest::Approx(p.time_limit_s));
  }
  // Just outside the radius is a miss as well.
  ex::ReachExercise outside(p, ArmGeometry{});
  play(outside, 0.5, Eigen::Vector3d(0.0, 0.0, p.target_radius_m + 0.005), 200.0);
  CHECK(outside.touchedCount() == 0);
  // Entering for half the hold, leaving, and coming back: the reach time is the second entry's.
  ex::ReachExercise flicker(p, ArmGeometry{});
  const Eigen::Vector3d target = flicker.results()[0].target.position_G_m;
  double t = 0.0;
  for (; t < 1.0; t += kDtS) flicker.update(at(t, kRest));
  for (; t < 1.0 + 0.5 * p.hold_s; t += kDtS) flicker.update(at(t, target));
  for (; t < 2.0; t += kDtS) flicker.update(at(t, kRest));
  const double second_entry = t;
  for (; t < 3.0 && !flicker.results()[0].touched_t_s; t += kDtS) flicker.update(at(t, target));
  REQUIRE(flicker.results()[0].touched_t_s);
  CHECK(*flicker.results()[0].reachTime_s() == doctest::Approx(second_entry).epsilon(1e-9));
}

TEST_CASE("reach: bad params name the field") {
  ex::ReachParams p;
  p.target_radius_m = 0.0;
  try {
    ex::placeReachTargets(p, ArmGeometry{});
    FAIL("expected std::invalid_argument");
  } catch (const std::invalid_argument& e) {
    CHECK(std::string(e.what()).find("target_radius_m") != std::string::npos);
  }
  CHECK_THROWS_AS(ex::reachParamsForLevel(4), std::invalid_argument);
  // A workspace entirely inside the torso cannot be filled.
  ex::ReachParams inside;
  inside.min_plane_deg = inside.max_plane_deg = 180.0;  // straight medial
  inside.min_elevation_deg = inside.max_elevation_deg = 90.0;
  inside.min_distance_fraction = inside.max_distance_fraction = 0.35;
  CHECK_THROWS_AS(ex::placeReachTargets(inside, ArmGeometry{}), std::runtime_error);
}

TEST_CASE("reach session: repetitions are touched targets, the overlay shows the active target") {
  ex::ExerciseConfig c;
  c.kind = ex::ExerciseKind::kReach;
  ex::ExerciseSession s(c);
  ex::ReachExercise mirror(ex::reachParamsForLevel(1), ArmGeometry{});  // same seed → same targets
  const Eigen::Vector3d first = mirror.results()[0].target.position_G_m;
  s.update(at(0.0, kRest));
  auto overlay = s.overlay();
  REQUIRE(overlay.markers.size() == 1);
  CHECK(overlay.markers[0].position_G_m == first);
  for (double t = 0.01; t < 1.0; t += kDtS) s.update(at(t, first));
  CHECK(s.summary().repetitions == 1);
  CHECK(s.samples().back().repetitions == 1);
  overlay = s.overlay();
  REQUIRE(overlay.markers.size() == 2);  // the touched one (smaller) and the next
  CHECK(overlay.markers[0].radius_m < overlay.markers[1].radius_m);
  CHECK(overlay.markers[1].position_G_m == mirror.results()[1].target.position_G_m);
}

TEST_CASE("session: only tracking pipeline states count, the T-pose window and a lost link do not") {
  ex::ExerciseConfig c;
  c.kind = ex::ExerciseKind::kRangeOfMotion;
  armtracker::pipeline::SharedExerciseSession shared(c);
  armtracker::pipeline::ArmState state;
  state.wrist_G_m = kRest;
  for (const auto status : {armtracker::pipeline::TrackingStatus::kNoData, armtracker::pipeline::TrackingStatus::kInitialising,
                            armtracker::pipeline::TrackingStatus::kLinkLost, armtracker::pipeline::TrackingStatus::kFailed}) {
    state.status = status;
    shared.update(state);
  }
  CHECK(shared.snapshot().samples().empty());
  state.status = armtracker::pipeline::TrackingStatus::kTracking;
  state.t_s = 4.0;
  shared.update(state);
  const ex::ExerciseSession s = shared.snapshot();
  REQUIRE(s.samples().size() == 1);
  CHECK(s.samples()[0].t_s == 4.0);
  // Identity q_G_from_upperarm is the T-pose: 90° of abduction.
  CHECK(s.samples()[0].abduction_adduction_deg == doctest::Approx(90.0));
  const auto gauges = s.gauges();
  REQUIRE(gauges.size() == 5);
  CHECK(std::string(gauges[2].name) == "shoulder abduction");
  CHECK(gauges[2].current_deg == doctest::Approx(90.0));
  CHECK(gauges[2].session_max_deg == doctest::Approx(90.0));
  CHECK(gauges[2].normal_deg == 180.0);
  CHECK(gauges[0].current_deg == 0.0);
  CHECK_FALSE(gauges[3].normal_deg.has_value());
  CHECK_THROWS_AS(ex::parseExerciseKind("jump"), std::invalid_argument);
  c.level = 0;
  CHECK_THROWS_AS(ex::ExerciseSession{c}, std::invalid_argument);
}
