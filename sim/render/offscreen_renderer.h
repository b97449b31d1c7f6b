// Off-screen rendering of a MuJoCo scene (OSMesa, no display needed) with force arrows and
// points drawn on top, for videos and snapshots of the scenarios.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

// OSMesa's context handle (GL/osmesa.h), kept out of this header.
struct osmesa_context;

namespace forcesim::sim {
class Simulator;
}  // namespace forcesim::sim

namespace forcesim::render {

// An arrow drawn on top of the scene, tip at from_world + vector_world; the head is the last
// third of its length and 1.75 times as wide as the shaft (MuJoCo's arrow).
struct ArrowOverlay {
  Eigen::Vector3d from_world = Eigen::Vector3d::Zero();    // tail [m]
  Eigen::Vector3d vector_world = Eigen::Vector3d::Zero();  // direction and length [m] (the caller scales N -> m)
  float rgba[4] = {1, 0, 0, 1};
  double width = 0.008;         // shaft radius [m]
  const char* label = nullptr;  // text drawn at the tip (e.g. "10 N"); must outlive the scene update
};

// A sphere drawn on top of the scene (e.g. a contact point).
struct PointOverlay {
  Eigen::Vector3d position_world = Eigen::Vector3d::Zero();  // [m]
  float rgba[4] = {1, 1, 0, 1};
  double radius = 0.01;  // [m]
};

// A free camera orbiting `lookat`, in MuJoCo's convention.
struct CameraSettings {
  double azimuth = 150;                   // [deg], about world z
  double elevation = -20;                 // [deg], negative looks down
  double distance = 1.6;                  // [m] from lookat
  Eigen::Vector3d lookat{0.05, 0, 0.55};  // [m]
};

// A small plot drawn in the top-right corner of a frame: up to two lines over the same x
// (e.g. an estimate and the truth against time). Fixed arrays, so that filling it allocates
// nothing; points past kMaxPoints are not drawn. NaN values are left out of a line.
struct InsetPlot {
  static constexpr int kMaxPoints = 300;
  bool enabled = false;
  std::string title;  // set once, before the run
  std::string line_names[2];
  float line_rgb[2][3] = {{0, 0, 0}, {0, 0, 0}};
  int num_points = 0;
  float x[kMaxPoints] = {}, y[2][kMaxPoints] = {};
};

// One frame's scene, ready to draw: MuJoCo's geoms of a state with the overlays (filled by
// OffscreenRenderer::UpdateScene, no OpenGL) and the texts to put over it (drawn by DrawScene,
// OpenGL), so that a simulation thread can fill one while a render thread draws another. Made for
// one model; allocates only at construction. Not copyable.
class SceneSnapshot {
 public:
  explicit SceneSnapshot(const mjModel* m);
  explicit SceneSnapshot(const sim::Simulator& simulator);  // the simulator's scene
  ~SceneSnapshot();
  SceneSnapshot(const SceneSnapshot&) = delete;
  SceneSnapshot& operator=(const SceneSnapshot&) = delete;

  std::string top_left;     // e.g. the scenario and the time
  std::string bottom_left;  // e.g. the legend
  InsetPlot inset;          // drawn when enabled, in the top-right corner

 private:
  friend class OffscreenRenderer;
  mjvScene scene_;
};

// Renders a model's state into an RGB image. Owns an OSMesa context, which Render() makes
// current on the calling thread; several renderers may be alive, created and destroyed in
// turn. Shows geom groups 0, 1, 2 (the models' visual geoms), hides collision geoms (group 3)
// and sites (group 4). Not copyable; not thread-safe.
class OffscreenRenderer {
 public:
  // `m` must outlive the renderer. width, height [pixels] must be positive and within the
  // model's <visual><global offwidth offheight>. Throws SimError when the size does not fit
  // (naming the offwidth/offheight values to raise) or when the OSMesa or MuJoCo rendering
  // context cannot be created.
  OffscreenRenderer(const mjModel* m, int width, int height, const CameraSettings& camera = {});
  // The simulator's scene (the simulator must outlive the renderer).
  OffscreenRenderer(const sim::Simulator& simulator, int width, int height, const CameraSettings& camera = {});
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Used by the next Render().
  void SetCamera(const CameraSettings& camera);
  // See-through bodies (MuJoCo's mjVIS_TRANSPARENT), so that force arrows inside limbs show.
  void SetTransparentBodies(bool transparent);

  // Cast shadows (MuJoCo's mjRND_SHADOW, on by default): with llvmpipe they halve the frame rate.
  void SetShadows(bool shadows);

  // The two halves of Render(), for a render thread: UpdateScene reads the state and the
  // overlays into `snapshot` (MuJoCo's mjv_updateScene: no OpenGL, any thread, the renderer's
  // camera and options); DrawScene draws a filled snapshot with its texts and returns the image
  // like Render(), on the thread that created the renderer (its OpenGL context is current there).
  void UpdateScene(const mjData* d, const std::vector<ArrowOverlay>& arrows, const std::vector<PointOverlay>& points,
                   SceneSnapshot& snapshot);
  void UpdateScene(const sim::Simulator& simulator, const std::vector<ArrowOverlay>& arrows,
                   const std::vector<PointOverlay>& points, SceneSnapshot& snapshot);
  const std::vector<uint8_t>& DrawScene(SceneSnapshot& snapshot);

  // Renders the state in `d` (positions from mj_forward or a step) with the overlays and, when
  // not empty, `label` in the top-left corner. Arrows of zero or non-finite length and
  // non-finite points are skipped, as are overlays that no longer fit in the scene's geom
  // buffer. Returns width() * height() * 3 RGB bytes, rows top-down; the reference stays valid
  // until the next Render() or the destruction. Allocates nothing after construction.
  // `d` is not modified (MuJoCo's scene update takes a non-const pointer; it only borrows and
  // returns the data's scratch stack). Throws SimError when the OSMesa context cannot be made
  // current.
  const std::vector<uint8_t>& Render(const mjData* d, const std::vector<ArrowOverlay>& arrows = {},
                                     const std::vector<PointOverlay>& points = {}, const std::string& label = "");

  // The simulator's current state.
  const std::vector<uint8_t>& Render(const sim::Simulator& simulator, const std::vector<ArrowOverlay>& arrows = {},
                                     const std::vector<PointOverlay>& points = {}, const std::string& label = "");

  int width() const { return width_; }    // [pixels]
  int height() const { return height_; }  // [pixels]

 private:
  bool MakeCurrent();  // false when OSMesa refuses
  void Free();
  static void AddArrow(mjvScene& scene, const ArrowOverlay& arrow);
  static void AddPoint(mjvScene& scene, const PointOverlay& point);
  void DrawInset(const InsetPlot& inset);

  const mjModel* model_;
  int width_;
  int height_;
  osmesa_context* gl_context_ = nullptr;
  std::vector<uint8_t> gl_buffer_;               // OSMesa's window buffer (RGBA); drawing goes to MuJoCo's FBO
  std::unique_ptr<SceneSnapshot> own_snapshot_;  // Render()'s
  mjvOption option_;
  bool shadows_ = true;
  mjvCamera camera_;
  mjrContext context_;
  bool context_made_ = false;
  std::unique_ptr<mjvFigure> figure_;  // the insets' (0.8 MB: MuJoCo's fixed line buffers)
  std::vector<uint8_t> bottom_up_;     // what mjr_readPixels gives
  std::vector<uint8_t> image_;         // top-down
};

}  // namespace forcesim::render