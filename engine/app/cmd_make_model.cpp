// armtracker make-model: the parametric human (engine/model) written as one .glb.
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "armtracker/assets/gltf_writer.hpp"
#include "armtracker/model/human_model.hpp"
#include "cli_errors.hpp"
#include "commands.hpp"
#include "option_checks.hpp"

namespace armtracker::cli {

namespace {

struct MakeModelArgs {
  model::HumanParams params;  // --height writes it; the arms are set only when given
  std::optional<double> upper_arm_m;
  std::optional<double> forearm_m;
  std::optional<std::string> build;
  std::string out;
};

int runMakeModel(const MakeModelArgs& args) {
  model::HumanParams params = args.params;
  if (args.upper_arm_m) params.upper_arm_m = *args.upper_arm_m;
  if (args.forearm_m) params.forearm_m = *args.forearm_m;
  const auto started = std::chrono::steady_clock::now();
  assets::Model human;
  try {
    if (const auto& build = args.build) params.build = model::parseBuild(*build);
    human = model::makeHumanModel(params);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  assets::GltfWriteOptions options;
  options.generator = model::makeModelCommand(params);
  assets::writeGlb(args.out, human, options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::size_t triangles = 0, vertices = 0;
  for (const auto& prim : human.meshes.at(0).primitives) {
    triangles += prim.indices.size() / 3;
    vertices += prim.positions.size();
  }
  std::fprintf(stderr, "%s: %zu triangles, %zu vertices, %zu joints (%s) in %.2f s\n", args.out.c_str(), triangles, vertices,
               human.skins.at(0).joints.size(), options.generator.c_str(), seconds);
  return 0;
}

}  // namespace

void addMakeModel(CLI::App& app, Commands& commands) {
  auto args = std::make_shared<MakeModelArgs>();
  CLI::App* command = app.add_subcommand("make-model", "generate the skinned human model (.glb) for given body measurements");
  command->footer(
      "Writes a glTF 2.0 binary: a smooth human figure (blended capsules and ellipsoids, polygonised)\n"
      "with a VRM-named humanoid skeleton in T-pose, skin weights, normals and PBR materials; the\n"
      "tracked right arm has its own material. Metres, +Y up, facing +Z.");
  addNumber(*command, "--height", args->params.height_m, "M", "the body's height")->capture_default_str();
  addNumber(*command, "--upper-arm", args->upper_arm_m, "M",
            "the shoulder-elbow joint distance exactly (the tracker's l_u), within 0.6 .. 1.4 x\n"
            "its default, 0.186 x the height");
  addNumber(*command, "--forearm", args->forearm_m, "M",
            "the elbow-wrist joint distance exactly (l_f), within 0.6 .. 1.4 x its default,\n"
            "0.146 x the height");
  command->add_option("--build", args->build, "the figure's build (default average)")->type_name("slim|average|broad");
  command->add_option("--out", args->out, "the model written")->type_name("FILE.glb")->required();
  commands.push_back({command, [args] { return runMakeModel(*args); }});
}

}  // namespace armtracker::cli
