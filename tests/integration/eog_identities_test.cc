// Identities the EOG estimator must satisfy against MuJoCo computations that do not use its
// ground-truth wrenches (MuJoCo's Jacobians and inverse dynamics), the multi-contact least
// squares, and two negative controls: a wrong mass and a contact on the wrong link.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "estimator/contact_least_squares.h"
#include "estimator/jacobian_transpose.h"
#include "estimator/whole_body_estimator.h"
#include "scenarios/session/estimator_bridge.h"
#include "scenarios/session/model_errors.h"
#include "sim/mujoco_eigen.h"
#include "sim/simulator.h"
#include "tests/support/icub.h"
#include "tests/support/random_state.h"

namespace forcesim {
namespace {

const std::string kModels = FORCESIM_MODELS_DIR;

struct Rig {
  explicit Rig(const std::string& scene, bool fixed_base_kinematics, const estimator::RobotDescription& description)
      : sim(kModels + scene),
        model(description,
              test_support::IcubEstimatorOptions(
                  fixed_base_kinematics,
                  sim::BodyRotation(sim.data(), sim.layout().root_body).transpose() * Eigen::Vector3d(0, 0, -9.81))),
        map(model, sim.layout()),
        estimator(model, estimator::EstimatorSettings{}) {}
  explicit Rig(const std::string& scene, bool fixed_base_kinematics)
      : Rig(scene, fixed_base_kinematics, estimator::LoadRobotDescription(kModels + "/icub_urdf/icub.urdf")) {}

  // A random state and random motor torques (then Tick() samples it).
  void RandomState(std::mt19937_64& rng) {
    test_support::SetRandomState(sim, rng);
    test_support::CommandRandomTorques(sim, rng);
  }
  // Ideal sensors and exact derivatives into the estimator; skin as reported unless overridden.
  void Estimate() {
    scenarios::session::CopySensorFrame(sim.sensors(), map, estimator.input());
    scenarios::session::CopyExactDerivatives(sim.truth(), map, estimator.input());
    estimator.UpdateWithExactDerivatives();
  }
  int SubgraphOf(const std::string& link) const {
    return model.nodes()[model.link_frames()[model.FindLink(link)].node].subgraph;
  }

