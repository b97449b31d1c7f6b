#include "sim/render/offscreen_renderer.h"

#include <GL/osmesa.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "sim/robot_layout.h"
#include "sim/simulator.h"

namespace forcesim::render {
namespace {

// Room for the model's geoms, MuJoCo's decorations and the overlays.
constexpr int kMaxSceneGeoms = 4000;

// mju_error's default handler exits the process; while a context is made it throws instead.
class ScopedThrowingMujocoErrors {
 public:
  ScopedThrowingMujocoErrors() : previous_(mju_user_error) { mju_user_error = Throw; }
  ~ScopedThrowingMujocoErrors() { mju_user_error = previous_; }
  ScopedThrowingMujocoErrors(const ScopedThrowingMujocoErrors&) = delete;
  ScopedThrowingMujocoErrors& operator=(const ScopedThrowingMujocoErrors&) = delete;

 private:
  static void Throw(const char* message) { throw sim::SimError(std::string("MuJoCo: ") + message); }
  void (*previous_)(const char*);
};

}  // namespace

SceneSnapshot::SceneSnapshot(const mjModel* m) {
  mjv_defaultScene(&scene_);
  mjv_makeScene(m, &scene_, kMaxSceneGeoms);
}

SceneSnapshot::SceneSnapshot(const sim::Simulator& simulator) : SceneSnapshot(simulator.model()) {}

SceneSnapshot::~SceneSnapshot() { mjv_freeScene(&scene_); }

OffscreenRenderer::OffscreenRenderer(const mjModel* m, int width, int height, const CameraSettings& camera)
    : model_(m), width_(width), height_(height) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (!m) throw sim::SimError("OffscreenRenderer: no model");
  if (width <= 0 || height <= 0) throw sim::SimError("OffscreenRenderer: image size " + size + " must be positive");
  const int off_width = m->vis.global.offwidth;
  const int off_height = m->vis.global.offheight;
  if (width > off_width || height > off_height) {
    throw sim::SimError("OffscreenRenderer: image size " + size + " exceeds the model's offscreen buffer " +
                        std::to_string(off_width) + "x" + std::to_string(off_height) +
                        "; raise <visual><global offwidth=\"" + std::to_string(std::max(width, off_width)) +
                        "\" offheight=\"" + std::to_string(std::max(height, off_height)) + "\"/> in the scene");
  }

  mjv_defaultOption(&option_);
  mjv_defaultCamera(&camera_);
  mjr_defaultContext(&context_);
  // Visual geoms (group 2) and below; collision geoms (3) and sites (4) stay hidden.
  for (int g = 0; g < mjNGROUP; ++g) {
    option_.geomgroup[g] = g <= 2;
    option_.sitegroup[g] = 0;
  }
  SetCamera(camera);

  try {
    gl_context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 8, nullptr);
    if (!gl_context_) throw sim::SimError("OffscreenRenderer: OSMesaCreateContextExt failed");
    gl_buffer_.assign(static_cast<size_t>(width) * height * 4, 0);
    if (!OSMesaMakeCurrent(gl_context_, gl_buffer_.data(), GL_UNSIGNED_BYTE, width, height))
      throw sim::SimError("OffscreenRenderer: OSMesaMakeCurrent failed for " + size);

    own_snapshot_ = std::make_unique<SceneSnapshot>(m);
    {
      ScopedThrowingMujocoErrors throwing;
      mjr_makeContext(m, &context_, mjFONTSCALE_150);
      context_made_ = true;
      mjr_setBuffer(mjFB_OFFSCREEN, &context_);
    }
    if (!context_.offFBO || context_.currentBuffer != mjFB_OFFSCREEN)
      throw sim::SimError("OffscreenRenderer: MuJoCo could not create its offscreen framebuffer (" +
                          std::to_string(off_width) + "x" + std::to_string(off_height) + ")");
  } catch (const sim::SimError& e) {
    Free();
    throw sim::SimError(std::string(e.what()) + " (OSMesa/OpenGL context for a " + size + " renderer)");
  } catch (...) {
    Free();
    throw;
  }

  bottom_up_.assign(static_cast<size_t>(width) * height * 3, 0);
  image_.assign(bottom_up_.size(), 0);
  // the insets' figure: a translucent pane, no legend of its own (the frame's legend names the
  // colours), axes set from the data by DrawInset
  figure_ = std::make_unique<mjvFigure>();
  mjv_defaultFigure(figure_.get());
  figure_->flg_legend = 0;
  figure_->flg_extend = 0;  // DrawInset sets the ranges
  figure_->linewidth = 2;
  figure_->gridsize[0] = figure_->gridsize[1] = 3;
  const float pane[4] = {0.1f, 0.1f, 0.1f, 0.75f};
  for (int k = 0; k < 4; ++k) figure_->figurergba[k] = pane[k];
  figure_->xlabel[0] = '\0';                                                // time: the frame's label says it
  std::snprintf(figure_->yformat, sizeof(figure_->yformat), "%s", "%.3g");  // 250, not 2.5e+02
}

