#include "armtracker/assets/gltf_loader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <span>

#include <tiny_gltf.h>

#include "gltf_accessor.hpp"
#include "gltf_primitive.hpp"
#include "gltf_scene.hpp"

namespace armtracker::assets {

namespace {

// tinygltf's file access for external buffers and images, narrowed: regular files only (a URI
// that names a directory or a device such as /dev/zero is refused, not read: a directory
// "reads" as a file of 2^63 bytes), at most 1 GiB, paths as they are (no ~ expansion), and
// never a write. Found by fuzz_gltf: an image URI that resolved to the base directory.
constexpr std::uintmax_t kMaxExternalFileBytes = std::uintmax_t{1} << 30;

bool regularFileExists(const std::string& path, void*) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

std::string pathAsWritten(const std::string& path, void*) { return path; }

bool readRegularFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void*) {
  const auto fail = [&](const std::string& why) {
    if (err) *err += path + ": " + why + "\n";
    return false;
  };
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return fail("not a regular file");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return fail(ec.message());
  if (size > kMaxExternalFileBytes) return fail("larger than 1 GiB");
  std::ifstream in(path, std::ios::binary);
  out->resize(static_cast<std::size_t>(size));
  if (!in.read(reinterpret_cast<char*>(out->data()), static_cast<std::streamsize>(size))) return fail("cannot be read");
  return true;
}

bool refuseWrite(std::string* err, const std::string& path, const std::vector<unsigned char>&, void*) {
  if (err) *err += path + ": the loader writes no files\n";
  return false;
}

std::vector<unsigned char> readBytes(const std::filesystem::path& path, const std::string& file) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw AssetError(file + ": cannot open for reading");
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw AssetError(file + ": read error");
  return bytes;
}

std::string trimmed(std::string text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
  return text;
}

void appendLines(const std::string& text, const std::string& file, std::vector<std::string>& out) {
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (!trimmed(line).empty()) out.push_back(file + ": " + trimmed(line));
  }
}

bool isGlb(const std::filesystem::path& path, std::span<const unsigned char> bytes) {
  if (bytes.size() >= 4 && std::equal(bytes.begin(), bytes.begin() + 4, "glTF")) return true;
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".glb";
}

std::string imageName(const tinygltf::Image& image, std::size_t index) {
  std::string name = "image " + std::to_string(index);
  if (!image.name.empty()) name += " '" + image.name + "'";
  if (!image.uri.empty() && image.uri.rfind("data:", 0) != 0) name += " (" + image.uri + ")";
  return name;
}

// tinygltf's stb loader expands to 4 channels (its default); 16-bit PNGs keep 16 bits.
Image convertImage(const tinygltf::Image& source, std::size_t index, const std::string& file) {
  const std::string where = file + ": " + imageName(source, index);
  if (source.image.empty() || source.width <= 0 || source.height <= 0) {
    throw AssetError(where + ": no pixels (the file is missing or not a decodable PNG/JPEG)");
  }
  if (source.component < 1 || source.component > 4 || (source.bits != 8 && source.bits != 16)) {
    throw AssetError(where + ": " + std::to_string(source.component) + " channels of " + std::to_string(source.bits) +
                     " bits, expected 1-4 channels of 8 or 16 bits");
  }
  const auto pixels = static_cast<std::size_t>(source.width) * static_cast<std::size_t>(source.height);
  const auto channels = static_cast<std::size_t>(source.component);
  const std::size_t bytes_per_channel = source.bits == 16 ? 2 : 1;
  if (source.image.size() != pixels * channels * bytes_per_channel) {
    throw AssetError(where + ": " + std::to_string(source.image.size()) + " bytes of pixels for " +
                     std::to_string(source.width) + "x" + std::to_string(source.height) + " pixels");
  }
  Image out;
  const bool data_uri = source.uri.rfind("data:", 0) == 0;
  out.name = !source.name.empty() ? source.name : data_uri ? std::string() : source.uri;
  out.width = source.width;
  out.height = source.height;
  out.rgba8.resize(pixels * 4);
  for (std::size_t p = 0; p < pixels; ++p) {
    const auto channel = [&](std::size_t c) -> std::uint8_t {
      // 16-bit channels are little-endian in tinygltf's buffer; the high byte is the 8-bit value.
      const std::size_t at = (p * channels + c) * bytes_per_channel + (bytes_per_channel - 1);
      return source.image[at];
    };
    std::uint8_t rgba[4];
    if (channels <= 2) {  // grey (+ alpha)
      rgba[0] = rgba[1] = rgba[2] = channel(0);
      rgba[3] = channels == 2 ? channel(1) : 255;
    } else {
      rgba[0] = channel(0);
      rgba[1] = channel(1);
      rgba[2] = channel(2);
      rgba[3] = channels == 4 ? channel(3) : 255;
    }
    std::copy(std::begin(rgba), std::end(rgba), out.rgba8.begin() + static_cast<std::ptrdiff_t>(p * 4));
  }
  return out;
}

