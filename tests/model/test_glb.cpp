// The .glb: container layout, accessors and views as glTF 2.0 requires, exact joint lengths
// after the JSON round trip, bad models refused with messages, the shipped file reproduced
// byte for byte by its own command, and the Khronos validator's verdict.
#include <doctest/doctest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "armtracker/assets/gltf_writer.hpp"
#include "model/mesh_checks.hpp"
#include "support/run_command.hpp"

using namespace armtracker;
namespace fs = std::filesystem;

namespace {

using Run = test::CommandResult;

Run shell(const std::string& command) { return test::runCommand(command); }

std::vector<std::uint8_t> readBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::uint32_t u32(const std::vector<std::uint8_t>& b, std::size_t at) {
  return std::uint32_t(b[at]) | std::uint32_t(b[at + 1]) << 8 | std::uint32_t(b[at + 2]) << 16 | std::uint32_t(b[at + 3]) << 24;
}

struct Glb {
  nlohmann::json json;
  std::vector<std::uint8_t> bin;
};

Glb parseGlb(const std::vector<std::uint8_t>& bytes) {
  REQUIRE(bytes.size() >= 20);
  CHECK(u32(bytes, 0) == 0x46546C67u);  // "glTF"
  CHECK(u32(bytes, 4) == 2u);
  CHECK(u32(bytes, 8) == bytes.size());
  const std::uint32_t json_length = u32(bytes, 12);
  CHECK(u32(bytes, 16) == 0x4E4F534Au);  // "JSON"
  CHECK(json_length % 4 == 0);
  Glb glb;
  glb.json = nlohmann::json::parse(bytes.begin() + 20, bytes.begin() + 20 + json_length);
  const std::size_t bin_at = 20 + json_length;
  REQUIRE(bytes.size() >= bin_at + 8);
  const std::uint32_t bin_length = u32(bytes, bin_at);
  CHECK(u32(bytes, bin_at + 4) == 0x004E4942u);  // "BIN\0"
  CHECK(bin_length % 4 == 0);
  CHECK(bin_at + 8 + bin_length == bytes.size());
  glb.bin.assign(bytes.begin() + bin_at + 8, bytes.begin() + bin_at + 8 + bin_length);
  return glb;
}

const fs::path kShipped = fs::path(ARMTRACKER_SOURCE_DIR) / "assets" / "models" / "human.glb";

fs::path tempFile(const std::string& name) {
  return fs::temp_directory_path() / ("armtracker-model-" + std::to_string(::getpid()) + "-" + name);
}

// The validator's counts, or nothing (with a message) where node or the module is absent.
std::optional<std::string> validatorCounts(const fs::path& glb) {
  if (shell("command -v node").status != 0) {
    MESSAGE("skipped: node is not installed (.ci/install-deps installs nodejs and gltf-validator)");
    return std::nullopt;
  }
  const Run run = test::validateGltf(glb.string());
  if (run.status == 3) {
    MESSAGE("skipped: " << run.output);
    return std::nullopt;
  }
  REQUIRE_MESSAGE(run.status == 0, run.output);
  return run.output.substr(0, run.output.find('\n'));
}

}  // namespace

