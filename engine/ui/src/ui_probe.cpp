#include "armtracker/ui/ui_probe.hpp"

#include <imgui.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

namespace armtracker::ui::probe {
namespace {

struct Probe {
  std::string file;  // empty: off
  std::uint64_t frame = 0;
  nlohmann::json items = nlohmann::json::object();
  nlohmann::json texts = nlohmann::json::object();
};

Probe& state() {
  static Probe probe = [] {
    Probe p;
    if (const char* file = std::getenv("ARMTRACKER_UI_PROBE")) p.file = file;
    return p;
  }();
  return probe;
}

}  // namespace

bool enabled() { return !state().file.empty(); }

void beginFrame() {
  if (!enabled()) return;
  state().items = nlohmann::json::object();
  state().texts = nlohmann::json::object();
}

void item(std::string_view name) {
  if (!enabled()) return;
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  rect(name, a.x, a.y, b.x, b.y);
}

void rect(std::string_view name, float x0, float y0, float x1, float y1) {
  if (!enabled()) return;
  state().items[std::string(name)] = {x0, y0, x1, y1};
}

void text(std::string_view key, std::string_view value) {
  if (!enabled()) return;
  state().texts[std::string(key)] = std::string(value);
}

void number(std::string_view key, double value) {
  if (!enabled()) return;
  state().texts[std::string(key)] = value;
}

void endFrame() {
  if (!enabled()) return;
  Probe& p = state();
  const nlohmann::json frame = {{"frame", ++p.frame}, {"items", p.items}, {"texts", p.texts}};
  // Written whole and renamed over the old one, so a reader never sees half a frame.
  const std::string partial = p.file + ".partial";
  {
    std::ofstream out(partial, std::ios::trunc);
    out << frame.dump() << '\n';
    if (!out) {
      std::fprintf(stderr, "ui probe: cannot write %s; the probe is off from now on\n", partial.c_str());
      p.file.clear();
      return;
    }
  }
  std::error_code error;
  std::filesystem::rename(partial, p.file, error);
  if (error) {
    std::fprintf(stderr, "ui probe: cannot rename %s to %s (%s); the probe is off from now on\n", partial.c_str(),
                 p.file.c_str(), error.message().c_str());
    p.file.clear();
  }
}

}  // namespace armtracker::ui::probe
