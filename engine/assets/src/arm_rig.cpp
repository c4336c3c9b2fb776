#include "armtracker/assets/arm_rig.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "armtracker/assets/asset_error.hpp"
#include "armtracker/io/key_value.hpp"
#include "rig_names.hpp"

namespace armtracker::assets {

namespace {

using detail::ArmPart;

const char* sideName(ArmSide side) { return side == ArmSide::kRight ? "right" : "left"; }

std::string quoted(const Model& model, int node) { return "'" + model.nodes[static_cast<std::size_t>(node)].name + "'"; }

bool isAncestor(const Model& model, int ancestor, int node) {
  for (int at = model.nodes[static_cast<std::size_t>(node)].parent; at >= 0; at = model.nodes[static_cast<std::size_t>(at)].parent) {
    if (at == ancestor) return true;
  }
  return false;
}

// Skin joints when the model has skins (bones, not mesh or helper nodes), else every node.
std::vector<char> jointMask(const Model& model) {
  std::vector<char> mask(model.nodes.size(), model.skins.empty() ? 1 : 0);
  for (const Skin& skin : model.skins) {
    for (int j : skin.joints) mask[static_cast<std::size_t>(j)] = 1;
  }
  return mask;
}

// Each node's subtree depth (a leaf is 1), without recursion: a fuzzed file may nest
// thousands of nodes. Children come after parents in breadth-first order, so one reverse pass
// over that order sees every child before its parent.
std::vector<int> subtreeDepths(const Model& model) {
  std::vector<int> order;
  order.reserve(model.nodes.size());
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    if (model.nodes[i].parent < 0) order.push_back(static_cast<int>(i));
  }
  for (std::size_t k = 0; k < order.size(); ++k) {
    for (int child : model.nodes[static_cast<std::size_t>(order[k])].children) order.push_back(child);
  }
  std::vector<int> depth(model.nodes.size(), 1);
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const int parent = model.nodes[static_cast<std::size_t>(*it)].parent;
    if (parent >= 0) depth[static_cast<std::size_t>(parent)] = std::max(depth[static_cast<std::size_t>(parent)], depth[static_cast<std::size_t>(*it)] + 1);
  }
  return depth;
}

// The child that leads the longest branch (an arm's continuation rather than a twist helper).
std::optional<int> mainChild(const Model& model, int node, const std::vector<char>& allowed, const std::vector<int>& depths) {
  std::optional<int> best;
  int best_depth = 0;
  for (int child : model.nodes[static_cast<std::size_t>(node)].children) {
    if (!allowed[static_cast<std::size_t>(child)]) continue;
    if (depths[static_cast<std::size_t>(child)] > best_depth) {
      best = child;
      best_depth = depths[static_cast<std::size_t>(child)];
    }
  }
  return best;
}

std::optional<ArmRig> byNames(const Model& model, ArmSide side, std::string& found) {
  const std::vector<char> joints = jointMask(model);
  std::map<ArmPart, std::vector<int>> candidates;
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    const detail::NameMeaning meaning = detail::nameMeaning(model.nodes[i].name);
    if (meaning.side == side && meaning.part) candidates[*meaning.part].push_back(static_cast<int>(i));
  }
  // Prefer skin joints over same-named helper or mesh nodes.
  for (auto& [part, nodes] : candidates) {
    if (std::any_of(nodes.begin(), nodes.end(), [&](int n) { return joints[static_cast<std::size_t>(n)] != 0; })) {
      nodes.erase(std::remove_if(nodes.begin(), nodes.end(), [&](int n) { return joints[static_cast<std::size_t>(n)] == 0; }),
                  nodes.end());
    }
  }
  static const std::pair<ArmPart, const char*> kPartNames[] = {{ArmPart::kClavicle, "clavicle"}, {ArmPart::kShoulder, "shoulder"},
                                                               {ArmPart::kUpperArm, "upper arm"}, {ArmPart::kLowerArm, "lower arm"},
                                                               {ArmPart::kHand, "hand"}};
  for (const auto& [part, label] : kPartNames) {
    // Appended piece by piece: g++ 12 warns falsely (-Wrestrict) on "literal" + std::string&&.
    if (!found.empty()) found.append(", ");
    found.append(label).append(" ");
    if (candidates[part].empty()) found.append("none");
    for (std::size_t k = 0; k < candidates[part].size(); ++k) {
      if (k > 0) found.append("/");
      found.append(quoted(model, candidates[part][k]));
    }
  }
  // "Shoulder" is the clavicle in Mixamo/VRM/Unity/Rigify but the upper arm in SMPL: it is
  // the upper arm only when no upper-arm name exists and it is an ancestor of the lower arm.
  std::vector<int> uppers = candidates[ArmPart::kUpperArm];
  const bool shoulder_is_upper_arm = uppers.empty();
  if (shoulder_is_upper_arm) uppers = candidates[ArmPart::kShoulder];
  for (int upper : uppers) {
    for (int lower : candidates[ArmPart::kLowerArm]) {
      if (!isAncestor(model, upper, lower)) continue;
      for (int hand : candidates[ArmPart::kHand]) {
        if (!isAncestor(model, lower, hand)) continue;
        ArmRig rig;
        rig.side = side;
        rig.upper_arm = upper;
        rig.lower_arm = lower;
        rig.hand = hand;
        rig.found_by = "names";
        std::vector<int> clavicles = candidates[ArmPart::kClavicle];
        if (!shoulder_is_upper_arm) {
          clavicles.insert(clavicles.end(), candidates[ArmPart::kShoulder].begin(), candidates[ArmPart::kShoulder].end());
        }
        for (int clavicle : clavicles) {
          if (isAncestor(model, clavicle, upper)) {
            rig.shoulder = clavicle;
            break;
          }
        }
        return rig;
      }
    }
  }
  return std::nullopt;
}

