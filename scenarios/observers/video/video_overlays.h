// What the video draws over the robot each frame: a green arrow per true contact force (and per
// pushed link without contacts, its push), a red dot per contact point, and an orange arrow per
// sub-graph whose external wrench the estimator places at a skin contact, drawn beside the true
// one; and a grey scale arrow of a round number of newtons.
#pragma once

#include <vector>

#include "estimator/eog_data.h"
#include "scenarios/session/estimator_bridge.h"
#include "sim/render/offscreen_renderer.h"
#include "sim/truth_frame.h"

namespace forcesim::scenarios::video {

// How far beside the true arrow the estimated one is drawn [m]: their tails are this far apart,
// perpendicular to the force and to the camera's line of sight, so neither hides the other.
constexpr double kEstimateBeside = 0.03;
constexpr double kArrowWidth = 0.01;      // shaft radius [m]
constexpr double kContactRadius = 0.012;  // [m]

// The camera's line of sight (unit, world) for MuJoCo's free camera at azimuth, elevation [deg].
Eigen::Vector3d CameraForward(double azimuth_deg, double elevation_deg);

// estimate and map may be null (no estimator). Arrow length = force / newtons_per_meter [m].
// The estimate's link-frame force is drawn with the truth's link pose (display only), its tail
// kEstimateBeside from the contact point, perpendicular to the force and to `view_direction`.
void BuildForceOverlays(const sim::TruthFrame& truth, const sim::RobotLayout& layout,
                        const estimator::EogData* estimate, const session::SimEstimatorMap* map,
                        double newtons_per_meter, const Eigen::Vector3d& view_direction,
                        std::vector<render::ArrowOverlay>& arrows, std::vector<render::PointOverlay>& points);

// The scale arrow: the round force (1, 2 or 5 times a power of ten, in N) whose arrow is at most
// max_length [m] long at newtons_per_meter, labelled (e.g. "10 N" in `label`, which must outlive
// the arrow), drawn horizontally across the line of sight with its tail at `tail`.
render::ArrowOverlay ScaleArrow(double newtons_per_meter, double max_length, const Eigen::Vector3d& tail,
                                const Eigen::Vector3d& view_direction, char (&label)[16]);

}  // namespace forcesim::scenarios::video