  sim::Simulator sim;
  estimator::EogModel model;
  scenarios::session::SimEstimatorMap map;
  estimator::WholeBodyEstimator estimator;
};

sim::Push MakePush(const std::string& link, const Eigen::Vector3d& point, const Eigen::Vector3d& force,
                   const Eigen::Vector3d& torque, double t) {
  sim::Push p;
  p.link = link;
  p.point_in_link = point;
  p.force_world = force;
  p.torque_world = torque;
  p.start_time = t;
  p.duration = 1;
  return p;
}

// tau(f_ext) = tau(0) - J^T f: the estimator's virtual joint torques under a push equal MuJoCo's
// inverse dynamics of the same motion without it, minus the push mapped by MuJoCo's Jacobian;
// and the estimator's own J^T w (estimator/jacobian_transpose.h) equals MuJoCo's.
TEST(EogIdentities, TorquesUnderAPushAreTorquesWithoutItMinusJacobianTransposeWrench) {
  Rig rig("/icub_mjcf/icub.xml", true);
  const mjModel* m = rig.sim.model();
  const auto& layout = rig.sim.layout();
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> u(-1, 1);
  const std::vector<std::string> links = {"l_forearm", "r_upper_arm", "l_hand", "r_lower_leg", "l_upper_leg"};
  for (int trial = 0; trial < 20; ++trial) {
    rig.RandomState(rng);
    const std::string& link = links[trial % links.size()];
    const Eigen::Vector3d point(0.05 * u(rng), 0.05 * u(rng), 0.05 * u(rng));
    const Eigen::Vector3d force(15 * u(rng), 15 * u(rng), 15 * u(rng)), torque(u(rng), u(rng), u(rng));
    rig.sim.ClearPushes();
    rig.sim.AddPush(MakePush(link, point, force, torque, rig.sim.time()));
    rig.sim.Tick();
    rig.Estimate();

    // MuJoCo: inverse dynamics of the same (q, dq, ddq) with no push, link side (no armature).
    sim::MjDataPtr d(mj_makeData(m));
    for (int k = 0; k < layout.num_joints(); ++k) {
      d->qpos[layout.joint_qpos_adr[k]] = rig.sim.truth().q(k);
      d->qvel[layout.joint_dof_adr[k]] = rig.sim.truth().dq(k);
      d->qacc[layout.joint_dof_adr[k]] = rig.sim.truth().ddq(k);
    }
    mj_inverse(m, d.get());
    // MuJoCo's Jacobian at the push point.
    const int body = layout.link_body[layout.FindLink(link)];
    const Eigen::Vector3d point_world = sim::BodyPosition(d.get(), body) + sim::BodyRotation(d.get(), body) * point;
    std::vector<mjtNum> jacp(3 * m->nv), jacr(3 * m->nv);
    mj_jac(m, d.get(), jacp.data(), jacr.data(), point_world.data(), body);
    // the estimator's own J^T w (eq. 4.2), from its model and the encoders, in the link frame
    const Eigen::Matrix3d R_world_link = sim::BodyRotation(d.get(), body);
    Eigen::VectorXd jt_w_model;
    estimator::JacobianTransposeWrench(rig.model, rig.estimator.data(), rig.model.FindLink(link), point,
                                       {R_world_link.transpose() * force, R_world_link.transpose() * torque},
                                       jt_w_model);
    for (int k = 0; k < layout.num_joints(); ++k) {
      const int dof = layout.joint_dof_adr[k];
      const double tau_0 = d->qfrc_inverse[dof] + d->qfrc_passive[dof] - m->dof_armature[dof] * d->qacc[dof];
      double jt_w = 0;
      for (int r = 0; r < 3; ++r) jt_w += jacp[r * m->nv + dof] * force(r) + jacr[r * m->nv + dof] * torque(r);
      const int j = rig.model.FindJoint(layout.joint_names[k]);
      EXPECT_NEAR(rig.estimator.data().joint_torques(j), tau_0 - jt_w, 1e-8) << layout.joint_names[k] << " " << link;
      EXPECT_NEAR(jt_w_model(j), jt_w, 1e-10) << layout.joint_names[k] << " " << link;
    }
  }
}

// A constant offset delta on one F/T sensor's reading (a fault, or an offset never calibrated):
// with ideal sensors elsewhere, the external wrench of the sensor's distal sub-graph shifts by
// delta carried from the sensor frame to that sub-graph's contact point (MuJoCo's poses: its site
// and the link's body), the proximal sub-graph's by minus delta carried to its own point, and no
// other estimate changes, to the bit.
TEST(EogIdentities, AnOffsetOnOneSensorShiftsItsTwoSubgraphsByTheOffsetCarriedAndNothingElse) {
  Rig rig("/icub_mjcf/icub_floating.xml", false);
  const auto& layout = rig.sim.layout();
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const std::string sensor : {"r_arm_ft", "l_leg_ft"}) {
    rig.RandomState(rng);
    rig.sim.ClearPushes();
    rig.sim.AddPush(MakePush(sensor[0] == 'r' ? "r_hand" : "l_foot", Eigen::Vector3d(0.01, 0.02, -0.01),
                             Eigen::Vector3d(4, -3, 6), Eigen::Vector3d::Zero(), rig.sim.time()));
    rig.sim.Tick();
    rig.Estimate();
    const estimator::EogData clean = rig.estimator.data();
    const int i = rig.model.FindForceTorqueSensor(sensor);
    const spatial::Wrench delta{Eigen::Vector3d(3 * u(rng), 3 * u(rng), 3 * u(rng)),
                                Eigen::Vector3d(0.3 * u(rng), 0.3 * u(rng), 0.3 * u(rng))};
    scenarios::session::CopySensorFrame(rig.sim.sensors(), rig.map, rig.estimator.input());
    scenarios::session::CopyExactDerivatives(rig.sim.truth(), rig.map, rig.estimator.input());
    rig.estimator.input().ft[i].force += delta.force;
    rig.estimator.input().ft[i].torque += delta.torque;
    rig.estimator.UpdateWithExactDerivatives();
    const estimator::EogData& offset = rig.estimator.data();
    const int site = layout.ft[rig.map.sim_ft_of_estimator_ft[i]].site;
    const Eigen::Matrix3d R_world_sensor = sim::Mat3(rig.sim.data()->site_xmat + 9 * site);
    const Eigen::Vector3d p_world_sensor = sim::Vec3(rig.sim.data()->site_xpos + 3 * site);
    const estimator::EogForceTorqueSensor& s = rig.model.ft_sensors()[i];
    for (int g = 0; g < static_cast<int>(rig.model.subgraphs().size()); ++g) {
      const estimator::SubgraphEstimate& before = clean.subgraphs[g];
      const estimator::SubgraphEstimate& after = offset.subgraphs[g];
      if (g != s.child_subgraph && g != s.parent_subgraph) {
        EXPECT_EQ(after.wrench_at_point_in_link.force, before.wrench_at_point_in_link.force) << sensor << " " << g;
        EXPECT_EQ(after.wrench_at_point_in_link.torque, before.wrench_at_point_in_link.torque) << sensor << " " << g;
        continue;
      }
      const int body = layout.link_body[rig.map.sim_link_of_estimator_link[after.link]];
      const Eigen::Matrix3d R_link_sensor = sim::BodyRotation(rig.sim.data(), body).transpose() * R_world_sensor;
      const Eigen::Vector3d p_sensor_in_link = sim::BodyRotation(rig.sim.data(), body).transpose() *
                                               (p_world_sensor - sim::BodyPosition(rig.sim.data(), body));
      const double sign = g == s.child_subgraph ? 1 : -1;  // the reading is the distal part's wrench on the proximal
      const Eigen::Vector3d df = sign * R_link_sensor * delta.force;
      const Eigen::Vector3d dtau =
          sign * R_link_sensor * delta.torque + (p_sensor_in_link - after.point_in_link).cross(df);
      EXPECT_LT((after.wrench_at_point_in_link.force - before.wrench_at_point_in_link.force - df).norm(), 1e-9)
          << sensor << " sub-graph " << g;
      EXPECT_LT((after.wrench_at_point_in_link.torque - before.wrench_at_point_in_link.torque - dtau).norm(), 1e-9)
          << sensor << " sub-graph " << g;
      EXPECT_GT(df.norm(), 0.1);
    }
    for (int j = 0; j < rig.model.num_joints(); ++j) {
      const int g = rig.model.nodes()[rig.model.edges()[rig.model.joint_edges()[j]].child_node].subgraph;
      if (g != s.child_subgraph && g != s.parent_subgraph) {
        EXPECT_EQ(offset.joint_torques(j), clean.joint_torques(j)) << rig.model.joint_names()[j];
      }
    }
  }
}

// Two pure forces in one sub-graph: the six equations fix their resultant but not the squeeze
// along the line between the points; the estimator says so (rank 5 of 6) and its minimum-norm
// forces differ from the true ones only along that line.
TEST(EogIdentities, TwoContactForcesAreSolvedAsFarAsTheEquationsDetermineThem) {
  Rig rig("/icub_mjcf/icub_floating.xml", false);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 10; ++trial) {
    rig.RandomState(rng);
    const Eigen::Vector3d p1(0.01, 0.08, 0.01), p2(0.05, 0.0, -0.01);
    const Eigen::Vector3d f1(8 * u(rng), 8 * u(rng), 8 * u(rng)), f2(8 * u(rng), 8 * u(rng), 8 * u(rng));
    rig.sim.ClearPushes();
    rig.sim.AddPush(MakePush("l_forearm", p1, f1, Eigen::Vector3d::Zero(), rig.sim.time()));
    rig.sim.AddPush(MakePush("l_hand", p2, f2, Eigen::Vector3d::Zero(), rig.sim.time()));
    rig.sim.Tick();
    rig.Estimate();
    const estimator::SubgraphEstimate& e = rig.estimator.data().subgraphs[rig.SubgraphOf("l_hand")];
    ASSERT_EQ(e.num_contacts, 2);
    EXPECT_EQ(e.rank, 5);
    EXPECT_FALSE(e.determined);
    EXPECT_LT(e.residual_norm, 1e-8);  // pure forces explain the resultant exactly
    ASSERT_EQ(e.forces.size(), 2u);
    // Back to the world frame with the simulator's poses (grading only).
    const auto& layout = rig.sim.layout();
    auto to_world = [&](const estimator::ContactForceEstimate& c, Eigen::Vector3d& point, Eigen::Vector3d& force) {
      const int b = layout.link_body[rig.map.sim_link_of_estimator_link[c.link]];
      point = sim::BodyPosition(rig.sim.data(), b) + sim::BodyRotation(rig.sim.data(), b) * c.point_in_link;
      force = sim::BodyRotation(rig.sim.data(), b) * c.force_in_link;
    };
    Eigen::Vector3d q1, q2, g1, g2;
    to_world(e.forces[0], q1, g1);
    to_world(e.forces[1], q2, g2);
    const bool first_is_forearm = rig.model.link_names()[e.forces[0].link] == "l_forearm";
    const Eigen::Vector3d t1 = first_is_forearm ? f1 : f2, t2 = first_is_forearm ? f2 : f1;
    EXPECT_LT((g1 + g2 - f1 - f2).norm(), 1e-8);  // the resultant is exact
    const Eigen::Vector3d line = (q1 - q2).normalized();
    const Eigen::Vector3d d1 = g1 - t1, d2 = g2 - t2;
    EXPECT_LT((d1 - d1.dot(line) * line).norm(), 1e-8);  // errors only along the line ...
    EXPECT_LT((d1 + d2).norm(), 1e-8);                   // ... equal and opposite
    // Joints between the two contacts are undetermined and say so; the others are exact.
    const auto& torques = rig.estimator.data().joint_torques;
    for (const char* joint : {"l_wrist_pitch", "l_wrist_yaw"})
      EXPECT_TRUE(std::isnan(torques(rig.model.FindJoint(joint)))) << joint;
    for (const char* joint : {"l_shoulder_pitch", "l_elbow", "l_wrist_prosup", "r_elbow", "torso_yaw"}) {
      const int j = rig.model.FindJoint(joint);
      EXPECT_NEAR(torques(j), rig.sim.truth().joint_torque(rig.map.sim_joint_of_estimator_joint[j]), 1e-8) << joint;
    }
  }
}

