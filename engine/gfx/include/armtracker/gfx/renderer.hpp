#pragma once
// The scene renderer: the posed glTF model (GPU skinning, PBR), a floor grid, the key light's
// shadows, fading trails and a sensor-axes gizmo. It draws into a RenderTarget, headless or
// under a window (which shows the resolved target), so window and EGL share every pixel of it.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "armtracker/assets/model.hpp"
#include "armtracker/gfx/camera.hpp"
#include "armtracker/gfx/gl_handles.hpp"
#include "armtracker/gfx/gpu_model.hpp"
#include "armtracker/gfx/render_target.hpp"
#include "armtracker/gfx/shader_program.hpp"

namespace armtracker::gfx {

// A path drawn as a camera-facing ribbon whose opacity falls with age (the paper's Fig. 9:
// elbow and wrist paths).
struct Trail {
  std::vector<glm::vec3> points_world;  // oldest first
  std::vector<float> age_s;             // one per point
  glm::vec3 color{1.0f};                // linear RGB
  float width_m = 0.008f;
  float fade_s = 4.0f;                  // age at which a point has faded out
};

// A marker drawn as a camera-facing disc, depth-tested with the trails: exercise targets and
// the nearest point of an exercise path (tracker/exercise/session.hpp's overlay).
struct Marker {
  glm::vec3 position_world{0.0f};
  float radius_m = 0.05f;
  glm::vec4 color{1.0f};  // linear RGB + opacity
};

// A translucent fan from an apex to an arc, drawn over the figure (not depth-tested, like the
// gizmo) so that it shows where the arm hides it: the heading uncertainty at the elbow
// (view/arm_view.hpp). The fill is faint; the arc and the two radii are drawn as ribbons.
struct Fan {
  glm::vec3 apex_world{0.0f};
  std::vector<glm::vec3> arc_world;  // in order from one edge to the other; ≥ 2 points
  glm::vec4 fill_color{1.0f};        // linear RGB + opacity
  glm::vec4 edge_color{1.0f};
  float edge_width_m = 0.004f;
};

struct SceneLights {
  glm::vec3 key_direction = glm::normalize(glm::vec3(0.45f, 0.85f, 0.55f));  // toward the light
  glm::vec3 key_color{1.9f, 1.8f, 1.7f};
  glm::vec3 fill_direction = glm::normalize(glm::vec3(-0.6f, 0.35f, 0.7f));
  glm::vec3 fill_color{0.35f, 0.4f, 0.5f};
  glm::vec3 sky_color{0.16f, 0.18f, 0.22f};
  glm::vec3 ground_color{0.1f, 0.09f, 0.08f};
  glm::vec3 background{0.035f, 0.04f, 0.05f};
  float exposure = 0.9f;  // before the filmic curve in pbr.frag / floor.frag
};

struct FrameScene {
  const assets::Model* model = nullptr;  // CPU side: materials
  const GpuModel* gpu_model = nullptr;
  glm::mat4 world_from_model{1.0f};
  std::vector<glm::mat4> node_globals;                // model_from_node of the posed model
  std::vector<std::vector<glm::mat4>> joint_matrices;  // per skin: model_from_joint * inverse bind
  // Per skin, per joint: how much a vertex bound to that joint is highlighted, in [0, 1]; a
  // skin with no entry (or fewer entries than joints) has none on the missing joints. pbr.frag
  // sums a vertex's skin weights times these and shows highlight_color where the sum passes
  // 0.8 (the tracked arm: view/arm_view.hpp).
  std::vector<std::vector<float>> joint_highlight;
  // Linear RGB, in place of the base colour: a saturated orange that reads at a glance against
  // skin, the floor and the grey background.
  glm::vec3 highlight_color{0.95f, 0.30f, 0.04f};
  std::vector<Trail> trails;
  std::vector<Marker> markers;
  std::vector<Fan> fans;
  std::optional<glm::mat4> gizmo_world_from_sensor;  // sensor axes (x red, y green, z blue)
  float gizmo_length_m = 0.12f;
  float floor_height_m = 0.0f;
  OrbitCamera camera;
  SceneLights lights;
};

enum class ShadingMode { kFull, kUnlitBaseline };

class Renderer {
 public:
  // Throws GfxError (an incomplete framebuffer, a shader that does not load); the GL objects
  // made by then are freed by their handles. The programs load last, after every object, so
  // a bad shader directory fails it there (tests/engine/test_gl_handles.cpp).
  explicit Renderer(std::filesystem::path shader_dir = shaderDirectory());
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Binds the target and draws into its multisampled buffers.
  void draw(const FrameScene& scene, const RenderTarget& target, ShadingMode mode = ShadingMode::kFull);
  // Resolves what draw() just drew into `target`, the same pixels as target.resolve() for a
  // fraction of the work: over an unchanged cached background, only this frame's rectangle
  // (the figure's skinning bounds, the shadow footprint, the trails, all projected) and the
  // previous frame's, which the background takes back. Anything drawn into the target after
  // draw() (a UI layer) needs target.resolve() instead.
  void resolve(const RenderTarget& target);
  // The rectangle resolve() will resolve for the last frame; none: all of it.
  std::optional<PixelRect> lastDrawnRegion() const {
    return last_frame_.over_background && !last_frame_.background_redrawn ? last_frame_.region : std::nullopt;
  }
  // Re-reads the shaders if a file changed; on an error keeps the old programs and returns
  // the message (the window shows it), else an empty string.
  std::string reloadIfChanged();