int checkedTexture(const tinygltf::Model& gltf, int index, int tex_coord, const std::string& where,
                   std::vector<std::string>& warnings) {
  if (index < 0) return -1;
  if (static_cast<std::size_t>(index) >= gltf.textures.size()) {
    throw AssetError(where + ": texture " + std::to_string(index) + " does not exist (the file has " +
                     std::to_string(gltf.textures.size()) + ")");
  }
  if (tex_coord != 0) warnings.push_back(where + ": uses TEXCOORD_" + std::to_string(tex_coord) + ", read with TEXCOORD_0");
  return index;
}

Material convertMaterial(const tinygltf::Model& gltf, const tinygltf::Material& source, const std::string& where,
                         std::vector<std::string>& warnings) {
  Material out;
  out.name = source.name;
  const auto& pbr = source.pbrMetallicRoughness;
  if (pbr.baseColorFactor.size() != 4 || source.emissiveFactor.size() != 3) {
    throw AssetError(where + ": baseColorFactor needs 4 numbers and emissiveFactor 3");
  }
  for (double v : pbr.baseColorFactor) {
    if (!(v >= 0.0 && v <= 1.0)) throw AssetError(where + ": baseColorFactor component " + std::to_string(v) + " outside [0, 1]");
  }
  out.base_color_factor = glm::vec4(static_cast<float>(pbr.baseColorFactor[0]), static_cast<float>(pbr.baseColorFactor[1]),
                                    static_cast<float>(pbr.baseColorFactor[2]), static_cast<float>(pbr.baseColorFactor[3]));
  for (double v : source.emissiveFactor) {
    if (!(v >= 0.0 && v <= 1.0)) throw AssetError(where + ": emissiveFactor component " + std::to_string(v) + " outside [0, 1]");
  }
  out.emissive_factor = glm::vec3(static_cast<float>(source.emissiveFactor[0]), static_cast<float>(source.emissiveFactor[1]),
                                  static_cast<float>(source.emissiveFactor[2]));
  if (!(pbr.metallicFactor >= 0.0 && pbr.metallicFactor <= 1.0) || !(pbr.roughnessFactor >= 0.0 && pbr.roughnessFactor <= 1.0)) {
    throw AssetError(where + ": metallicFactor " + std::to_string(pbr.metallicFactor) + " / roughnessFactor " +
                     std::to_string(pbr.roughnessFactor) + " outside [0, 1]");
  }
  out.metallic_factor = static_cast<float>(pbr.metallicFactor);
  out.roughness_factor = static_cast<float>(pbr.roughnessFactor);
  out.base_color_texture = checkedTexture(gltf, pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord, where + ": baseColorTexture", warnings);
  out.metallic_roughness_texture = checkedTexture(gltf, pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord,
                                                  where + ": metallicRoughnessTexture", warnings);
  out.normal_texture = checkedTexture(gltf, source.normalTexture.index, source.normalTexture.texCoord, where + ": normalTexture", warnings);
  if (!(std::abs(source.normalTexture.scale) < 1e30)) {
    throw AssetError(where + ": normalTexture.scale " + std::to_string(source.normalTexture.scale) + " is not a usable number");
  }
  out.normal_scale = static_cast<float>(source.normalTexture.scale);
  if (source.alphaMode == "OPAQUE") {
    out.alpha_mode = AlphaMode::kOpaque;
  } else if (source.alphaMode == "MASK") {
    out.alpha_mode = AlphaMode::kMask;
  } else if (source.alphaMode == "BLEND") {
    out.alpha_mode = AlphaMode::kBlend;
  } else {
    throw AssetError(where + ": alphaMode '" + source.alphaMode + "', expected OPAQUE, MASK or BLEND");
  }
  if (!(source.alphaCutoff >= 0.0 && source.alphaCutoff < 1e30)) {
    throw AssetError(where + ": alphaCutoff " + std::to_string(source.alphaCutoff) + ", expected a number >= 0");
  }
  out.alpha_cutoff = static_cast<float>(source.alphaCutoff);
  out.double_sided = source.doubleSided;
  return out;
}