// A couple about the line through two contacts is what pure forces at them cannot make: it is the
// least squares' whole residual, in newtons once the moment rows are divided by kMomentScale.
TEST(EogIdentities, ACoupleAboutTheLineBetweenTwoContactsIsTheResidualInNewtons) {
  Rig rig("/icub_mjcf/icub_floating.xml", false);
  std::mt19937_64 rng(6);
  for (int trial = 0; trial < 5; ++trial) {
    rig.RandomState(rng);
    const Eigen::Vector3d p1(0.01, 0.08, 0.01), p2(0.05, 0.0, -0.01);
    const auto& layout = rig.sim.layout();
    auto world = [&](const char* link, const Eigen::Vector3d& p) {
      const int b = layout.link_body[layout.FindLink(link)];
      return Eigen::Vector3d(sim::BodyPosition(rig.sim.data(), b) + sim::BodyRotation(rig.sim.data(), b) * p);
    };
    const Eigen::Vector3d line = (world("l_hand", p2) - world("l_forearm", p1)).normalized();
    const double couple = 0.5 + trial * 0.1;  // [N m] about the line
    rig.sim.ClearPushes();
    rig.sim.AddPush(MakePush("l_forearm", p1, {2, -3, 4}, Eigen::Vector3d::Zero(), rig.sim.time()));
    rig.sim.AddPush(
        MakePush("l_hand", p2, {-1, 5, 2}, couple * line + Eigen::Vector3d(0.3, 0, 0).cross(line), rig.sim.time()));
    rig.sim.Tick();
    rig.Estimate();
    const estimator::SubgraphEstimate& e = rig.estimator.data().subgraphs[rig.SubgraphOf("l_hand")];
    ASSERT_EQ(e.num_contacts, 2);
    EXPECT_EQ(e.rank, 5);
    EXPECT_NEAR(e.residual_norm, couple / estimator::kMomentScale, 1e-8) << "N";
  }
}

