#include "armtracker/model/skin_weights.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace armtracker::model {

namespace {

struct Raw {
  double weight;
  int joint;
};

// The four largest weights, less the fifth (so that dropping it is continuous), normalised.
VertexInfluences keepFour(std::vector<Raw> raw) {
  // Largest first; equal weights by joint index, so the order is deterministic.
  std::sort(raw.begin(), raw.end(),
            [](const Raw& a, const Raw& b) { return a.weight != b.weight ? a.weight > b.weight : a.joint < b.joint; });
  const double fifth = raw.size() > 4 ? raw[4].weight : 0.0;
  const std::size_t kept = std::min<std::size_t>(raw.size(), 4);
  double total = 0.0;
  for (std::size_t i = 0; i < kept; ++i) total += raw[i].weight - fifth;
  VertexInfluences out;
  if (!(total > 0.0)) {  // five joints exactly equally near: the first alone
    out.joint[0] = raw[0].joint;
    return out;
  }
  out.weight = {0.0f, 0.0f, 0.0f, 0.0f};
  float rest = 0.0f;
  for (std::size_t i = 0; i < kept; ++i) {
    const float w = static_cast<float>((raw[i].weight - fifth) / total);
    if (w <= 0.0f) break;
    out.joint[i] = raw[i].joint;
    out.weight[i] = w;
    if (i > 0) rest += w;
  }
  // The largest takes what the rest leave, so that the stored floats sum to 1 within one
  // rounding (glTF §3.7.3.3 wants normalised weights).
  out.weight[0] = 1.0f - rest;
  return out;
}

}  // namespace

VertexInfluences skinInfluences(const std::vector<double>& joint_distance_m, const std::vector<double>& falloff_m) {
  if (joint_distance_m.empty() || falloff_m.size() != joint_distance_m.size()) {
    throw std::invalid_argument("skinInfluences: needs one falloff per joint and at least one joint");
  }
  const double nearest_m = *std::min_element(joint_distance_m.begin(), joint_distance_m.end());
  std::vector<Raw> raw;
  for (std::size_t j = 0; j < joint_distance_m.size(); ++j) {
    const double t = (joint_distance_m[j] - nearest_m) / falloff_m[j];
    if (t < 1.0) raw.push_back({(1.0 - t) * (1.0 - t) * (1.0 - t), static_cast<int>(j)});
  }
  return keepFour(std::move(raw));
}

}  // namespace armtracker::model