Texture convertTexture(const tinygltf::Model& gltf, const tinygltf::Texture& source, const std::string& where) {
  if (source.source < 0 || static_cast<std::size_t>(source.source) >= gltf.images.size()) {
    throw AssetError(where + ": image " + std::to_string(source.source) + " does not exist (the file has " +
                     std::to_string(gltf.images.size()) + ")");
  }
  Texture out;
  out.image = source.source;
  if (source.sampler >= 0) {
    if (static_cast<std::size_t>(source.sampler) >= gltf.samplers.size()) {
      throw AssetError(where + ": sampler " + std::to_string(source.sampler) + " does not exist (the file has " +
                       std::to_string(gltf.samplers.size()) + ")");
    }
    const tinygltf::Sampler& sampler = gltf.samplers[static_cast<std::size_t>(source.sampler)];
    // glTF §5.26: the allowed GL enums; the renderer hands them to GL as they are.
    const auto check = [&](const char* field, int value, std::initializer_list<int> allowed) {
      if (std::find(allowed.begin(), allowed.end(), value) == allowed.end()) {
        throw AssetError(where + ": sampler " + std::to_string(source.sampler) + ": " + field + " " + std::to_string(value) +
                         " is not a glTF value");
      }
    };
    constexpr int kNearest = 9728, kLinear = 9729;
    constexpr int kClamp = 33071, kMirror = 33648, kRepeat = 10497;
    // −1 = "not given": the Texture defaults stand (glTF lets the client choose).
    if (sampler.magFilter >= 0) {
      check("magFilter", sampler.magFilter, {kNearest, kLinear});
      out.mag_filter = sampler.magFilter;
    }
    if (sampler.minFilter >= 0) {
      check("minFilter", sampler.minFilter, {kNearest, kLinear, 9984, 9985, 9986, 9987});
      out.min_filter = sampler.minFilter;
    }
    check("wrapS", sampler.wrapS, {kClamp, kMirror, kRepeat});
    check("wrapT", sampler.wrapT, {kClamp, kMirror, kRepeat});
    out.wrap_s = sampler.wrapS;
    out.wrap_t = sampler.wrapT;
  }
  return out;
}

}  // namespace

Model loadGltf(const std::filesystem::path& path, LoadReport* report) {
  const std::string file = path.filename().string();
  const std::vector<unsigned char> bytes = readBytes(path, file);
  return loadGltfFromMemory(bytes, file, path.parent_path(), report);
}

Model loadGltfFromMemory(std::span<const unsigned char> bytes, const std::string& file,
                         const std::filesystem::path& base_dir, LoadReport* report) {
  std::vector<std::string> warnings;
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks({&regularFileExists, &pathAsWritten, &readRegularFile, &refuseWrite, nullptr});
  tinygltf::Model gltf;
  std::string error;
  std::string warning;
  if (bytes.size() > std::numeric_limits<unsigned int>::max()) throw AssetError(file + ": larger than 4 GiB");
  bool loaded = false;
  try {
    loaded = isGlb(file, bytes)
                 ? loader.LoadBinaryFromMemory(&gltf, &error, &warning, bytes.data(), static_cast<unsigned int>(bytes.size()),
                                               base_dir.string())
                 : loader.LoadASCIIFromString(&gltf, &error, &warning, reinterpret_cast<const char*>(bytes.data()),
                                              static_cast<unsigned int>(bytes.size()), base_dir.string());
  } catch (const std::exception& e) {
    // tinygltf 2.7 indexes some arrays with .at() on malformed input (measured by fuzzing here).
    throw AssetError(file + ": malformed glTF (tinygltf: " + e.what() + ")");
  }
  if (!loaded) throw AssetError(file + ": " + (trimmed(error).empty() ? std::string("not a glTF 2.0 file") : trimmed(error)));
  appendLines(warning, file, warnings);
  for (const std::string& extension : gltf.extensionsRequired) {
    throw AssetError(file + ": requires extension " + extension + ", which this loader does not support");
  }
  for (const std::string& extension : gltf.extensionsUsed) {
    warnings.push_back(file + ": extension " + extension + " ignored (the file is drawn without it)");
  }

  Model model;
  model.name = file;
  for (std::size_t i = 0; i < gltf.images.size(); ++i) model.images.push_back(convertImage(gltf.images[i], i, file));
  for (std::size_t i = 0; i < gltf.textures.size(); ++i) {
    model.textures.push_back(convertTexture(gltf, gltf.textures[i], file + ": texture " + std::to_string(i)));
  }
  for (std::size_t i = 0; i < gltf.materials.size(); ++i) {
    model.materials.push_back(convertMaterial(gltf, gltf.materials[i], file + ": material " + std::to_string(i), warnings));
  }
  for (std::size_t m = 0; m < gltf.meshes.size(); ++m) {
    Mesh mesh;
    mesh.name = gltf.meshes[m].name;
    for (std::size_t p = 0; p < gltf.meshes[m].primitives.size(); ++p) {
      mesh.primitives.push_back(detail::convertPrimitive(gltf, gltf.meshes[m].primitives[p], file,
                                                         "mesh " + std::to_string(m) + " primitive " + std::to_string(p), warnings));
    }
    model.meshes.push_back(std::move(mesh));
  }
  detail::convertScene(gltf, file, model);
  if (!gltf.animations.empty()) warnings.push_back(file + ": " + std::to_string(gltf.animations.size()) + " animation(s) not read");
  if (report != nullptr) report->warnings = std::move(warnings);
  return model;
}

}  // namespace armtracker::assets