OffscreenRenderer::OffscreenRenderer(const sim::Simulator& simulator, int width, int height,
                                     const CameraSettings& camera)
    : OffscreenRenderer(simulator.model(), width, height, camera) {}

const std::vector<uint8_t>& OffscreenRenderer::Render(const sim::Simulator& simulator,
                                                      const std::vector<ArrowOverlay>& arrows,
                                                      const std::vector<PointOverlay>& points,
                                                      const std::string& label) {
  return Render(simulator.data(), arrows, points, label);
}

OffscreenRenderer::~OffscreenRenderer() { Free(); }

void OffscreenRenderer::Free() {
  // mjr_freeContext deletes GL objects, so its context must be current.
  if (gl_context_ && !MakeCurrent()) context_made_ = false;
  if (context_made_) mjr_freeContext(&context_);
  context_made_ = false;
  own_snapshot_.reset();
  if (gl_context_) OSMesaDestroyContext(gl_context_);
  gl_context_ = nullptr;
}

bool OffscreenRenderer::MakeCurrent() {
  if (OSMesaGetCurrentContext() == gl_context_) return true;
  return OSMesaMakeCurrent(gl_context_, gl_buffer_.data(), GL_UNSIGNED_BYTE, width_, height_);
}

void OffscreenRenderer::SetCamera(const CameraSettings& camera) {
  camera_.type = mjCAMERA_FREE;
  camera_.fixedcamid = -1;
  camera_.trackbodyid = -1;
  camera_.azimuth = camera.azimuth;
  camera_.elevation = camera.elevation;
  camera_.distance = camera.distance;
  for (int i = 0; i < 3; ++i) camera_.lookat[i] = camera.lookat[i];
}

void OffscreenRenderer::SetTransparentBodies(bool transparent) { option_.flags[mjVIS_TRANSPARENT] = transparent; }

void OffscreenRenderer::SetShadows(bool shadows) { shadows_ = shadows; }

void OffscreenRenderer::AddArrow(mjvScene& scene, const ArrowOverlay& arrow) {
  if (!arrow.from_world.allFinite() || !arrow.vector_world.allFinite() || !std::isfinite(arrow.width)) return;
  // mjv_makeConnector normalises the direction; a zero-length arrow has none.
  if (arrow.vector_world.norm() < 1e-9) return;
  // MuJoCo draws an mjGEOM_ARROW over half of the connector's length (shaft to size/3, head
  // to size/2), so the connector goes twice as far for the tip to land on from + vector.
  const Eigen::Vector3d to = arrow.from_world + 2 * arrow.vector_world;
  mjvGeom* geom = scene.geoms + scene.ngeom;
  mjv_initGeom(geom, mjGEOM_ARROW, nullptr, nullptr, nullptr, arrow.rgba);
  mjv_makeConnector(geom, mjGEOM_ARROW, arrow.width, arrow.from_world.x(), arrow.from_world.y(), arrow.from_world.z(),
                    to.x(), to.y(), to.z());
  geom->category = mjCAT_DECOR;
  ++scene.ngeom;
  if (arrow.label && arrow.label[0] && scene.ngeom < scene.maxgeom) {
    // The text goes on an invisible point at the tip (MuJoCo draws a geom's label at its centre).
    const Eigen::Vector3d tip = arrow.from_world + arrow.vector_world;
    const mjtNum size[3] = {1e-4, 1e-4, 1e-4};
    const mjtNum pos[3] = {tip.x(), tip.y(), tip.z()};
    const float clear[4] = {arrow.rgba[0], arrow.rgba[1], arrow.rgba[2], 0};
    mjvGeom* text = scene.geoms + scene.ngeom;
    mjv_initGeom(text, mjGEOM_SPHERE, size, pos, nullptr, clear);
    std::snprintf(text->label, sizeof(text->label), "%s", arrow.label);
    text->category = mjCAT_DECOR;
    ++scene.ngeom;
  }
}

void OffscreenRenderer::AddPoint(mjvScene& scene, const PointOverlay& point) {
  if (!point.position_world.allFinite() || !std::isfinite(point.radius)) return;
  const mjtNum size[3] = {point.radius, point.radius, point.radius};
  const mjtNum pos[3] = {point.position_world.x(), point.position_world.y(), point.position_world.z()};
  mjvGeom* geom = scene.geoms + scene.ngeom;
  mjv_initGeom(geom, mjGEOM_SPHERE, size, pos, nullptr, point.rgba);
  geom->category = mjCAT_DECOR;
  ++scene.ngeom;
}

