#include "armtracker/gfx/shader_program.hpp"

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <system_error>
#include <unistd.h>

#ifndef ARMTRACKER_SOURCE_SHADER_DIR
#error "ARMTRACKER_SOURCE_SHADER_DIR must name the source tree's shaders/ directory"
#endif

namespace armtracker::gfx {
namespace {

std::string readShaderFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw GfxError(file.string() + ": cannot read shader: " + std::generic_category().message(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Inserts the defines after the #version line; returns how many lines were inserted.
int insertDefines(std::string& source, const std::vector<std::string>& defines) {
  if (defines.empty()) return 0;
  std::string block;
  for (const auto& d : defines) block += "#define " + d + "\n";
  const auto version = source.find("#version");
  std::size_t at = 0;
  if (version != std::string::npos) {
    const auto eol = source.find('\n', version);
    at = eol == std::string::npos ? source.size() : eol + 1;
  }
  source.insert(at, block);
  return static_cast<int>(defines.size());
}

// A shader's or program's info log (the same two-call dance for both, with their own getters).
std::string infoLog(GLuint object, void (*get_iv)(GLuint, GLenum, GLint*), void (*get_log)(GLuint, GLsizei, GLsizei*, GLchar*)) {
  GLint length = 0;
  get_iv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(length > 1 ? length : 1), '\0');
  get_log(object, length, nullptr, log.data());
  return log.c_str();
}

GlShader compileStage(GLenum stage, const std::filesystem::path& file, const std::vector<std::string>& defines) {
  std::string source = readShaderFile(file);
  const int inserted = insertDefines(source, defines);
  GlShader shader(glCreateShader(stage));
  const char* text = source.c_str();
  glShaderSource(shader.id(), 1, &text, nullptr);
  glCompileShader(shader.id());
  GLint ok = GL_FALSE;
  glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = infoLog(shader.id(), glGetShaderiv, glGetShaderInfoLog);
    throw GfxError(file.string() + ": compile failed:\n" + annotateShaderLog(log, file.string(), inserted));
  }
  return shader;
}

}  // namespace

std::filesystem::path shaderDirectory() {
  if (const char* dir = std::getenv("ARMTRACKER_SHADER_DIR"); dir && *dir) return dir;
  const std::filesystem::path source_dir = ARMTRACKER_SOURCE_SHADER_DIR;
  std::error_code error;
  if (std::filesystem::is_directory(source_dir, error)) return source_dir;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) return exe.parent_path().parent_path() / "shaders";
  return "shaders";
}

std::string annotateShaderLog(const std::string& log, const std::string& file, int inserted_lines) {
  // Mesa: "0:12(7): error: ..."; NVIDIA: "0(12) : error C0000: ...".
  static const std::regex reference(R"((?:^|\n)\s*\d+(?::(\d+)\((\d+)\)|\((\d+)\))\s*:?)");
  std::string out;
  auto begin = log.cbegin();
  std::smatch m;
  while (std::regex_search(begin, log.cend(), m, reference)) {
    out.append(begin, m[0].first);
    const bool mesa = m[1].matched;
    const int line = std::stoi(mesa ? m[1].str() : m[3].str()) - inserted_lines;
    const std::string lead = m[0].str().front() == '\n' ? "\n" : "";
    out += lead + file + ":" + std::to_string(line) + (mesa ? ":" + m[2].str() : std::string()) + ":";
    begin = m[0].second;
  }
  out.append(begin, log.cend());
  return out;
}

ShaderProgram::ShaderProgram(const std::filesystem::path& vertex_file, const std::filesystem::path& fragment_file,
                             const std::vector<std::string>& defines, const std::vector<std::string>& feedback_varyings)
    : vertex_file_(vertex_file), fragment_file_(fragment_file) {
  const GlShader vs = compileStage(GL_VERTEX_SHADER, vertex_file, defines);
  const GlShader fs = compileStage(GL_FRAGMENT_SHADER, fragment_file, defines);
  GlProgram program(glCreateProgram());
  glAttachShader(program.id(), vs.id());
  glAttachShader(program.id(), fs.id());
  if (!feedback_varyings.empty()) {
    std::vector<const char*> names;
    for (const auto& v : feedback_varyings) names.push_back(v.c_str());
    glTransformFeedbackVaryings(program.id(), static_cast<GLsizei>(names.size()), names.data(), GL_INTERLEAVED_ATTRIBS);
  }
  glLinkProgram(program.id());
  GLint ok = GL_FALSE;
  glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = infoLog(program.id(), glGetProgramiv, glGetProgramInfoLog);
    throw GfxError(vertex_file.string() + " + " + fragment_file.string() + ": link failed:\n" + log);
  }
  program_ = std::move(program);
}

std::filesystem::file_time_type ShaderProgram::sourceTime() const {
  std::error_code error;
  auto a = std::filesystem::last_write_time(vertex_file_, error);
  auto b = std::filesystem::last_write_time(fragment_file_, error);
  return a > b ? a : b;
}

}  // namespace armtracker::gfx