 private:
  struct Programs {
    ShaderProgram mesh, shadow, floor, line, unlit;
  };
  Programs loadPrograms() const;
  void drawModel(const FrameScene& scene, const ShaderProgram& program, const glm::mat4& clip_from_world, bool depth_only);
  void drawShadowMap(const FrameScene& scene, const glm::mat4& light_clip_from_world);
  // Appends points whose hull holds the posed figure (GpuPrimitive::skin_bounds, rigid meshes'
  // boxes); false where no such bound exists.
  bool addFigureBounds(const FrameScene& scene, std::vector<glm::vec3>& points_world) const;
  void drawRibbons(const FrameScene& scene, const glm::mat4& clip_from_world);
  // The whole floor unshadowed (the cached background), only where the figure's shadow can
  // fall with its shadow (over that background; shadow_footprint.hpp), or the whole of it
  // shadowed and depth-tested (seen from below, where it hides the figure).
  enum class FloorPass { kBackground, kShadowFootprint, kDepthTested };
  // The key light's shadow map: its box, and the casters it was fitted to (each point with
  // its flesh margin, x and y in the light's view) for the floor's shadow footprint.
  struct KeyLight {
    glm::mat4 clip_from_world{1.0f};
    glm::mat4 world_from_view{1.0f};
    std::vector<glm::vec2> casters_view_xy;
  };
  KeyLight keyLight(const FrameScene& scene) const;
  void drawFloor(const FrameScene& scene, const glm::mat4& clip_from_world, const KeyLight& light, FloorPass pass);
  void drawBackground(const FrameScene& scene, const RenderTarget& target, const glm::mat4& clip_from_world,
                      const KeyLight& light);

  // What the cached background (clear colour + unshadowed floor) was drawn for: any change
  // redraws it. Compared bit for bit; a still camera gives the very same floats.
  struct BackgroundKey {
    int width = 0, height = 0, samples = 0;
    glm::mat4 clip_from_world{0.0f};
    glm::vec3 eye{0.0f}, target{0.0f};
    float floor_height_m = 0.0f;
    SceneLights lights;
    bool operator==(const BackgroundKey&) const;
  };

  std::filesystem::path shader_dir_;
  Programs programs_;
  std::filesystem::file_time_type shader_time_;
  GlBuffer joints_ubo_;
  GlFramebuffer shadow_fbo_;
  GlTexture shadow_depth_;
  int shadow_size_ = 512;  // 4 mm texels over a standing figure (keyLight): cheap on llvmpipe
  GlVertexArray floor_vao_;
  GlBuffer floor_vbo_;
  GlFramebuffer background_fbo_;
  GlRenderbuffer background_color_;  // multisampled, as the target's colour
  std::uint64_t background_version_ = 0;  // counts redraws
  std::optional<BackgroundKey> background_key_;
  // The last frame draw() drew: into which target, over the cached background or not, and
  // the rectangle it drew in (none: unknown, resolve everything).
  struct LastFrame {
    GLuint target_fbo = 0;  // the target's name, to recognise it (owned by the target)
    int width = 0, height = 0;
    bool over_background = false;
    bool background_redrawn = false;  // then resolving it as well would cost more than it saves
    std::optional<PixelRect> region;
  };
  LastFrame last_frame_;
  // What the last resolve() left in a target's resolved image: the background, except inside
  // `region` (none: not known to be so).
  struct Resolved {
    GLuint target_fbo = 0;
    std::uint64_t resolve_count = 0;  // RenderTarget::resolveCount() just after
    std::uint64_t background_version = 0;
    std::optional<PixelRect> region;
  };
  Resolved resolved_;
  std::vector<glm::vec3> drawn_points_world_;  // this frame's, for last_frame_.region
  GlVertexArray ribbon_vao_;
  GlBuffer ribbon_vbo_;
};

}  // namespace armtracker::gfx
