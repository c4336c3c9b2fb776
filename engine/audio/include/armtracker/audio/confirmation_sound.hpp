#pragma once
// The sound of a reached target in the patient's view: a short rising two-note chime (E5 then
// A5, 0.12 s each) with raised-cosine edges, so it neither clicks nor startles, at a quarter of
// full scale. It plays through ALSA's default device on a thread of its own, so a frame never
// waits for it; where no device opens (a machine without audio, a CI server), the confirmation
// is silent and status() says why.
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace armtracker::audio {

inline constexpr int kChimeRateHz = 48000;
// The chime's samples, mono 16-bit at rate_hz (> 0): what play() sends to the device.
std::vector<std::int16_t> chimeSamples(int rate_hz = kChimeRateHz);

class ConfirmationSound {
 public:
  ConfirmationSound();  // opens the default device (or finds there is none)
  ~ConfirmationSound();
  ConfirmationSound(const ConfirmationSound&) = delete;
  ConfirmationSound& operator=(const ConfirmationSound&) = delete;

  bool available() const { return available_; }
  // "ALSA default device", or "silent: no audio device (ALSA: ...)".
  const std::string& status() const { return status_; }
  // Plays the chime once, without waiting; a call while one plays queues one more.
  void play();
  // Chimes handed to the device so far (for tests and logs).
  std::uint64_t played() const;

 private:
  void run();

  bool available_ = false;
  std::string status_;
  void* pcm_ = nullptr;  // snd_pcm_t*, kept out of this header
  std::vector<std::int16_t> chime_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  int pending_ = 0;
  bool stop_ = false;
  std::uint64_t played_ = 0;
  std::thread worker_;
};

}  // namespace armtracker::audio
