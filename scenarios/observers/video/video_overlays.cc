#include "scenarios/observers/video/video_overlays.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace forcesim::scenarios::video {
namespace {

// A unit vector across the line of sight: perpendicular to `along` and to the view, or, with
// `along` on the line of sight, the camera's horizontal right.
Eigen::Vector3d Across(const Eigen::Vector3d& along, const Eigen::Vector3d& view) {
  const Eigen::Vector3d side = along.cross(view);
  if (side.norm() > 1e-6 * std::max(along.norm(), 1e-12)) return side.normalized();
  const Eigen::Vector3d right = view.cross(Eigen::Vector3d::UnitZ());
  return right.norm() > 1e-6 ? right.normalized() : Eigen::Vector3d::UnitX();
}

}  // namespace

Eigen::Vector3d CameraForward(double azimuth_deg, double elevation_deg) {
  const double az = azimuth_deg * M_PI / 180, el = elevation_deg * M_PI / 180;
  return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
}

void BuildForceOverlays(const sim::TruthFrame& truth, const sim::RobotLayout& layout,
                        const estimator::EogData* estimate, const session::SimEstimatorMap* map,
                        double newtons_per_meter, const Eigen::Vector3d& view_direction,
                        std::vector<render::ArrowOverlay>& arrows, std::vector<render::PointOverlay>& points) {
  arrows.clear();
  points.clear();
  auto add_arrow = [&](const Eigen::Vector3d& from, const Eigen::Vector3d& force, const float(&rgba)[4]) {
    render::ArrowOverlay a;
    a.from_world = from;
    a.vector_world = force / newtons_per_meter;
    a.width = kArrowWidth;
    std::copy(rgba, rgba + 4, a.rgba);
    arrows.push_back(a);
  };
  // True forces: one arrow per contact point; a pushed link without contacts gets its resultant.
  const float green[4] = {0.1f, 0.85f, 0.2f, 1.0f};
  for (const sim::ContactTruth& c : truth.contacts) add_arrow(c.position_world, c.force_on_link_world, green);
  for (int l = 0; l < layout.num_links(); ++l) {
    const sim::ExternalWrenchTruth& e = truth.external[l];
    const bool has_contact = std::any_of(truth.contacts.begin(), truth.contacts.end(),
                                         [&](const sim::ContactTruth& c) { return c.link == l; });
    if (e.active && !has_contact) add_arrow(e.point_world, e.wrench_at_point_in_world.force, green);
  }
  // Estimated external forces where the skin reports a contact, beside the true ones.
  if (estimate && map) {
    const float orange[4] = {1.0f, 0.5f, 0.0f, 1.0f};
    for (const estimator::SubgraphEstimate& e : estimate->subgraphs) {
      const int sim_link = map->sim_link_of_estimator_link[e.link];
      if (!e.contact || sim_link < 0) continue;
      const Eigen::Matrix3d& R = truth.link_rotation_world[sim_link];
      const Eigen::Vector3d force = R * e.wrench_at_point_in_link.force;
      add_arrow(
          truth.link_position_world[sim_link] + R * e.point_in_link + kEstimateBeside * Across(force, view_direction),
          force, orange);
    }
  }
  for (const sim::ContactTruth& c : truth.contacts) {
    render::PointOverlay p;
    p.position_world = c.position_world;
    const float red[4] = {0.9f, 0.1f, 0.1f, 1.0f};
    std::copy(red, red + 4, p.rgba);
    p.radius = kContactRadius;
    points.push_back(p);
  }
}

render::ArrowOverlay ScaleArrow(double newtons_per_meter, double max_length, const Eigen::Vector3d& tail,
                                const Eigen::Vector3d& view_direction, char (&label)[16]) {
  // the largest 1, 2, 5 x 10^k newtons within max_length
  const double most = max_length * newtons_per_meter;
  double force = std::pow(10.0, std::floor(std::log10(most)));
  for (double m : {5.0, 2.0})
    if (m * force <= most * (1 + 1e-12)) {
      force *= m;
      break;
    }
  std::snprintf(label, sizeof(label), "%g N", force);
  render::ArrowOverlay a;
  a.from_world = tail;
  Eigen::Vector3d horizontal(view_direction.x(), view_direction.y(), 0);
  const Eigen::Vector3d across =
      Across(horizontal.norm() > 1e-6 ? horizontal : Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ());
  a.vector_world = across * force / newtons_per_meter;  // left to right on the screen
  a.width = 0.6 * kArrowWidth;
  const float grey[4] = {0.85f, 0.85f, 0.85f, 1.0f};
  std::copy(grey, grey + 4, a.rgba);
  a.label = label;
  return a;
}

}  // namespace forcesim::scenarios::video