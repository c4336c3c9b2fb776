// The confirmation chime's samples and its player.
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <thread>

#include "armtracker/audio/confirmation_sound.hpp"

namespace armtracker::audio {
namespace {

// Power of `samples` [from, to) at hz (Goertzel), normalised by the length.
double powerAt(const std::vector<std::int16_t>& samples, std::size_t from, std::size_t to, double hz, int rate_hz) {
  const double w = 2.0 * 3.14159265358979323846 * hz / rate_hz;
  double s1 = 0.0, s2 = 0.0;
  for (std::size_t i = from; i < to; ++i) {
    const double s0 = samples[i] / 32768.0 + 2.0 * std::cos(w) * s1 - s2;
    s2 = s1;
    s1 = s0;
  }
  const double n = static_cast<double>(to - from);
  return (s1 * s1 + s2 * s2 - 2.0 * std::cos(w) * s1 * s2) / (n * n);
}

}  // namespace

TEST_CASE("chime: two notes rising, E5 then A5, a quarter of full scale, with edges that do not click") {
  const std::vector<std::int16_t> chime = chimeSamples(kChimeRateHz);
  const std::size_t note = chime.size() / 2;
  REQUIRE(chime.size() == 2 * 5760);  // 0.12 s a note at 48 kHz
  // Each half is its own note: its power at its pitch dwarfs the other's (≥ 100×).
  CHECK(powerAt(chime, 0, note, 659.26, kChimeRateHz) > 100.0 * powerAt(chime, 0, note, 880.0, kChimeRateHz));
  CHECK(powerAt(chime, note, chime.size(), 880.0, kChimeRateHz) > 100.0 * powerAt(chime, note, chime.size(), 659.26, kChimeRateHz));
  const auto peak = *std::max_element(chime.begin(), chime.end(), [](auto a, auto b) { return std::abs(a) < std::abs(b); });
  CHECK(std::abs(peak) == doctest::Approx(0.25 * 32767).epsilon(0.01));
  // Raised-cosine edges: it starts, turns note and ends near silence, and no sample steps by
  // more than a sine at A5 does (2π·880/48000 of the amplitude, plus rounding).
  CHECK(std::abs(chime.front()) < 50);
  CHECK(std::abs(chime[note - 1]) < 50);
  CHECK(std::abs(chime[note]) < 50);
  CHECK(std::abs(chime.back()) < 50);
  int largest_step = 0;
  for (std::size_t i = 1; i < chime.size(); ++i) largest_step = std::max(largest_step, std::abs(chime[i] - chime[i - 1]));
  CHECK(largest_step <= static_cast<int>(0.25 * 32767 * 2.0 * 3.1416 * 880.0 / kChimeRateHz) + 2);
}

TEST_CASE("confirmation sound: plays through a device where there is one, else it is silent and says why") {
  ConfirmationSound sound;
  MESSAGE("this machine: " << sound.status());
  if (!sound.available()) {
    CHECK(sound.status().rfind("silent: no audio device (ALSA: ", 0) == 0);
    sound.play();  // nothing to play on: returns at once, plays nothing
    CHECK(sound.played() == 0);
    return;
  }
  CHECK(sound.status() == "ALSA default device");
  const auto start = std::chrono::steady_clock::now();
  sound.play();
  sound.play();
  sound.play();  // a burst: one chime and one more
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::milliseconds(50));  // never waits for the device
  for (int i = 0; i < 100 && sound.played() < 2; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  CHECK(sound.played() == 2);
}

}  // namespace armtracker::audio