std::optional<ArmRig> byHierarchy(const Model& model, ArmSide side, std::string& found) {
  const std::vector<char> joints = jointMask(model);
  const std::vector<glm::mat4> global = model.globalTransforms(model.restPose());
  const std::vector<int> depths = subtreeDepths(model);
  const auto position = [&](int node) { return glm::vec3(global[static_cast<std::size_t>(node)][3]); };
  glm::vec3 low(INFINITY);
  glm::vec3 high(-INFINITY);
  int joint_count = 0;
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    if (!joints[i]) continue;
    low = glm::min(low, position(static_cast<int>(i)));
    high = glm::max(high, position(static_cast<int>(i)));
    ++joint_count;
  }
  found = "looked at " + std::to_string(joint_count) + " joints";
  if (joint_count < 3) return std::nullopt;
  const float centre_x = 0.5f * (low.x + high.x);
  const float width = high.x - low.x;
  const float mid_height = 0.5f * (low.y + high.y);
  const float outward = side == ArmSide::kRight ? -1.0f : 1.0f;  // right arm on −X (glTF §3.4)

  std::optional<ArmRig> best;
  float best_length = 0.0f;
  int chains = 0;
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    const int parent = model.nodes[i].parent;
    if (!joints[i] || parent < 0) continue;
    const glm::vec3 start = position(static_cast<int>(i));
    // Leaves the torso: a side branch (its parent also carries the neck and the other arm) of
    // a parent on the centre line (within 15% of the joints' width), above mid-height (so not a leg).
    if (model.nodes[static_cast<std::size_t>(parent)].children.size() < 2 ||
        std::abs(position(parent).x - centre_x) > 0.15f * width || start.y < mid_height) {
      continue;
    }
    std::vector<int> chain{static_cast<int>(i)};
    while (chain.size() < 4) {
      const std::optional<int> next = mainChild(model, chain.back(), joints, depths);
      if (!next) break;
      chain.push_back(*next);
    }
    if (chain.size() < 3) continue;
    // Ends well out to the side (at least a quarter of the width from the centre line): not the neck.
    if (outward * (position(chain.back()).x - centre_x) < 0.25f * width) continue;
    ++chains;
    std::size_t first = 0;
    if (chain.size() == 4) {
      const float first_m = glm::length(position(chain[1]) - position(chain[0]));
      const float upper_m = glm::length(position(chain[2]) - position(chain[1]));
      const float fore_m = glm::length(position(chain[3]) - position(chain[2]));
      // A clavicle is much shorter than either arm segment (anthropometry: ~0.15 m vs 0.25-0.3 m),
      // a hand much shorter than the forearm before it.
      if (first_m < 0.75f * std::min(upper_m, fore_m)) first = 1;
    }
    const float length = glm::length(position(chain[first + 1]) - position(chain[first])) +
                         glm::length(position(chain[first + 2]) - position(chain[first + 1]));
    if (length > best_length) {
      best_length = length;
      ArmRig rig;
      rig.side = side;
      if (first == 1) rig.shoulder = chain[0];
      rig.upper_arm = chain[first];
      rig.lower_arm = chain[first + 1];
      rig.hand = chain[first + 2];
      rig.found_by = "hierarchy";
      best = rig;
    }
  }
  found += ", " + std::to_string(chains) + " chain(s) of >= 3 joints leaving the torso toward " +
           (side == ArmSide::kRight ? "-X" : "+X");
  return best;
}

int nodeByName(const Model& model, const std::string& name, const char* key) {
  if (const std::optional<int> node = model.findNode(name)) return *node;
  std::string names;
  for (std::size_t i = 0; i < model.nodes.size() && i < 40; ++i) {
    if (i > 0) names.append(", ");
    names.append(model.nodes[i].name);
  }
  throw AssetError(model.name + ": rig override " + key + " = '" + name + "': no node has that name (nodes: " + names +
                   (model.nodes.size() > 40 ? ", ..." : "") + ")");
}