// A contact put on the wrong link must change the estimate; on the right link it is exact.
TEST(EogIdentities, ContactOnTheWrongLinkChangesTheEstimate) {
  Rig rig("/icub_mjcf/icub.xml", true);
  std::mt19937_64 rng(9);
  rig.RandomState(rng);
  rig.sim.AddPush(MakePush("l_forearm", {0.0, 0.07, 0.02}, {0, 6, -8}, Eigen::Vector3d::Zero(), rig.sim.time()));
  rig.sim.Tick();
  rig.Estimate();
  const auto& truth = rig.sim.truth();
  auto torque_error = [&](const std::string& joint) {
    const int j = rig.model.FindJoint(joint);
    return std::abs(rig.estimator.data().joint_torques(j) -
                    truth.joint_torque(rig.map.sim_joint_of_estimator_joint[j]));
  };
  for (const char* j : {"l_shoulder_pitch", "l_elbow", "l_wrist_prosup", "l_wrist_pitch", "l_wrist_yaw"})
    EXPECT_LT(torque_error(j), 1e-8) << j;

  // Same streams, the contact reported on the hand instead.
  auto& contacts = rig.estimator.input().contacts;
  ASSERT_EQ(contacts.size(), 1u);
  contacts[0].link = rig.model.FindLink("l_hand");
  rig.estimator.UpdateWithExactDerivatives();
  // The wrist joints between the forearm and the hand now wrongly carry the 10 N push.
  EXPECT_GT(torque_error("l_wrist_pitch") + torque_error("l_wrist_yaw"), 0.05);
  // Joints between the sensor and the pushed forearm still see the truth through the sensor.
  EXPECT_LT(torque_error("l_elbow"), 1e-8);
  EXPECT_LT(torque_error("l_wrist_prosup"), 1e-8);
}

