#include "armtracker/audio/confirmation_sound.hpp"

#include <alsa/asoundlib.h>

#include <algorithm>
#include <cmath>
#include <cstdarg>

namespace armtracker::audio {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNoteS = 0.12;            // each note
constexpr double kEdgeS = 0.01;            // raised-cosine rise and fall: no click
constexpr double kAmplitude = 0.25;        // of full scale: clear, not startling
constexpr double kNotesHz[] = {659.26, 880.0};  // E5, A5: a rising fourth, heard as "done"

// ALSA prints its own complaints (no card 0, ...) to stderr; the status says it once instead.
void quietAlsa(const char*, int, const char*, int, const char*, ...) {}

}  // namespace

std::vector<std::int16_t> chimeSamples(int rate_hz) {
  const int note = static_cast<int>(std::lround(kNoteS * rate_hz));
  const int edge = std::max(1, static_cast<int>(std::lround(kEdgeS * rate_hz)));
  std::vector<std::int16_t> samples;
  samples.reserve(static_cast<std::size_t>(note) * std::size(kNotesHz));
  for (const double hz : kNotesHz) {
    for (int i = 0; i < note; ++i) {
      const int from_end = std::min(i, note - 1 - i);
      const double envelope = from_end >= edge ? 1.0 : 0.5 - 0.5 * std::cos(kPi * from_end / edge);
      const double v = kAmplitude * envelope * std::sin(2.0 * kPi * hz * i / rate_hz);
      samples.push_back(static_cast<std::int16_t>(std::lround(v * 32767.0)));
    }
  }
  return samples;
}

ConfirmationSound::ConfirmationSound() : chime_(chimeSamples()) {
  snd_lib_error_set_handler(quietAlsa);
  snd_pcm_t* pcm = nullptr;
  int error = snd_pcm_open(&pcm, "default", SND_PCM_STREAM_PLAYBACK, 0);
  if (error >= 0) {
    error = snd_pcm_set_params(pcm, SND_PCM_FORMAT_S16_LE, SND_PCM_ACCESS_RW_INTERLEAVED, 1, kChimeRateHz,
                               /*soft_resample=*/1, /*latency_us=*/100000);
    if (error < 0) snd_pcm_close(pcm);
  }
  if (error < 0) {
    status_ = std::string("silent: no audio device (ALSA: ") + snd_strerror(error) + ")";
    return;
  }
  pcm_ = pcm;
  available_ = true;
  status_ = "ALSA default device";
  worker_ = std::thread([this] { run(); });
}

ConfirmationSound::~ConfirmationSound() {
  if (worker_.joinable()) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_one();
    worker_.join();
  }
  if (pcm_) snd_pcm_close(static_cast<snd_pcm_t*>(pcm_));
}

void ConfirmationSound::play() {
  if (!available_) return;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    pending_ = std::min(pending_ + 1, 2);  // a burst of touches is one chime and one more
  }
  wake_.notify_one();
}

std::uint64_t ConfirmationSound::played() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return played_;
}

void ConfirmationSound::run() {
  auto* pcm = static_cast<snd_pcm_t*>(pcm_);
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    wake_.wait(lock, [&] { return stop_ || pending_ > 0; });
    if (stop_) return;
    --pending_;
    lock.unlock();
    const std::int16_t* at = chime_.data();
    snd_pcm_uframes_t left = chime_.size();
    while (left > 0) {
      const snd_pcm_sframes_t written = snd_pcm_writei(pcm, at, left);
      if (written < 0) {
        if (snd_pcm_recover(pcm, static_cast<int>(written), /*silent=*/1) < 0) break;  // give this chime up
        continue;
      }
      at += written;
      left -= static_cast<snd_pcm_uframes_t>(written);
    }
    snd_pcm_drain(pcm);
    snd_pcm_prepare(pcm);
    lock.lock();
    ++played_;
  }
}

}  // namespace armtracker::audio