ArmRig byOverrides(const Model& model, ArmSide side, const RigOverrides& overrides) {
  const std::vector<char> any(model.nodes.size(), 1);
  const std::vector<int> depths = subtreeDepths(model);
  std::optional<int> upper;
  std::optional<int> lower;
  std::optional<int> hand;
  if (!overrides.upper_arm.empty()) upper = nodeByName(model, overrides.upper_arm, "upper_arm");
  if (!overrides.lower_arm.empty()) lower = nodeByName(model, overrides.lower_arm, "lower_arm");
  if (!overrides.hand.empty()) hand = nodeByName(model, overrides.hand, "hand");
  // Fill the gaps from the overridden neighbours: up through parents, down the main branch.
  if (!lower && upper) lower = mainChild(model, *upper, any, depths);
  if (!hand && lower) hand = mainChild(model, *lower, any, depths);
  if (!lower && hand && model.nodes[static_cast<std::size_t>(*hand)].parent >= 0) lower = model.nodes[static_cast<std::size_t>(*hand)].parent;
  if (!upper && lower && model.nodes[static_cast<std::size_t>(*lower)].parent >= 0) upper = model.nodes[static_cast<std::size_t>(*lower)].parent;
  if (!upper || !lower || !hand) {
    throw AssetError(model.name + ": rig override: cannot complete the " + sideName(side) +
                     " arm chain upper_arm -> lower_arm -> hand from the names given; name all three");
  }
  ArmRig rig;
  rig.side = side;
  rig.upper_arm = *upper;
  rig.lower_arm = *lower;
  rig.hand = *hand;
  rig.found_by = "override";
  return rig;
}

void checkChain(const Model& model, const ArmRig& rig) {
  const auto fail = [&](const std::string& what) {
    throw AssetError(model.name + ": " + sideName(rig.side) + " arm (" + rig.found_by + "): " + what);
  };
  if (!isAncestor(model, rig.upper_arm, rig.lower_arm)) {
    fail("upper arm " + quoted(model, rig.upper_arm) + " is not an ancestor of lower arm " + quoted(model, rig.lower_arm));
  }
  if (!isAncestor(model, rig.lower_arm, rig.hand)) {
    fail("lower arm " + quoted(model, rig.lower_arm) + " is not an ancestor of hand " + quoted(model, rig.hand));
  }
  if (rig.shoulder && !isAncestor(model, *rig.shoulder, rig.upper_arm)) {
    fail("shoulder " + quoted(model, *rig.shoulder) + " is not an ancestor of upper arm " + quoted(model, rig.upper_arm));
  }
}

}  // namespace

RigOverrides parseRigOverrides(std::string_view text, std::string_view display_name) {
  RigOverrides overrides;
  io::forEachKeyValue(text, display_name, [&](const io::KeyValueLine& line) -> std::string {
    std::string* field = line.key == "shoulder"    ? &overrides.shoulder
                         : line.key == "upper_arm" ? &overrides.upper_arm
                         : line.key == "lower_arm" ? &overrides.lower_arm
                         : line.key == "hand"      ? &overrides.hand
                                                   : nullptr;
    if (field == nullptr) return "unknown key '" + std::string(line.key) + "', expected shoulder, upper_arm, lower_arm or hand";
    if (line.value.empty()) return std::string(line.key) + " needs a node name";
    *field = std::string(line.value);
    return {};
  });
  return overrides;
}

ArmRig findArmRig(const Model& model, ArmSide side, const RigOverrides& overrides) {
  std::optional<ArmRig> rig;
  if (!overrides.upper_arm.empty() || !overrides.lower_arm.empty() || !overrides.hand.empty()) {
    rig = byOverrides(model, side, overrides);
  } else {
    std::string by_names;
    std::string by_hierarchy;
    rig = byNames(model, side, by_names);
    if (!rig) rig = byHierarchy(model, side, by_hierarchy);
    if (!rig) {
      throw AssetError(model.name + ": no " + sideName(side) + " arm found. By name: " + by_names + ". By hierarchy: " +
                       by_hierarchy + ". Name the joints in a rig override (upper_arm = NAME, lower_arm = NAME, hand = NAME)");
    }
  }
  if (!overrides.shoulder.empty()) rig->shoulder = nodeByName(model, overrides.shoulder, "shoulder");
  checkChain(model, *rig);
  return *rig;
}

std::vector<bool> trackedArmNodes(const Model& model, const ArmRig& rig) {
  std::vector<bool> tracked(model.nodes.size(), false);
  if (rig.upper_arm < 0 || static_cast<std::size_t>(rig.upper_arm) >= model.nodes.size()) return tracked;
  // An explicit stack, not recursion: a fuzzed file may nest thousands of nodes.
  std::vector<int> pending{rig.upper_arm};
  while (!pending.empty()) {
    const int node = pending.back();
    pending.pop_back();
    if (tracked[static_cast<std::size_t>(node)]) continue;
    tracked[static_cast<std::size_t>(node)] = true;
    for (int child : model.nodes[static_cast<std::size_t>(node)].children) pending.push_back(child);
  }
  return tracked;
}

}  // namespace armtracker::assets