TEST_CASE("glb: container, accessors, views and skin as glTF 2.0 requires") {
  const auto& model = test::shippedModel();
  assets::GltfWriteOptions options;
  options.generator = model::makeModelCommand(test::shippedParams());
  const auto bytes = assets::encodeGlb(model, options);
  CHECK(assets::encodeGlb(model, options) == bytes);  // deterministic
  const Glb glb = parseGlb(bytes);
  const auto& j = glb.json;
  CHECK(j["asset"]["version"] == "2.0");
  CHECK(j["asset"]["generator"] == "armtracker make-model --height 1.75 --upper-arm 0.3 --forearm 0.25 --build average");
  CHECK(j["buffers"][0]["byteLength"].get<std::size_t>() <= glb.bin.size());
  for (const auto& view : j["bufferViews"]) {
    CHECK(view["byteOffset"].get<std::size_t>() % 4 == 0);
    CHECK(view["byteOffset"].get<std::size_t>() + view["byteLength"].get<std::size_t>() <= glb.bin.size());
    CHECK(view.count("byteStride") == 0);  // one accessor per view, tightly packed
  }
  auto viewOf = [&](int accessor) { return j["bufferViews"][j["accessors"][accessor]["bufferView"].get<int>()]; };
  // One primitive, one material: the highlight of the tracked arm is the renderer's, either side.
  REQUIRE(j["meshes"][0]["primitives"].size() == 1);
  for (std::size_t p = 0; p < model.meshes[0].primitives.size(); ++p) {
    const auto& prim = j["meshes"][0]["primitives"][p];
    const auto& source = model.meshes[0].primitives[p];
    const auto& attributes = prim["attributes"];
    for (const char* name : {"POSITION", "NORMAL", "JOINTS_0", "WEIGHTS_0"}) {
      REQUIRE(attributes.count(name) == 1);
      CHECK(viewOf(attributes[name].get<int>())["target"] == 34962);  // ARRAY_BUFFER
      CHECK(j["accessors"][attributes[name].get<int>()]["count"] == source.positions.size());
    }
    CHECK(viewOf(prim["indices"].get<int>())["target"] == 34963);  // ELEMENT_ARRAY_BUFFER
    CHECK(j["accessors"][prim["indices"].get<int>()]["componentType"] == 5123);  // < 65535 vertices: u16
    CHECK(j["accessors"][attributes["JOINTS_0"].get<int>()]["componentType"] == 5121);  // 22 joints: u8
    CHECK(prim["material"] == p);
    // POSITION's min/max are the exact float extremes of the data.
    const auto& position = j["accessors"][attributes["POSITION"].get<int>()];
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (const auto& v : source.positions) {
      lo = glm::min(lo, v);
      hi = glm::max(hi, v);
    }
    for (int c = 0; c < 3; ++c) {
      CHECK(position["min"][c].get<float>() == lo[c]);
      CHECK(position["max"][c].get<float>() == hi[c]);
    }
    // The BIN bytes are the model's floats.
    const std::size_t at = viewOf(attributes["POSITION"].get<int>())["byteOffset"].get<std::size_t>();
    CHECK(std::memcmp(glb.bin.data() + at, source.positions.data(), source.positions.size() * sizeof(glm::vec3)) == 0);
  }
  const auto& skin = j["skins"][0];
  CHECK(skin["joints"].size() == 22);
  CHECK(viewOf(skin["inverseBindMatrices"].get<int>()).count("target") == 0);
  CHECK(j["accessors"][skin["inverseBindMatrices"].get<int>()]["type"] == "MAT4");
  REQUIRE(j["materials"].size() == 1);
  CHECK(j["materials"][0]["name"] == "skin");
  CHECK(j["materials"][0]["pbrMetallicRoughness"]["metallicFactor"] == 0.0);
  // The elbow's and wrist's translations read back as the same floats: l_u and l_f exactly.
  for (const auto& node : j["nodes"]) {
    if (node["name"] == "rightLowerArm") CHECK(node["translation"][0].get<float>() == -0.30f);
    if (node["name"] == "rightHand") CHECK(node["translation"][0].get<float>() == -0.25f);
    CHECK(node.count("rotation") == 0);  // identity rest rotations are left out
  }
}

TEST_CASE("glb: a model the writer cannot represent is refused with the item and the value") {
  assets::Model m = test::shippedModel();
  m.name = "broken";
  const assets::GltfWriteOptions options;
  SUBCASE("attribute count") {
    m.meshes[0].primitives[0].normals.pop_back();
    const auto n = m.meshes[0].primitives[0].positions.size();
    CHECK_THROWS_WITH_AS(assets::encodeGlb(m, options),
                         ("broken: mesh 0 primitive 0 has " + std::to_string(n - 1) + " normals, expected " +
                          std::to_string(n) + " (one per position)")
                             .c_str(),
                         assets::GltfWriteError);
  }
  SUBCASE("index out of range") {
    m.meshes[0].primitives[0].indices[5] = 1000000;
    CHECK_THROWS_WITH_AS(assets::encodeGlb(m, options), doctest::Contains("broken: mesh 0 primitive 0 index 1000000"),
                         assets::GltfWriteError);
  }
  SUBCASE("joint beyond the skin") {
    m.meshes[0].primitives[0].joints0[7].y = 22;
    CHECK_THROWS_WITH_AS(assets::encodeGlb(m, options),
                         "broken: mesh 0 has joint index 22, expected < 22 (the joints of skin 0)", assets::GltfWriteError);
  }
  SUBCASE("textures") {
    m.images.push_back({});
    CHECK_THROWS_WITH_AS(assets::encodeGlb(m, options), doctest::Contains("this writer writes neither"),
                         assets::GltfWriteError);
  }
  SUBCASE("unwritable file") {
    CHECK_THROWS_WITH_AS(assets::writeGlb("/nonexistent-dir/x.glb", test::shippedModel(), options),
                         "cannot open for writing '/nonexistent-dir/x.glb': No such file or directory", std::runtime_error);
  }
}

