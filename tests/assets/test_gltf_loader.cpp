// glTF loading: the fixture in every container, conversions (strips, fans, flat normals,
// sparse, quantised weights), each class of malformed file with its own message, byte-level
// corruption that must never crash, and the two Khronos sample models.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>

#include "armtracker/assets/gltf_loader.hpp"
#include "armtracker/assets/skinning.hpp"
#include "gltf_fixture.hpp"

using namespace armtracker;
using armtracker::test::GltfFixture;

namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string brokenGltfError(const std::string& name, GltfFixture f) { return test::loadError(test::writeGltf(name, std::move(f))); }

}  // namespace

TEST_CASE("loader: the skinned quad reads the same from .gltf (embedded), .gltf + .bin and .glb") {
  GltfFixture f = test::skinnedQuad();
  const auto embedded = assets::loadGltf(test::writeGltf("quad.gltf", f));
  test::writeBytes("quad_external.bin", f.bin);
  GltfFixture external = f;
  external.json["buffers"][0]["uri"] = "quad_external.bin";
  const auto separate = assets::loadGltf(test::writeGltf("quad_external.gltf", external));
  const auto binary = assets::loadGltf(test::writeBytes("quad.glb", test::glbBytes(f)));
  for (const assets::Model* m : {&embedded, &separate, &binary}) {
    REQUIRE(m->nodes.size() == 4);
    CHECK(m->nodes[2].parent == 1);
    CHECK(m->nodes[2].local.translation == glm::vec3(1, 0, 0));
    CHECK(m->scene_roots == std::vector<int>{0});
    REQUIRE(m->meshes.size() == 1);
    const assets::Primitive& p = m->meshes[0].primitives[0];
    CHECK(p.positions[2] == glm::vec3(1, 1, 0));
    CHECK(p.normals[3] == glm::vec3(0, 0, 1));
    CHECK(p.joints0[1] == glm::u16vec4(1, 0, 0, 0));
    CHECK(p.weights0[3] == glm::vec4(0.5f, 0.5f, 0, 0));
    CHECK(p.indices == std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3});
    REQUIRE(m->skins.size() == 1);
    CHECK(m->skins[0].joints == std::vector<int>{1, 2});
    CHECK(m->skins[0].inverse_bind_matrices[1][3] == glm::vec4(-1, 0, 0, 1));
  }
  CHECK(embedded.name == "quad.gltf");
}

