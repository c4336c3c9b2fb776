#include "armtracker/ui/imgui_layer.hpp"

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <cstdio>
#include <filesystem>

#include "armtracker/gfx/gl.hpp"
#include "armtracker/gfx/window.hpp"

namespace armtracker::ui {

namespace {

void createContext() {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini next to wherever the viewer was started
  io.LogFilename = nullptr;
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 0.0f;
  style.Colors[ImGuiCol_WindowBg].w = 1.0f;  // docked beside the view, not over it
}

// The UI font (engine/ui/CMakeLists.txt finds it); empty when the build found none.
const char* uiFontFile() {
#ifdef ARMTRACKER_UI_FONT
  return ARMTRACKER_UI_FONT;
#else
  return "";
#endif
}

}  // namespace

ImGuiLayer::ImGuiLayer() {
  createContext();
  base_style_ = ImGui::GetStyle();
  ImGui_ImplOpenGL3_Init("#version 330");
}

ImGuiLayer::ImGuiLayer(const gfx::Window& window) : window_(true) {
  createContext();
  base_style_ = ImGui::GetStyle();
  ImGui_ImplGlfw_InitForOpenGL(window.handle(), /*install_callbacks=*/true);
  ImGui_ImplOpenGL3_Init("#version 330");
}

void ImGuiLayer::applyTextScale() {
  if (wanted_scale_ == applied_scale_) return;
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  const char* file = uiFontFile();
  static bool said = false;
  if (*file && std::filesystem::exists(file)) {
    io.Fonts->AddFontFromFileTTF(file, 15.0f * wanted_scale_);
    // The patient's view (patient_view.hpp) draws at 40 px and more: a font of its own,
    // rasterised large and drawn at or below its size, stays sharp there.
    io.Fonts->AddFontFromFileTTF(file, kDisplayFontPx);
  } else {
    if (!said) {
      std::fprintf(stderr, "viewer: the UI font %s is missing (apt-get install fonts-dejavu-core); using ImGui's built-in font\n",
                   *file ? file : "DejaVuSans.ttf");
      said = true;
    }
    ImFontConfig config;
    config.SizePixels = 13.0f * wanted_scale_;
    io.Fonts->AddFontDefault(&config);
  }
  ImGui_ImplOpenGL3_DestroyFontsTexture();
  ImGui_ImplOpenGL3_CreateFontsTexture();
  ImGuiStyle& style = ImGui::GetStyle();
  style = base_style_;
  style.ScaleAllSizes(wanted_scale_);
  applied_scale_ = wanted_scale_;
}

ImGuiLayer::~ImGuiLayer() {
  ImGui_ImplOpenGL3_Shutdown();
  if (window_) ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

void ImGuiLayer::beginFrame(int width, int height, double dt_s) {
  ImGui_ImplOpenGL3_NewFrame();  // makes the device objects on the first frame
  applyTextScale();
  ImGuiIO& io = ImGui::GetIO();
  if (window_) {
    ImGui_ImplGlfw_NewFrame();
  } else {
    io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
    io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
    io.DeltaTime = static_cast<float>(dt_s > 0.0 ? dt_s : 1.0 / 60.0);
  }
  ImGui::NewFrame();
}

void ImGuiLayer::endFrame() {
  ImGui::Render();
  // Restored afterwards: the MSAA resolve that follows averages in linear light only with
  // it on, so leaving it off would change the scene's antialiased edges.
  const GLboolean srgb = glIsEnabled(GL_FRAMEBUFFER_SRGB);
  glDisable(GL_FRAMEBUFFER_SRGB);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (srgb) glEnable(GL_FRAMEBUFFER_SRGB);
}

ImFont* displayFont() {
  const ImFontAtlas* atlas = ImGui::GetIO().Fonts;
  return atlas->Fonts.Size > 1 ? atlas->Fonts[1] : nullptr;
}

bool ImGuiLayer::wantsMouse() const { return ImGui::GetIO().WantCaptureMouse; }
bool ImGuiLayer::wantsKeyboard() const { return ImGui::GetIO().WantCaptureKeyboard; }

}  // namespace armtracker::ui
