// Off-screen rendering of a MuJoCo scene (OSMesa, no display needed) with force arrows and
// points drawn on top, for videos and snapshots of the scenarios.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

// OSMesa's context handle (GL/osmesa.h), kept out of this header.
struct osmesa_context;

namespace forcesim::sim {

class Simulator;

// An arrow drawn on top of the scene, tip at from_world + vector_world; the head is the last
// third of its length and 1.75 times as wide as the shaft (MuJoCo's arrow).
struct ArrowOverlay {
  Eigen::Vector3d from_world = Eigen::Vector3d::Zero();    // tail [m]
  Eigen::Vector3d vector_world = Eigen::Vector3d::Zero();  // direction and length [m] (the caller scales N -> m)
  float rgba[4] = {1, 0, 0, 1};
  double width = 0.008;  // shaft radius [m]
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
  OffscreenRenderer(const Simulator& simulator, int width, int height, const CameraSettings& camera = {});
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Used by the next Render().
  void SetCamera(const CameraSettings& camera);
  // See-through bodies (MuJoCo's mjVIS_TRANSPARENT), so that force arrows inside limbs show.
  void SetTransparentBodies(bool transparent);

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
  const std::vector<uint8_t>& Render(const Simulator& simulator, const std::vector<ArrowOverlay>& arrows = {},
                                     const std::vector<PointOverlay>& points = {}, const std::string& label = "");

  int width() const { return width_; }    // [pixels]
  int height() const { return height_; }  // [pixels]

 private:
  bool MakeCurrent();  // false when OSMesa refuses
  void Free();
  void AddArrow(const ArrowOverlay& arrow);
  void AddPoint(const PointOverlay& point);

  const mjModel* model_;
  int width_;
  int height_;
  osmesa_context* gl_context_ = nullptr;
  std::vector<uint8_t> gl_buffer_;  // OSMesa's window buffer (RGBA); drawing goes to MuJoCo's FBO
  mjvScene scene_;
  mjvOption option_;
  mjvCamera camera_;
  mjrContext context_;
  bool scene_made_ = false;
  bool context_made_ = false;
  std::vector<uint8_t> bottom_up_;  // what mjr_readPixels gives
  std::vector<uint8_t> image_;      // top-down
};

}  // namespace forcesim::sim