TEST_CASE("loader: PBR material, sampler and an embedded PNG decoded to RGBA8") {
  const auto model = assets::loadGltf(test::writeGltf("textured.gltf", test::texturedQuad()));
  REQUIRE(model.images.size() == 1);
  CHECK(model.images[0].name == "red");
  CHECK(model.images[0].width == 1);
  CHECK(model.images[0].rgba8 == std::vector<std::uint8_t>{255, 0, 0, 127});
  REQUIRE(model.textures.size() == 1);
  CHECK(model.textures[0].image == 0);
  CHECK(model.textures[0].mag_filter == 9728);
  CHECK(model.textures[0].min_filter == 9729);
  CHECK(model.textures[0].wrap_s == 33071);
  CHECK(model.textures[0].wrap_t == 10497);  // glTF's default REPEAT
  REQUIRE(model.materials.size() == 1);
  const assets::Material& m = model.materials[0];
  CHECK(m.name == "skin");
  CHECK(m.base_color_factor == glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
  CHECK(m.base_color_texture == 0);
  CHECK(m.metallic_roughness_texture == -1);
  CHECK(m.normal_texture == 0);
  CHECK(m.normal_scale == 0.5f);
  CHECK(m.metallic_factor == doctest::Approx(0.2));
  CHECK(m.roughness_factor == doctest::Approx(0.7));
  CHECK(m.alpha_mode == assets::AlphaMode::kMask);
  CHECK(m.alpha_cutoff == doctest::Approx(0.3));
  CHECK(m.double_sided);
  CHECK(model.meshes[0].primitives[0].material == 0);
  CHECK(model.meshes[0].primitives[0].uv0[2] == glm::vec2(1, 1));

  GltfFixture no_uv = test::texturedQuad();
  no_uv.json["meshes"][0]["primitives"][0]["attributes"].erase("TEXCOORD_0");
  CHECK(contains(brokenGltfError("no_uv.gltf", no_uv), "no_uv.gltf: mesh 0 primitive 0: material 0 is textured but the primitive has no TEXCOORD_0"));

  GltfFixture bad_wrap = test::texturedQuad();
  bad_wrap.json["samplers"][0]["wrapS"] = 1234;
  CHECK(contains(brokenGltfError("bad_wrap.gltf", bad_wrap), "bad_wrap.gltf: texture 0: sampler 0: wrapS 1234 is not a glTF value"));
  GltfFixture bad_alpha = test::texturedQuad();
  bad_alpha.json["materials"][0]["alphaMode"] = "GLASS";
  CHECK(contains(brokenGltfError("bad_alpha.gltf", bad_alpha), "bad_alpha.gltf: material 0: alphaMode 'GLASS', expected OPAQUE, MASK or BLEND"));
}

TEST_CASE("loader: strips and fans become lists, missing indices are filled, missing normals are flat") {
  GltfFixture strip = test::skinnedQuad();
  strip.json["meshes"][0]["primitives"][0]["mode"] = 5;  // strip 0 1 2 0 2 3 → 4 triangles
  const auto from_strip = assets::loadGltf(test::writeGltf("strip.gltf", strip));
  // glTF §3.7.2.1: triangle i is {v_i, v_(i+1+i%2), v_(i+2-i%2)}, so odd ones swap the last two.
  CHECK(from_strip.meshes[0].primitives[0].indices == std::vector<std::uint32_t>{0, 1, 2, 1, 0, 2, 2, 0, 2, 0, 3, 2});

  GltfFixture fan = test::skinnedQuad();
  fan.json["meshes"][0]["primitives"][0]["mode"] = 6;
  fan.json["meshes"][0]["primitives"][0].erase("indices");  // fan 0 1 2 3
  const auto from_fan = assets::loadGltf(test::writeGltf("fan.gltf", fan));
  CHECK(from_fan.meshes[0].primitives[0].indices == std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3});

  GltfFixture flat = test::skinnedQuad();
  flat.json["meshes"][0]["primitives"][0]["attributes"].erase("NORMAL");
  const auto flat_model = assets::loadGltf(test::writeGltf("flat.gltf", flat));
  const assets::Primitive& p = flat_model.meshes[0].primitives[0];
  REQUIRE(p.positions.size() == 6);  // un-indexed: 2 triangles × 3 corners
  CHECK(p.indices == std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5});
  for (const glm::vec3& n : p.normals) CHECK(glm::length(n - glm::vec3(0, 0, 1)) < 1e-6f);  // counter-clockwise from +Z
  CHECK(p.joints0[4] == glm::u16vec4(1, 0, 0, 0));  // corner 4 is vertex 2, on joint1
  CHECK(p.weights0[5] == glm::vec4(0.5f, 0.5f, 0, 0));
}

TEST_CASE("loader: sparse accessors and normalised UNSIGNED_SHORT weights") {
  GltfFixture f = test::skinnedQuad();
  // Sparse: vertex 3's position replaced by (0, 2, 0); indices and values appended to the buffer.
  const std::size_t sparse_at = f.bin.size();
  test::appendBytes(f.bin, {3, 0, 0, 0});  // one UNSIGNED_BYTE index + padding
  test::appendFloats(f.bin, {0, 2, 0});
  // Weights as normalised UNSIGNED_SHORT: vertex 3 gets 32768/65535 and 32767/65535.
  const std::size_t u16_at = f.bin.size();
  test::appendU16(f.bin, {65535, 0, 0, 0, 65535, 0, 0, 0, 65535, 0, 0, 0, 32768, 32767, 0, 0});
  f.json["buffers"][0]["byteLength"] = f.bin.size();
  f.json["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", sparse_at}, {"byteLength", 4}});
  f.json["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", sparse_at + 4}, {"byteLength", 12}});
  f.json["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", u16_at}, {"byteLength", 32}});
  f.json["accessors"][0]["max"] = {1, 2, 0};
  f.json["accessors"][0]["sparse"] = {{"count", 1},
                                      {"indices", {{"bufferView", 6}, {"componentType", 5121}}},
                                      {"values", {{"bufferView", 7}}}};
  f.json["accessors"].push_back({{"bufferView", 8}, {"componentType", 5123}, {"normalized", true}, {"count", 4}, {"type", "VEC4"}});
  f.json["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_0"] = 6;
  assets::LoadReport report;
  const auto model = assets::loadGltf(test::writeGltf("sparse.gltf", f), &report);
  const assets::Primitive& p = model.meshes[0].primitives[0];
  CHECK(p.positions[3] == glm::vec3(0, 2, 0));
  CHECK(p.positions[2] == glm::vec3(1, 1, 0));
  CHECK(std::abs(p.weights0[3].x + p.weights0[3].y - 1.0f) < 1e-6f);  // 65535/65535 exactly, float rounding
  CHECK(report.warnings.empty());
}