// A 10 % mass error beyond a sensor shows in that limb's F/T prediction, by exactly the weight
// it adds, and nowhere else.
TEST(EogIdentities, MassErrorBeyondASensorShowsInThatLimbsPrediction) {
  estimator::RobotDescription wrong = estimator::LoadRobotDescription(kModels + "/icub_urdf/icub.urdf");
  const int forearm = wrong.FindLink("l_forearm");
  const double forearm_mass = wrong.links[forearm].mass;
  wrong.links[forearm].mass *= 1.1;
  Rig rig("/icub_mjcf/icub.xml", true, wrong);
  Rig right("/icub_mjcf/icub.xml", true);
  // A static pose: hold it with MuJoCo's inverse dynamics (qacc = 0).
  for (Rig* r : {&rig, &right}) {
    mjData* d = r->sim.mutable_data();
    mju_zero(d->qvel, r->sim.model()->nv);
    mju_zero(d->qacc, r->sim.model()->nv);
    mj_inverse(r->sim.model(), d);
    Eigen::VectorXd hold(r->sim.layout().num_joints());
    for (int k = 0; k < hold.size(); ++k) hold(k) = d->qfrc_inverse[r->sim.layout().joint_dof_adr[k]];
    r->sim.SetJointTorqueCommand(hold);
    r->sim.Tick();
    r->Estimate();
  }
  const auto& model = rig.model;
  for (size_t i = 0; i < model.ft_sensors().size(); ++i) {
    const spatial::Wrench measured = rig.sim.sensors().ft[rig.map.sim_ft_of_estimator_ft[i]];
    const Eigen::Vector3d error = rig.estimator.data().predicted_ft[i].force - measured.force;
    const Eigen::Vector3d exact_error = right.estimator.data().predicted_ft[i].force - measured.force;
    EXPECT_LT(exact_error.norm(), 1e-9) << model.ft_sensors()[i].name;
    if (model.ft_sensors()[i].name == "l_arm_ft") {
      EXPECT_NEAR(error.norm(), 0.1 * forearm_mass * 9.81, 1e-9);  // the extra 52.5 g weigh 0.515 N
    } else {
      EXPECT_LT(error.norm(), 1e-9) << model.ft_sensors()[i].name;
    }
  }
}

