// loadGltfFromMemory: the loader's in-memory entry (the fuzzer's way in) gives what loadGltf
// gives for the same bytes, resolves external buffers against the directory it is told, and
// names the caller's name in errors.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "armtracker/assets/gltf_loader.hpp"
#include "gltf_fixture.hpp"

using namespace armtracker;
using armtracker::test::GltfFixture;

namespace {

std::vector<unsigned char> bytesOf(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST_CASE("loader: loadGltfFromMemory gives loadGltf's model for .glb and for .gltf with an external buffer") {
  const GltfFixture f = test::skinnedQuad();
  const std::filesystem::path glb = test::writeBytes("memory_quad.glb", test::glbBytes(f));
  test::writeBytes("memory_quad.bin", f.bin);
  GltfFixture external = f;
  external.json["buffers"][0]["uri"] = "memory_quad.bin";
  const std::filesystem::path gltf = test::writeGltf("memory_quad.gltf", external);
  for (const std::filesystem::path& file : {glb, gltf}) {
    CAPTURE(file);
    const assets::Model from_file = assets::loadGltf(file);
    const assets::Model from_memory = assets::loadGltfFromMemory(bytesOf(file), file.filename().string(), file.parent_path());
    CHECK(from_memory.name == from_file.name);
    REQUIRE(from_memory.meshes.size() == from_file.meshes.size());
    CHECK(from_memory.meshes[0].primitives[0].positions == from_file.meshes[0].primitives[0].positions);
    CHECK(from_memory.meshes[0].primitives[0].indices == from_file.meshes[0].primitives[0].indices);
    CHECK(from_memory.nodes.size() == from_file.nodes.size());
    CHECK(from_memory.skins.size() == from_file.skins.size());
  }
  // The external buffer is looked up in base_dir: elsewhere it is missing, and the error says
  // which file the caller meant.
  CHECK_THROWS_WITH_AS(assets::loadGltfFromMemory(bytesOf(gltf), "elsewhere.gltf", "/nonexistent-dir"),
                       doctest::Contains("elsewhere.gltf"), assets::AssetError);
}

TEST_CASE("loader: a URI naming a directory or a device is refused with its name, never read") {
  // Found by fuzz_gltf: an image URI that resolved to the base directory, which tinygltf's own
  // reader took for a file of 2^63 bytes.
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "armtracker-uri-test";
  std::filesystem::create_directories(dir / "sub");
  const auto load = [&](const std::string& json) {
    const std::vector<unsigned char> bytes(json.begin(), json.end());
    return assets::loadGltfFromMemory(bytes, "uri.gltf", dir);
  };
  // Refused up front as not found (tinygltf's own reader gets as far as a failed allocation).
  CHECK_THROWS_WITH_AS(load(R"({"asset":{"version":"2.0"},"buffers":[{"uri":"sub","byteLength":4}]})"),
                       doctest::Contains("uri.gltf: File not found : sub"), assets::AssetError);
  CHECK_THROWS_WITH_AS(load(R"({"asset":{"version":"2.0"},"buffers":[{"uri":"/dev/zero","byteLength":4}]})"),
                       doctest::Contains("uri.gltf: File not found : /dev/zero"), assets::AssetError);
  // An image that cannot be read leaves the image without pixels, which the loader reports.
  CHECK_THROWS_WITH_AS(load(R"({"asset":{"version":"2.0"},"images":[{"uri":"sub"}]})"), doctest::Contains("image 0 (sub)"),
                       assets::AssetError);
  std::filesystem::remove_all(dir);
}