void OffscreenRenderer::UpdateScene(const mjData* d, const std::vector<ArrowOverlay>& arrows,
                                    const std::vector<PointOverlay>& points, SceneSnapshot& snapshot) {
  mjvScene& scene = snapshot.scene_;
  // mjv_updateScene places infinite planes around the scene's camera before it updates that
  // camera; updating it first keeps the image from depending on the previous frame's camera.
  mjData* data = const_cast<mjData*>(d);
  mjv_updateCamera(model_, data, &camera_, &scene);
  mjv_updateScene(model_, data, &option_, nullptr, &camera_, mjCAT_ALL, &scene);
  scene.flags[mjRND_SHADOW] = shadows_;
  for (const ArrowOverlay& arrow : arrows) {
    if (scene.ngeom >= scene.maxgeom) break;
    AddArrow(scene, arrow);
  }
  for (const PointOverlay& point : points) {
    if (scene.ngeom >= scene.maxgeom) break;
    AddPoint(scene, point);
  }
}

void OffscreenRenderer::UpdateScene(const sim::Simulator& simulator, const std::vector<ArrowOverlay>& arrows,
                                    const std::vector<PointOverlay>& points, SceneSnapshot& snapshot) {
  UpdateScene(simulator.data(), arrows, points, snapshot);
}

void OffscreenRenderer::DrawInset(const InsetPlot& inset) {
  mjvFigure& f = *figure_;
  std::snprintf(f.title, sizeof(f.title), "%s", inset.title.c_str());
  const int n = std::min(inset.num_points, InsetPlot::kMaxPoints);
  float y_max = 0;
  for (int line = 0; line < 2; ++line)
    for (int i = 0; i < n; ++i)
      if (std::isfinite(inset.y[line][i])) y_max = std::max(y_max, inset.y[line][i]);
  // y from 0 with a little room above the lines; x over the points
  f.range[0][0] = inset.x[0];
  f.range[0][1] = std::max(inset.x[n - 1], inset.x[0] + 1e-3f);
  f.range[1][0] = 0;
  f.range[1][1] = y_max > 0 ? 1.2f * y_max : 1.0f;
  for (int line = 0; line < 2; ++line) {
    std::snprintf(f.linename[line], sizeof(f.linename[line]), "%s", inset.line_names[line].c_str());
    for (int k = 0; k < 3; ++k) f.linergb[line][k] = inset.line_rgb[line][k];
    int points = 0;
    for (int i = 0; i < n; ++i) {
      if (!std::isfinite(inset.y[line][i]) || !std::isfinite(inset.x[i])) continue;
      f.linedata[line][2 * points] = inset.x[i];
      f.linedata[line][2 * points + 1] = inset.y[line][i];
      ++points;
    }
    f.linepnt[line] = points;
  }
  // the top-right corner, mostly over the sky: 0.45 of the width, 0.42 of the height (the
  // context's fonts are MuJoCo's 150 % scale: smaller leaves the plot no room)
  const int w = static_cast<int>(0.45 * width_), h = static_cast<int>(0.42 * height_);
  mjr_figure({width_ - w - 4, height_ - h - 4, w, h}, &f, &context_);
}

const std::vector<uint8_t>& OffscreenRenderer::DrawScene(SceneSnapshot& snapshot) {
  if (!MakeCurrent()) throw sim::SimError("OffscreenRenderer: OSMesaMakeCurrent failed");
  const mjrRect viewport = {0, 0, width_, height_};
  mjr_render(viewport, &snapshot.scene_, &context_);
  if (!snapshot.top_left.empty())
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, snapshot.top_left.c_str(), nullptr, &context_);
  if (!snapshot.bottom_left.empty())
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, viewport, snapshot.bottom_left.c_str(), nullptr, &context_);
  if (snapshot.inset.enabled && snapshot.inset.num_points > 1) DrawInset(snapshot.inset);
  // Tightly packed rows: 3 * width is not a multiple of 4 for every width.
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  mjr_readPixels(bottom_up_.data(), nullptr, viewport, &context_);

  // OpenGL's first row is the bottom one.
  const size_t row_bytes = static_cast<size_t>(width_) * 3;
  for (int row = 0; row < height_; ++row)
    std::memcpy(image_.data() + row * row_bytes, bottom_up_.data() + (height_ - 1 - row) * row_bytes, row_bytes);
  return image_;
}

const std::vector<uint8_t>& OffscreenRenderer::Render(const mjData* d, const std::vector<ArrowOverlay>& arrows,
                                                      const std::vector<PointOverlay>& points,
                                                      const std::string& label) {
  UpdateScene(d, arrows, points, *own_snapshot_);
  own_snapshot_->top_left = label;
  own_snapshot_->bottom_left.clear();
  return DrawScene(*own_snapshot_);
}

}  // namespace forcesim::render