// The video's arrows: a true arrow per contact point or push, an estimated arrow where the skin
// reports the contact; with ideal sensors the two coincide.
#include "scenarios/observers/video/video_overlays.h"

#include <gtest/gtest.h>

#include <tuple>

#include "estimator/whole_body_estimator.h"
#include "sim/mujoco_eigen.h"
#include "sim/simulator.h"
#include "tests/support/icub.h"

namespace forcesim::scenarios::video {
namespace {

const std::string kModels = FORCESIM_MODELS_DIR;

TEST(VideoOverlays, EstimatedArrowsCoincideWithTrueOnesForIdealSensors) {
  sim::Simulator sim(kModels + "/icub_mjcf/scene_floating.xml");
  sim::Push push;
  push.link = "l_forearm";
  push.point_in_link << 0.0, 0.07, 0.02;
  push.force_world << 2, -6, 4;
  push.duration = 1;
  sim.AddPush(push);
  const estimator::EogModel model(estimator::LoadRobotDescription(kModels + "/icub_urdf/icub.urdf"),
                                  test_support::IcubEstimatorOptions(false, Eigen::Vector3d(0, 0, -9.81)));
  const session::SimEstimatorMap map(model, sim.layout());
  estimator::WholeBodyEstimator estimator(model, estimator::EstimatorSettings{});
  for (int tick = 0; tick < 20; ++tick) sim.Tick();  // standing: the feet touch the floor
  session::CopySensorFrame(sim.sensors(), map, estimator.input());
  session::CopyExactDerivatives(sim.truth(), map, estimator.input());
  estimator.UpdateWithExactDerivatives();

  std::vector<render::ArrowOverlay> arrows;
  std::vector<render::PointOverlay> points;
  constexpr double kNewtonsPerMeter = 50;
  const Eigen::Vector3d view = CameraForward(150, -10);
  BuildForceOverlays(sim.truth(), sim.layout(), &estimator.data(), &map, kNewtonsPerMeter, view, arrows, points);
  const auto& contacts = sim.truth().contacts;
  ASSERT_GE(contacts.size(), 4u);
  EXPECT_EQ(points.size(), contacts.size());
  // green: one per contact plus the push; orange: the forearm and the two feet
  const auto is_green = [](const render::ArrowOverlay& a) { return a.rgba[1] > 0.8f && a.rgba[3] == 1.0f; };
  const auto green = std::count_if(arrows.begin(), arrows.end(), is_green);
  EXPECT_EQ(green, static_cast<long>(contacts.size()) + 1);
  EXPECT_EQ(static_cast<long>(arrows.size()) - green, 3);

  // the push: the true arrow starts at the push point, the estimated one kEstimateBeside beside it,
  // across the force and the line of sight; both have the push's length
  const int b = sim.layout().link_body[sim.layout().FindLink("l_forearm")];
  const Eigen::Vector3d point =
      sim::BodyPosition(sim.data(), b) + sim::BodyRotation(sim.data(), b) * push.point_in_link;
  int at_push = 0, beside_push = 0;
  for (const auto& a : arrows) {
    const Eigen::Vector3d offset = a.from_world - point;
    if (offset.norm() < 1e-9) {
      EXPECT_TRUE(is_green(a));
      ++at_push;
    } else if (std::abs(offset.norm() - kEstimateBeside) < 1e-9) {
      EXPECT_FALSE(is_green(a));
      EXPECT_NEAR(offset.dot(push.force_world), 0, 1e-9);
      EXPECT_NEAR(offset.dot(view), 0, 1e-9);
      ++beside_push;
    } else {
      continue;
    }
    EXPECT_LT((a.vector_world - push.force_world / kNewtonsPerMeter).norm(), 1e-9)
        << (is_green(a) ? "true" : "estimated");
  }
  EXPECT_EQ(at_push, 1);
  EXPECT_EQ(beside_push, 1);
  // without an estimator only the truth is drawn
  BuildForceOverlays(sim.truth(), sim.layout(), nullptr, nullptr, kNewtonsPerMeter, view, arrows, points);
  EXPECT_EQ(static_cast<long>(arrows.size()), green);
}

TEST(VideoOverlays, ScaleArrowIsTheLargestRoundForceThatFits) {
  char label[16];
  const Eigen::Vector3d view = CameraForward(150, -10);
  for (const auto& [newtons_per_meter, force, text] :
       std::vector<std::tuple<double, double, std::string>>{{40, 10, "10 N"},
                                                            {100, 20, "20 N"},
                                                            {150, 20, "20 N"},
                                                            {10, 2, "2 N"},
                                                            {2000, 500, "500 N"},
                                                            {4, 1, "1 N"}}) {
    const render::ArrowOverlay a = ScaleArrow(newtons_per_meter, 0.25, Eigen::Vector3d(1, 2, 3), view, label);
    EXPECT_NEAR(a.vector_world.norm() * newtons_per_meter, force, 1e-9) << newtons_per_meter;
    EXPECT_LE(a.vector_world.norm(), 0.25 + 1e-12);
    EXPECT_EQ(std::string(a.label), text);
    EXPECT_NEAR(a.vector_world.z(), 0, 1e-12);        // horizontal
    EXPECT_NEAR(a.vector_world.dot(view), 0, 1e-12);  // across the line of sight
    // pointing to the screen's right: along forward x up
    EXPECT_GT(a.vector_world.dot(view.cross(Eigen::Vector3d::UnitZ())), 0);
    EXPECT_EQ(a.from_world, Eigen::Vector3d(1, 2, 3));
  }
}

}  // namespace
}  // namespace forcesim::scenarios::video