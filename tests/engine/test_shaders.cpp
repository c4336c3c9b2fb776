// Shader loading: errors name the file and the line a person must fix.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "armtracker/gfx/headless_context.hpp"
#include "armtracker/gfx/shader_program.hpp"
#include "gl_fixture.hpp"

using namespace armtracker::gfx;

TEST_CASE("driver logs are rewritten to FILE:LINE, minus the lines the loader inserted") {
  // Mesa's format (0:LINE(COLUMN)) and NVIDIA's (0(LINE)).
  CHECK(annotateShaderLog("0:12(7): error: `x' undeclared\n", "pbr.frag", 0) == "pbr.frag:12:7: error: `x' undeclared\n");
  CHECK(annotateShaderLog("0:12(7): error: a\n0:14(1): error: b\n", "s.vert", 2) == "s.vert:10:7: error: a\ns.vert:12:1: error: b\n");
  CHECK(annotateShaderLog("0(5) : error C1008: undefined variable \"x\"\n", "f.frag", 0) ==
        "f.frag:5: error C1008: undefined variable \"x\"\n");
  CHECK(annotateShaderLog("no line reference here", "f.frag", 0) == "no line reference here");
}

TEST_CASE("a shader with an error fails with its file and line, a missing file is named") {
  armtracker::test::GlFixture gl;
  const auto dir = std::filesystem::temp_directory_path() / "armtracker_shader_test";
  std::filesystem::create_directories(dir);
  {
    std::ofstream(dir / "ok.vert") << "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n";
    std::ofstream(dir / "broken.frag") << "#version 330 core\nout vec4 o;\n\nvoid main() {\n  o = undeclared_thing;\n}\n";
  }
  // The defines are inserted after #version: the reported line must still be the file's.
  for (const auto& defines : {std::vector<std::string>{}, std::vector<std::string>{"A", "B", "C"}}) {
    try {
      ShaderProgram program(dir / "ok.vert", dir / "broken.frag", defines);
      FAIL("compiling a broken shader did not throw");
    } catch (const GfxError& e) {
      const std::string message = e.what();
      INFO(message);
      CHECK(message.find("broken.frag: compile failed") != std::string::npos);
      CHECK(message.find("broken.frag:5:") != std::string::npos);
    }
  }
  try {
    ShaderProgram program(dir / "ok.vert", dir / "absent.frag");
    FAIL("a missing shader file did not throw");
  } catch (const GfxError& e) {
    CHECK(std::string(e.what()).find("absent.frag: cannot read shader") != std::string::npos);
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("every shipped program compiles and links on this driver") {
  armtracker::test::GlFixture gl;
  const auto dir = shaderDirectory();
  CHECK_NOTHROW(ShaderProgram(dir / "mesh.vert", dir / "pbr.frag"));
  CHECK_NOTHROW(ShaderProgram(dir / "mesh.vert", dir / "shadow.frag", {"SHADOW_PASS"}));
  CHECK_NOTHROW(ShaderProgram(dir / "mesh.vert", dir / "shadow.frag", {"SHADOW_PASS", "SKIN_CAPTURE"}, {"tf_position", "tf_normal"}));
  CHECK_NOTHROW(ShaderProgram(dir / "floor.vert", dir / "floor.frag"));
  CHECK_NOTHROW(ShaderProgram(dir / "line.vert", dir / "line.frag"));
  CHECK_NOTHROW(ShaderProgram(dir / "mesh.vert", dir / "unlit.frag"));
}