TEST_CASE("loader: weights off 1 are renormalised with a warning, all-zero weights are rejected") {
  GltfFixture f = test::skinnedQuad();
  f.putFloat(GltfFixture::kWeights + 3 * 16 + 4, 0.3f);  // vertex 3: 0.5 + 0.3
  assets::LoadReport report;
  const auto model = assets::loadGltf(test::writeGltf("weights.gltf", f), &report);
  const glm::vec4 w = model.meshes[0].primitives[0].weights0[3];
  CHECK(std::abs(w.x - 0.625f) < 1e-6f);  // 0.5 / 0.8
  CHECK(std::abs(w.y - 0.375f) < 1e-6f);
  REQUIRE(report.warnings.size() == 1);
  CHECK(contains(report.warnings[0], "weights.gltf: mesh 0 primitive 0: WEIGHTS_0 renormalised on 1 vertices"));

  f.putFloat(GltfFixture::kWeights + 3 * 16, 0.0f);
  f.putFloat(GltfFixture::kWeights + 3 * 16 + 4, 0.0f);
  CHECK(contains(brokenGltfError("zero_weights.gltf", f), "zero_weights.gltf: mesh 0 primitive 0: WEIGHTS_0 of vertex 3 are all zero"));
}

TEST_CASE("loader: each malformed file fails with a message naming the file and the item") {
  struct Case {
    std::string file;
    std::function<void(GltfFixture&)> breakIt;
    const char* message;
  };
  const Case cases[] = {
      {"accessor_offset.gltf", [](GltfFixture& f) { f.json["accessors"][0]["byteOffset"] = 40; },
       "accessor_offset.gltf: mesh 0 primitive 0: POSITION: accessor 0: 4 elements of 12 bytes, stride 12, from byte offset 40 overrun its buffer view of 48 bytes"},
      {"view_outside_buffer.gltf", [](GltfFixture& f) { f.json["bufferViews"][5]["byteLength"] = 4096; },
       "view_outside_buffer.gltf: skin 0 'skin': inverseBindMatrices: accessor 5: bufferView 5: bytes [192, 4288) outside buffer 0 of 320 bytes"},
      {"no_view.gltf", [](GltfFixture& f) { f.json["accessors"][1]["bufferView"] = 42; },
       "no_view.gltf: mesh 0 primitive 0: NORMAL: accessor 1: bufferView 42 does not exist"},
      {"index_range.gltf", [](GltfFixture& f) { f.bin[GltfFixture::kIndices + 2] = 9; },
       "index_range.gltf: mesh 0 primitive 0: index 9 at position 1 >= vertex count 4"},
      {"joint_range.gltf", [](GltfFixture& f) { f.bin[GltfFixture::kJoints + 4] = 23; },
       "joint_range.gltf: mesh 0 primitive 0: JOINTS_0 index 23 >= skin 'skin' joint count 2"},
      {"cycle.gltf",
       [](GltfFixture& f) {
         f.json["nodes"][0]["children"] = {3};
         f.json["nodes"][2]["children"] = {1};
       },
       "cycle.gltf: node 1 'joint0' is in a cycle of node children"},
      {"two_parents.gltf", [](GltfFixture& f) { f.json["nodes"][3]["children"] = {2}; },
       "two_parents.gltf: node 2 'joint1' has several parents (node 1 'joint0' and node 3 'quad')"},
      {"bad_child.gltf", [](GltfFixture& f) { f.json["nodes"][1]["children"] = {7}; },
       "bad_child.gltf: node 1 'joint0': child 7 does not exist (the file has 4 nodes)"},
      {"missing_buffer.gltf", [](GltfFixture& f) { f.json["buffers"][0]["uri"] = "no_such_file.bin"; }, "no_such_file.bin"},
      {"lines.gltf", [](GltfFixture& f) { f.json["meshes"][0]["primitives"][0]["mode"] = 1; },
       "lines.gltf: mesh 0 primitive 0: mode LINES (1) is not supported"},
      {"nan.gltf", [](GltfFixture& f) { f.putFloat(GltfFixture::kPositions + 4, std::numeric_limits<float>::quiet_NaN()); },
       "nan.gltf: mesh 0 primitive 0: POSITION: accessor 0: element 0 component 1 is not finite"},
      {"positions_as_ints.gltf", [](GltfFixture& f) { f.json["accessors"][0]["componentType"] = 5123; },
       "positions_as_ints.gltf: mesh 0 primitive 0: POSITION: accessor 0: component type UNSIGNED_SHORT (5123), expected FLOAT"},
      {"draco.gltf",
       [](GltfFixture& f) {
         f.json["extensionsUsed"] = {"KHR_draco_mesh_compression"};
         f.json["extensionsRequired"] = {"KHR_draco_mesh_compression"};
       },
       "draco.gltf: requires extension KHR_draco_mesh_compression, which this loader does not support"},
      {"missing_image.gltf",
       [](GltfFixture& f) {
         f.json["images"] = {{{"uri", "missing.png"}}};
         f.json["textures"] = {{{"source", 0}}};
       },
       "missing_image.gltf: image 0 (missing.png): no pixels"},
      {"bad_texture.gltf", [](GltfFixture& f) { f.json["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 3}}}}}}}; },
       "bad_texture.gltf: material 0: baseColorTexture: texture 3 does not exist (the file has 0)"},
      {"short_ibm.gltf", [](GltfFixture& f) { f.json["accessors"][5]["count"] = 1; },
       "short_ibm.gltf: skin 0 'skin': 1 inverse bind matrices for 2 joints"},
      {"shear.gltf", [](GltfFixture& f) { f.json["nodes"][0]["matrix"] = {1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; },
       "shear.gltf: node 0 'root': matrix is not translation·rotation·scale"},
      {"count_mismatch.gltf", [](GltfFixture& f) { f.json["accessors"][1]["count"] = 3; },
       "count_mismatch.gltf: mesh 0 primitive 0: NORMAL has 3 elements, POSITION 4"},
      {"huge_translation.gltf", [](GltfFixture& f) { f.json["nodes"][2]["translation"] = {1e300, 0, 0}; },
       "huge_translation.gltf: node 2 'joint1': transform has a non-finite or out-of-range number"},
      {"deep.gltf",
       [](GltfFixture& f) {
         // A chain of 1000 more nodes under joint1 (root, joint0, joint1 are levels 1-3).
         std::size_t parent = 2;
         for (int k = 0; k < 1000; ++k) {
           const std::size_t link = f.json["nodes"].size();
           f.json["nodes"][parent]["children"] = {link};
           f.json["nodes"].push_back({{"name", "link"}});
           parent = link;
         }
       },
       "deep.gltf: node 1001 'link' is nested 1001 levels deep, more than 1000"},
      {"weights_alone.gltf", [](GltfFixture& f) { f.json["meshes"][0]["primitives"][0]["attributes"].erase("JOINTS_0"); },
       "weights_alone.gltf: mesh 0 primitive 0: has WEIGHTS_0 without JOINTS_0"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.file);
    GltfFixture f = test::skinnedQuad();
    c.breakIt(f);
    const std::string message = brokenGltfError(c.file, f);
    CHECK_MESSAGE(contains(message, c.message), message);
  }
}

TEST_CASE("loader: an optional extension is ignored with a warning") {
  GltfFixture f = test::skinnedQuad();
  f.json["extensionsUsed"] = {"KHR_materials_sheen"};
  assets::LoadReport report;
  (void)assets::loadGltf(test::writeGltf("sheen.gltf", f), &report);
  REQUIRE(report.warnings.size() == 1);
  CHECK(report.warnings[0] == "sheen.gltf: extension KHR_materials_sheen ignored (the file is drawn without it)");
}

TEST_CASE("loader: broken .glb containers fail with tinygltf's reason, prefixed by the file") {
  const std::vector<std::uint8_t> good = test::glbBytes(test::skinnedQuad());
  std::vector<std::uint8_t> magic = good;
  magic[0] = 'x';
  const std::string magic_error = test::loadError(test::writeBytes("magic.glb", magic));
  CHECK_MESSAGE(contains(magic_error, "magic.glb: "), magic_error);
  CHECK_MESSAGE(contains(magic_error, "magic"), magic_error);

  std::vector<std::uint8_t> length = good;
  length[8] = static_cast<std::uint8_t>(length[8] + 64);  // header length beyond the file
  const std::string length_error = test::loadError(test::writeBytes("length.glb", length));
  CHECK_MESSAGE(contains(length_error, "length.glb: "), length_error);

  const std::vector<std::uint8_t> truncated(good.begin(), good.begin() + 40);
  const std::string truncated_error = test::loadError(test::writeBytes("truncated.glb", truncated));
  CHECK_MESSAGE(contains(truncated_error, "truncated.glb: "), truncated_error);

  CHECK(contains(test::loadError(test::outputPath("does_not_exist.glb")), "does_not_exist.glb: cannot open for reading"));

  // Found by fuzzing: a zero-length GLB buffer makes tinygltf 2.7 throw std::out_of_range.
  GltfFixture empty_buffer = test::skinnedQuad();
  empty_buffer.json["buffers"][0]["byteLength"] = 0;
  const std::string empty_error = test::loadError(test::writeBytes("empty_buffer.glb", test::glbBytes(empty_buffer)));
  CHECK_MESSAGE(contains(empty_error, "empty_buffer.glb: malformed glTF (tinygltf: "), empty_error);
}

TEST_CASE("loader: random byte corruption of a .glb loads or throws AssetError, never crashes") {
  const std::vector<std::uint8_t> good = test::glbBytes(test::skinnedQuad());
  std::mt19937 rng(20261213);  // fixed seed
  std::uniform_int_distribution<std::size_t> byte_at(0, good.size() - 1);
  std::uniform_int_distribution<int> value(0, 255);
  int rejected = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<std::uint8_t> bytes = good;
    for (int k = 0; k < 3; ++k) bytes[byte_at(rng)] = static_cast<std::uint8_t>(value(rng));
    try {
      (void)assets::loadGltf(test::writeBytes("fuzz.glb", bytes));
    } catch (const assets::AssetError&) {
      ++rejected;
    }
  }
  MESSAGE("seed 20261213: " << rejected << " of 300 corrupted files rejected");
  CHECK(rejected > 0);  // JSON-breaking corruptions exist among 300 (the JSON is most of the file)
}

namespace {

struct SampleFacts {
  std::string name;
  std::size_t nodes;
  std::size_t joints;
  std::size_t vertices;
  float height_m;
};

}  // namespace

TEST_CASE("loader: the Khronos sample models (README counts, weights, height after the scene transforms)") {
  for (const SampleFacts& s : {SampleFacts{"RiggedFigure", 22, 19, 370, 1.45f}, SampleFacts{"CesiumMan", 22, 19, 3273, 1.51f}}) {
    CAPTURE(s.name);
    const auto path = test::sampleModel(s.name);
    if (path.empty()) {
      MESSAGE("skipped: no " << s.name << " at " << ARMTRACKER_SHARED_DIR << "/data/models");
      continue;
    }
    assets::LoadReport report;
    const assets::Model model = assets::loadGltf(path, &report);
    for (const auto& w : report.warnings) MESSAGE(w);
    CHECK(model.nodes.size() == s.nodes);
    REQUIRE(model.skins.size() == 1);
    CHECK(model.skins[0].joints.size() == s.joints);
    std::size_t vertices = 0;
    for (const auto& mesh : model.meshes) {
      for (const auto& p : mesh.primitives) {
        vertices += p.positions.size();
        for (const glm::vec4& w : p.weights0) CHECK(std::abs(w.x + w.y + w.z + w.w - 1.0f) <= assets::kWeightSumTolerance);
      }
    }
    CHECK(vertices == s.vertices);
    // Height of the skinned mesh in its rest pose, in model space (+Y up after Z_UP).
    const auto global = model.globalTransforms(model.restPose());
    float low = INFINITY;
    float high = -INFINITY;
    for (const auto& node : model.nodes) {
      if (node.skin < 0) continue;
      const auto joints = assets::jointMatrices(model, node.skin, global);
      for (const auto& p : model.meshes[static_cast<std::size_t>(node.mesh)].primitives) {
        for (const glm::vec3& v : assets::skinPrimitive(p, joints).positions) {
          low = std::min(low, v.y);
          high = std::max(high, v.y);
        }
      }
    }
    MESSAGE(s.name << " height " << high - low << " m, from y = " << low);
    CHECK(std::abs((high - low) - s.height_m) < 0.02f);  // README gives the height to 1 cm
  }
  if (const auto path = test::sampleModel("CesiumMan"); !path.empty()) {
    const assets::Model model = assets::loadGltf(path);
    REQUIRE(model.images.size() == 1);
    CHECK(model.images[0].rgba8.size() == static_cast<std::size_t>(model.images[0].width) * static_cast<std::size_t>(model.images[0].height) * 4);
    CHECK(model.images[0].width > 0);
    REQUIRE(model.materials.size() == 1);
    CHECK(model.materials[0].base_color_texture == 0);
    CHECK(model.textures[0].image == 0);
  }
}