TEST_CASE("glb: assets/models/human.glb is what its own command regenerates, byte for byte") {
  REQUIRE_MESSAGE(fs::exists(kShipped), kShipped.string());
  const auto shipped = readBytes(kShipped);
  const std::string command = parseGlb(shipped).json["asset"]["generator"].get<std::string>();
  // The README documents the same command.
  std::ifstream readme(fs::path(ARMTRACKER_SOURCE_DIR) / "assets" / "models" / "README.md");
  const std::string readme_text{std::istreambuf_iterator<char>(readme), std::istreambuf_iterator<char>()};
  CHECK(readme_text.find(command + " --out assets/models/human.glb") != std::string::npos);
  REQUIRE(command.rfind("armtracker make-model ", 0) == 0);
  const fs::path out = tempFile("regenerated.glb");
  const Run run = shell(std::string(ARMTRACKER_EXE) + command.substr(std::strlen("armtracker")) + " --out '" + out.string() + "'");
  REQUIRE_MESSAGE(run.status == 0, run.output);
  CHECK(readBytes(out) == shipped);
  fs::remove(out);
}

TEST_CASE("make-model: --help, and bad measurements are a usage error naming the field") {
  const Run help = shell(std::string(ARMTRACKER_EXE) + " make-model --help");
  CHECK(help.status == 0);
  for (const char* option : {"--height M", "--upper-arm M", "--forearm M", "--build slim|average|broad", "--out FILE.glb"}) {
    CAPTURE(option);
    CHECK(help.output.find(option) != std::string::npos);
  }
  const Run listed = shell(std::string(ARMTRACKER_EXE) + " --help");
  CHECK(listed.output.find("make-model") != std::string::npos);
  const Run tall = shell(std::string(ARMTRACKER_EXE) + " make-model --height 2.5 --out /tmp/never.glb");
  CHECK(tall.status == 2);
  CHECK(tall.output.find("HumanParams.height_m = 2.5: expected 1 .. 2.3 m") != std::string::npos);
  const Run build = shell(std::string(ARMTRACKER_EXE) + " make-model --build huge --out /tmp/never.glb");
  CHECK(build.status == 2);
  CHECK(build.output.find("build 'huge': expected slim, average or broad") != std::string::npos);
  const Run arm = shell(std::string(ARMTRACKER_EXE) + " make-model --upper-arm 0.1 --out /tmp/never.glb");
  CHECK(arm.status == 2);
  CHECK(arm.output.find("HumanParams.upper_arm_m = 0.1") != std::string::npos);
  CHECK(!fs::exists("/tmp/never.glb"));
}

TEST_CASE("validator: the Khronos glTF validator finds nothing to report, and does find a broken file") {
  const auto shipped = validatorCounts(kShipped);
  if (!shipped) return;
  CHECK(*shipped == "errors 0 warnings 0 infos 0 hints 0");
  // Another body: short, slim, measured arms.
  model::HumanParams p;
  p.height_m = 1.52;
  p.build = model::Build::kSlim;
  p.upper_arm_m = 0.27;
  p.forearm_m = 0.22;
  const fs::path variant = tempFile("variant.glb");
  assets::writeGlb(variant, model::makeHumanModel(p), {});
  CHECK(*validatorCounts(variant) == "errors 0 warnings 0 infos 0 hints 0");
  // The check can fail: weights that do not sum to 1 are an error to the validator.
  assets::Model broken = test::shippedModel();
  broken.meshes[0].primitives[0].weights0[0] = glm::vec4(0.5f, 0.2f, 0.0f, 0.0f);
  assets::writeGlb(variant, broken, {});
  CHECK(validatorCounts(variant)->rfind("errors 0 ", 0) != 0);
  fs::remove(variant);
}
