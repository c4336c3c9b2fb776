#pragma once
// GLSL programs loaded from files at run time (shaders/ in the source tree, one file per
// stage). Compile and link errors throw GfxError naming the file and line as the driver
// reported it ("shaders/pbr.frag:42: error: ..."), so a person can jump to it.
#include <filesystem>
#include <string>
#include <vector>

#include "armtracker/gfx/gl_handles.hpp"

namespace armtracker::gfx {

// Where shaders are read from: $ARMTRACKER_SHADER_DIR when set, else the source tree's
// shaders/ (compiled in), else shaders/ next to the executable's parent directory.
std::filesystem::path shaderDirectory();

class ShaderProgram {
 public:
  ShaderProgram() = default;
  // Compiles and links vertex + fragment files; `defines` become "#define X" lines after the
  // #version line (used to share one vertex stage between passes); `feedback_varyings` are
  // captured by transform feedback, interleaved, in that order.
  ShaderProgram(const std::filesystem::path& vertex_file, const std::filesystem::path& fragment_file,
                const std::vector<std::string>& defines = {}, const std::vector<std::string>& feedback_varyings = {});

  GLuint id() const { return program_.id(); }
  void use() const { glUseProgram(program_.id()); }
  // -1 when the program has no active uniform of that name (setting it is then a no-op).
  GLint uniform(const char* name) const { return glGetUniformLocation(program_.id(), name); }
  // Newest modification time of the stage files, for hot reload.
  std::filesystem::file_time_type sourceTime() const;

 private:
  GlProgram program_;
  std::filesystem::path vertex_file_, fragment_file_;
};

// Rewrites a driver's info log so each "0:LINE(COL)" (Mesa) or "0(LINE)" (NVIDIA) reference
// reads "FILE:LINE", with LINE shifted back over the lines the loader inserted. Exposed for tests.
std::string annotateShaderLog(const std::string& log, const std::string& file, int inserted_lines);

}  // namespace armtracker::gfx