// A scenario's model errors (scenarios/session/model_errors.h) in a static pose: the forearm's COM moved
// 5 mm leaves every predicted force exact and turns the left arm's predicted moment by exactly
// the shift times the forearm's weight, R_sensor^T ((R_forearm dc) x m g); its inertia scaled
// changes nothing (nothing rotates); its mass scaled by 1.1 adds 10 % of its weight.
TEST(EogIdentities, ModelErrorsOfAScenarioShowInThePredictionAsStatics) {
  const estimator::RobotDescription nominal = estimator::LoadRobotDescription(kModels + "/icub_urdf/icub.urdf");
  const double forearm_mass = nominal.links[nominal.FindLink("l_forearm")].mass;
  const Eigen::Vector3d shift(0.005, -0.005, 0.005);
  scenarios::config::EstimatorScenarioSettings com, inertia, mass;
  com.com_shift = {{"l_forearm", shift}};
  inertia.inertia_scale = {{"l_forearm", 1.2}};
  mass.mass_scale = {{"l_forearm", 1.1}};
  for (const auto* settings : {&com, &inertia, &mass}) {
    estimator::RobotDescription wrong = nominal;
    scenarios::session::ApplyModelErrors(*settings, "test", wrong);
    Rig rig("/icub_mjcf/icub.xml", true, wrong);
    mjData* d = rig.sim.mutable_data();
    mju_zero(d->qvel, rig.sim.model()->nv);
    mju_zero(d->qacc, rig.sim.model()->nv);
    mj_inverse(rig.sim.model(), d);
    Eigen::VectorXd hold(rig.sim.layout().num_joints());
    for (int k = 0; k < hold.size(); ++k) hold(k) = d->qfrc_inverse[rig.sim.layout().joint_dof_adr[k]];
    rig.sim.SetJointTorqueCommand(hold);
    rig.sim.Tick();
    rig.Estimate();
    const auto& layout = rig.sim.layout();
    for (size_t i = 0; i < rig.model.ft_sensors().size(); ++i) {
      const int sim_ft = rig.map.sim_ft_of_estimator_ft[i];
      const spatial::Wrench& measured = rig.sim.sensors().ft[sim_ft];
      const spatial::Wrench& predicted = rig.estimator.data().predicted_ft[i];
      const std::string& name = rig.model.ft_sensors()[i].name;
      Eigen::Vector3d force_error = Eigen::Vector3d::Zero(), torque_error = Eigen::Vector3d::Zero();
      if (name == "l_arm_ft") {
        const Eigen::Matrix3d R_sensor = sim::Mat3(rig.sim.data()->site_xmat + 9 * layout.ft[sim_ft].site);
        const Eigen::Matrix3d R_forearm =
            sim::BodyRotation(rig.sim.data(), layout.link_body[layout.FindLink("l_forearm")]);
        const Eigen::Vector3d weight(0, 0, -forearm_mass * 9.81);
        if (settings == &com) torque_error = R_sensor.transpose() * (R_forearm * shift).cross(weight);
        if (settings == &mass) force_error = R_sensor.transpose() * (0.1 * weight);
      }
      EXPECT_LT((predicted.force - measured.force - force_error).norm(), 1e-9) << name;
      if (settings != &mass) {  // (the heavier forearm's moment is not worked out here)
        EXPECT_LT((predicted.torque - measured.torque - torque_error).norm(), 1e-9) << name;
      }
    }
  }
}

}  // namespace
}  // namespace forcesim
