#include "scenarios/video_overlays.h"

#include <algorithm>


namespace forcesim::scenarios {

void BuildForceOverlays(const sim::TruthFrame& truth, const sim::RobotLayout& layout,
                        const estimator::EogData* estimate, const SimEstimatorMap* map, double newtons_per_meter,
                        std::vector<sim::ArrowOverlay>& arrows, std::vector<sim::PointOverlay>& points) {
  arrows.clear();
  points.clear();
  auto add_arrow = [&](const Eigen::Vector3d& from, const Eigen::Vector3d& force, double width, const float (&rgba)[4]) {
    sim::ArrowOverlay a;
    a.from_world = from;
    a.vector_world = force / newtons_per_meter;
    a.width = width;
    std::copy(rgba, rgba + 4, a.rgba);
    arrows.push_back(a);
  };
  // True forces: one arrow per contact point; a pushed link without contacts gets its resultant.
  const float green[4] = {0.1f, 0.85f, 0.2f, 1.0f};
  for (const sim::ContactTruth& c : truth.contacts) add_arrow(c.position_world, c.force_on_link_world, 0.006, green);
  for (int l = 0; l < layout.num_links(); ++l) {
    const sim::ExternalWrenchTruth& e = truth.external[l];
    const bool has_contact = std::any_of(truth.contacts.begin(), truth.contacts.end(),
                                         [&](const sim::ContactTruth& c) { return c.link == l; });
    if (e.active && !has_contact) add_arrow(e.point_world, e.wrench_at_point_in_world.force, 0.006, green);
  }
  // Estimated external forces where the skin reports a contact: wider and translucent, so that
  // the true arrow shows inside.
  if (estimate && map) {
    const float orange[4] = {1.0f, 0.55f, 0.0f, 0.45f};
    for (const estimator::SubgraphEstimate& e : estimate->subgraphs) {
      const int sim_link = map->sim_link_of_estimator_link[e.link];
      if (!e.contact || sim_link < 0) continue;
      const Eigen::Matrix3d& R = truth.link_rotation_world[sim_link];
      add_arrow(truth.link_position_world[sim_link] + R * e.point_in_link, R * e.wrench_at_point_in_link.force, 0.012,
                orange);
    }
  }
  for (const sim::ContactTruth& c : truth.contacts) {
    sim::PointOverlay p;
    p.position_world = c.position_world;
    const float red[4] = {0.9f, 0.1f, 0.1f, 1.0f};
    std::copy(red, red + 4, p.rgba);
    p.radius = 0.008;
    points.push_back(p);
  }
}

}  // namespace forcesim::scenarios
