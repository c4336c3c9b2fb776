// Profiles and presets as JSON: round trips, the config directory, and malformed files whose
// every error names the field.
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "armtracker/ui/config_store.hpp"
#include "armtracker/ui/filter_knobs.hpp"

namespace armtracker {

namespace {

calibration::CalibrationProfile fullProfile() {
  calibration::CalibrationProfile p;
  p.user = "alice_01";
  p.geometry = calibration::segmentsFromHeight(1.68, ArmSide::kLeft);
  p.height_m = 1.68;
  p.potentiometer = calibration::PotentiometerCalibration{301.5, -1.0 / 390.0};
  p.gyro_bias_sensor_rad_s = Eigen::Vector3d(0.01, -0.002, 0.0003);
  calibration::MagCalibration m;
  m.hard_iron_ut = Eigen::Vector3d(12.5, -3.25, 0.125);
  m.soft_iron_correction << 1.02, 0.01, -0.003, 0.01, 0.98, 0.002, -0.003, 0.002, 1.0;
  m.field_norm_ut = 48.25;
  p.magnetometer = m;
  calibration::CalibrationProfile::TPose t;
  t.elbow_angle0_rad = 0.0873;
  t.accel_g_mps2 = Eigen::Vector3d(0.1, -0.2, 9.79);
  t.mag_g_ut = Eigen::Vector3d(20.0, 5.0, -40.0);
  p.tpose = t;
  return p;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE_MESSAGE(at != std::string::npos, "fixture text lacks " << from);
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("profile JSON round trip keeps every field") {
  const auto p = fullProfile();
  const auto q = ui::profileFromJsonText(ui::profileToJsonText(p), "alice.json");
  CHECK(q.user == p.user);
  CHECK(q.geometry.side == ArmSide::kLeft);
  CHECK(q.geometry.upper_arm_length_m == p.geometry.upper_arm_length_m);
  CHECK(q.geometry.forearm_length_m == p.geometry.forearm_length_m);
  CHECK(*q.height_m == 1.68);
  CHECK(q.potentiometer->offset_counts == p.potentiometer->offset_counts);
  CHECK(q.potentiometer->rad_per_count == p.potentiometer->rad_per_count);
  CHECK(*q.gyro_bias_sensor_rad_s == *p.gyro_bias_sensor_rad_s);
  CHECK(q.magnetometer->hard_iron_ut == p.magnetometer->hard_iron_ut);
  CHECK(q.magnetometer->soft_iron_correction == p.magnetometer->soft_iron_correction);
  CHECK(q.magnetometer->field_norm_ut == p.magnetometer->field_norm_ut);
  // θ0 is stored in degrees (docs/conventions.md, "Names, units and frames": degrees live in
  // files): the round trip is exact to the double rounding of ×180/π and back.
  CHECK(q.tpose->elbow_angle0_rad == doctest::Approx(p.tpose->elbow_angle0_rad).epsilon(1e-14));
  CHECK(q.tpose->accel_g_mps2 == p.tpose->accel_g_mps2);
  CHECK(q.tpose->mag_g_ut == p.tpose->mag_g_ut);
  // An uncalibrated profile has no optional parts after the trip either.
  const auto bare = ui::profileFromJsonText(ui::profileToJsonText(calibration::CalibrationProfile{}), "bare.json");
  CHECK_FALSE(bare.potentiometer.has_value());
  CHECK_FALSE(bare.magnetometer.has_value());
  CHECK_FALSE(bare.tpose.has_value());
}

TEST_CASE("malformed profiles: each error names the file and the field") {
  const std::string good = ui::profileToJsonText(fullProfile());
  struct Case {
    std::string text;
    std::string expected;
  };
  const Case cases[] = {
      {"{ not json", "p.json: not valid JSON"},
      {"[1, 2]", "expected a JSON object"},
      {replaced(good, "\"armtracker-profile\"", "\"other\""), "field 'format'"},
      {replaced(good, "\"version\": 1", "\"version\": 2"), "field 'version': value 2.0, expected 1"},
      {replaced(good, "\"left\"", "\"middle\""), "field 'arm': value \"middle\""},
      {replaced(good, "\"upper_arm_length_m\": ", "\"upper_arm_length_m\": -"), "field 'upper_arm_length_m'"},
      {replaced(good, "\"forearm_length_m\"", "\"forearm_len\""), "field 'forearm_length_m': missing"},
      {replaced(good, "\"height_m\": 1.68", "\"height_m\": 7.0"), "field 'height_m': value 7.0"},
      {replaced(good, "\"field_norm_ut\": 48.25", "\"field_norm_ut\": \"big\""), "field 'magnetometer.field_norm_ut'"},
      {replaced(good, "12.5,", "\"x\","), "field 'magnetometer.hard_iron_ut[0]'"},
      {replaced(good, "1.02,", "1.02, 7.0,"), "field 'magnetometer.soft_iron_correction[0]'"},
      {replaced(good, "\"rad_per_count\": ", "\"rad_per_count\": 0, \"x\": "), "field 'potentiometer.rad_per_count': value 0"},
      {replaced(good, "\"user\": \"alice_01\"", "\"user\": \"../etc\""), "field 'user'"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.expected);
    CHECK_THROWS_WITH_AS(ui::profileFromJsonText(c.text, "p.json"), doctest::Contains(c.expected.c_str()), ui::ConfigError);
  }
}

TEST_CASE("preset JSON round trip, unknown keys, non-numbers and invalid values name the field") {
  ui::FilterPreset preset;
  preset.filter_name = "paper";
  preset.config.robust.mag_heading_noise_rad = 0.123;
  preset.config.paper.unscented.alpha = 0.5;
  preset.config.madgwick.beta_rad_s = 0.033;
  const std::string text = ui::presetToJsonText(preset);
  const auto back = ui::presetFromJsonText(text, "x.json");
  CHECK(back.filter_name == "paper");
  FilterConfig a = preset.config, b = back.config;
  for (const ui::FilterKnob& knob : ui::filterKnobs()) {
    CAPTURE(knob.key);
    CHECK(knob.field(a) == knob.field(b));
  }
  CHECK_THROWS_WITH_AS(ui::presetFromJsonText(replaced(text, "\"robust.mag_nis_gate\"", "\"robust.mag_nis_gait\""), "x.json"),
                       doctest::Contains("x.json: field 'values.robust.mag_nis_gait': unknown parameter"), ui::ConfigError);
  CHECK_THROWS_WITH_AS(ui::presetFromJsonText(replaced(text, "\"madgwick.beta_rad_s\": 0.033", "\"madgwick.beta_rad_s\": \"fast\""),
                                              "x.json"),
                       doctest::Contains("field 'values.madgwick.beta_rad_s'"), ui::ConfigError);
  CHECK_THROWS_WITH_AS(ui::presetFromJsonText(replaced(text, "\"robust.mag_heading_noise_rad\": 0.123",
                                                       "\"robust.mag_heading_noise_rad\": -0.5"),
                                              "x.json"),
                       doctest::Contains("mag_heading_noise_rad"), ui::ConfigError);
  CHECK_THROWS_WITH_AS(ui::presetFromJsonText(replaced(text, "\"paper\"", "\"kalman\""), "x.json"),
                       doctest::Contains("field 'filter': value \"kalman\""), ui::ConfigError);
  // A preset that names only some knobs keeps the others from the base.
  FilterConfig base;
  base.robust.gyro_noise_rad_per_sqrt_s = 0.004;
  const auto partial = ui::presetFromJsonText(
      R"({"format": "armtracker-filter-preset", "version": 1, "filter": "robust", "values": {"robust.mag_nis_gate": 9}})", "p.json",
      base);
  CHECK(partial.config.robust.mag_nis_gate == 9.0);
  CHECK(partial.config.robust.gyro_noise_rad_per_sqrt_s == 0.004);
}

TEST_CASE("profiles and presets live under XDG_CONFIG_HOME/armtracker, else ~/.config/armtracker") {
  const std::filesystem::path dir = std::filesystem::path(ARMTRACKER_BINARY_DIR) / "ui-test-config";
  std::filesystem::remove_all(dir);
  const char* old_xdg = std::getenv("XDG_CONFIG_HOME");
  const std::string saved_xdg = old_xdg ? old_xdg : "";
  ::setenv("XDG_CONFIG_HOME", dir.c_str(), 1);
  CHECK(ui::configDirectory() == dir / "armtracker");
  const auto file = ui::profilePath("alice_01");
  CHECK(file == dir / "armtracker" / "profiles" / "alice_01.json");
  ui::saveProfile(file, fullProfile());
  CHECK(ui::loadProfile(file).magnetometer->field_norm_ut == 48.25);
  CHECK(ui::listJsonStems(file.parent_path()) == std::vector<std::string>{"alice_01"});
  CHECK_FALSE(std::filesystem::exists(file.string() + ".tmp"));  // written by rename
  ui::savePreset(ui::presetPath("calm"), ui::FilterPreset{});
  CHECK(ui::listJsonStems(dir / "armtracker" / "presets") == std::vector<std::string>{"calm"});
  CHECK_THROWS_WITH_AS(ui::profilePath("a/b"), doctest::Contains("user name 'a/b'"), ui::ConfigError);
  CHECK_THROWS_WITH_AS(ui::loadProfile(dir / "missing.json"), doctest::Contains("missing.json: cannot open"), ui::ConfigError);
  ::setenv("XDG_CONFIG_HOME", "relative/path", 1);  // not absolute: ignored, as the spec says
  const char* home = std::getenv("HOME");
  if (home && *home) CHECK(ui::configDirectory() == std::filesystem::path(home) / ".config" / "armtracker");
  if (old_xdg) {
    ::setenv("XDG_CONFIG_HOME", saved_xdg.c_str(), 1);
  } else {
    ::unsetenv("XDG_CONFIG_HOME");
  }
}

}  // namespace armtracker
