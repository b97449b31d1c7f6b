// The simulator's sensor and truth frames against independent computations: statics by
// hand (distal mass x g), MuJoCo's own contact forces, joint-space identities, pushes.
#include "sim/simulator.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>

#include "controllers/joint_pd.h"
#include "estimator/robot_description.h"
#include "sim/ground_truth.h"
#include "sim/mujoco_eigen.h"
#include "tests/support/files.h"
#include "tests/support/random_state.h"

namespace forcesim::sim {
namespace {

const std::string kModels = FORCESIM_MODELS_DIR;
const std::string kRobotOnly = kModels + "/icub_mjcf/icub.xml";  // fixed base, nothing to touch
const std::string kFloatingScene = kModels + "/icub_mjcf/scene_floating.xml";

// Identities that hold exactly in MuJoCo's arithmetic: round-off only.
constexpr double kExact = 1e-9;

// A random pose inside the joint limits (0.05 rad of margin) without self-contact, zero
// velocity, and the motor torques that hold it still (MuJoCo's inverse dynamics, qacc = 0).
void HoldRandomStaticPose(Simulator& sim, std::mt19937_64& rng) {
  const mjModel* m = sim.model();
  mjData* d = sim.mutable_data();
  const RobotLayout& layout = sim.layout();
  test_support::SetRandomState(sim, rng, 0.0);
  mju_zero(d->qvel, m->nv);
  mju_zero(d->qacc, m->nv);
  mj_inverse(m, d);
  Eigen::VectorXd hold(layout.num_joints());
  for (int k = 0; k < layout.num_joints(); ++k) hold(k) = d->qfrc_inverse[layout.joint_dof_adr[k]];
  sim.SetJointTorqueCommand(hold);
}

// Holds the start posture with the joint PD law: stiff legs and torso, soft wrists.
struct HoldController {
  explicit HoldController(const Simulator& sim) {
    const RobotLayout& layout = sim.layout();
    const int n = layout.num_joints();
    controllers::ControlLawSetup setup;
    setup.period = sim.timestep();
    for (const auto& g : controllers::JointPdLaw::Info().gains)
      setup.gains[g.name] = Eigen::VectorXd::Constant(n, g.default_value);
    setup.gains["kp"].setConstant(60);
    setup.gains["kd"].setConstant(2);
    for (int k = 0; k < n; ++k) {
      setup.joints.push_back(k);
      setup.joint_names.push_back(layout.joint_names[k]);
      const std::string& name = layout.joint_names[k];
      if (name.find("hip") != std::string::npos || name.find("knee") != std::string::npos ||
          name.find("ankle") != std::string::npos || name.find("torso") != std::string::npos) {
        setup.gains["kp"](k) = 400;
        setup.gains["kd"](k) = 8;
      }
      if (name.find("wrist") != std::string::npos) {
        setup.gains["kp"](k) = 5;
        setup.gains["kd"](k) = 0.05;
      }
    }
    law = std::make_unique<controllers::JointPdLaw>(setup);
    start.joint_positions = sim.home_joint_positions();
    input.sensors = &start;
    input.joint_position_reference = sim.home_joint_positions();
    input.joint_velocity_reference = Eigen::VectorXd::Zero(n);
    command = controllers::ActuatorCommand::Idle(n, 0);
  }
  // The command from the latest sensor frame (the start posture before the first tick).
  const Eigen::VectorXd& Update(const Simulator& sim) {
    if (sim.time() > 0) input.sensors = &sim.sensors();
    law->Update(input, command);
    return command.joint_torque;
  }
  std::unique_ptr<controllers::JointPdLaw> law;
  sensors::SensorFrame start;
  controllers::ControllerInput input;
  controllers::ActuatorCommand command;
};

TEST(Simulator, StaticForceTorqueReadsDistalWeight) {
  Simulator sim(kRobotOnly);
  const RobotLayout& layout = sim.layout();
  const estimator::RobotDescription urdf = estimator::LoadRobotDescription(kModels + "/icub_urdf/icub.urdf");
  const mjModel* m = sim.model();
  const double g = -m->opt.gravity[2];
  ASSERT_NEAR(g, 9.81, 1e-12);
  std::mt19937_64 rng(2024);
  for (int trial = 0; trial < 10; ++trial) {
    HoldRandomStaticPose(sim, rng);
    sim.Tick();
    const mjData* d = sim.data();
    ASSERT_LT(Eigen::Map<const Eigen::VectorXd>(d->qacc, m->nv).norm(), 1e-9) << "pose is not static";
    for (size_t i = 0; i < layout.ft.size(); ++i) {
      const ForceTorqueSensorLayout& ft = layout.ft[i];
      // Distal mass from the URDF; distal centre of mass from MuJoCo's body positions.
      const auto& urdf_ft = urdf.ft_sensors[urdf.FindForceTorqueSensor(ft.name)];
      const double distal_mass = urdf.MassBeyond(urdf_ft.joint);
      Eigen::Vector3d com = Eigen::Vector3d::Zero();
      double mass = 0;
      for (int b = ft.body; b < m->nbody; ++b) {
        int a = b;
        while (a > ft.body) a = m->body_parentid[a];
        if (a != ft.body) continue;
        com += m->body_mass[b] * Vec3(d->xipos + 3 * b);
        mass += m->body_mass[b];
      }
      com /= mass;
      EXPECT_NEAR(mass, distal_mass, kExact) << ft.name;
      // The distal part pushes down on the proximal part with its weight (child_to_parent).
      const Eigen::Matrix3d R_world_sensor = Mat3(d->site_xmat + 9 * ft.site);
      const Eigen::Vector3d weight_world(0, 0, -distal_mass * g);
      const Eigen::Vector3d sensor_world = Vec3(d->site_xpos + 3 * ft.site);
      const Eigen::Vector3d expected_force = R_world_sensor.transpose() * weight_world;
      const Eigen::Vector3d expected_torque = R_world_sensor.transpose() * (com - sensor_world).cross(weight_world);
      EXPECT_LT((sim.sensors().ft[i].force - expected_force).norm(), kExact) << ft.name << " trial " << trial;
      EXPECT_LT((sim.sensors().ft[i].torque - expected_torque).norm(), kExact) << ft.name << " trial " << trial;
      EXPECT_NEAR(sim.sensors().ft[i].force.norm(), distal_mass * g, kExact);
    }
  }
}

TEST(Simulator, ImuReadsPlusGAtRest) {
  Simulator sim(kRobotOnly);
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 5; ++trial) {
    HoldRandomStaticPose(sim, rng);
    sim.Tick();
    const Eigen::Matrix3d R_world_imu = Mat3(sim.data()->site_xmat + 9 * sim.layout().imu.site);
    const Eigen::Vector3d expected = R_world_imu.transpose() * Eigen::Vector3d(0, 0, 9.81);
    EXPECT_LT((sim.sensors().imu.linear_acceleration - expected).norm(), kExact);
    EXPECT_LT(sim.sensors().imu.angular_velocity.norm(), kExact);
    EXPECT_LT(sim.sensors().imu.angular_acceleration.norm(), kExact);
    EXPECT_NEAR(sim.sensors().imu.linear_acceleration.norm(), 9.81, kExact);
  }
}

TEST(Simulator, SensorsAndTruthDescribeTheSameInstant) {
  Simulator sim(kRobotOnly);
  std::mt19937_64 rng(11);
  HoldRandomStaticPose(sim, rng);
  mjData* d = sim.mutable_data();
  for (int i = 0; i < sim.model()->nv; ++i) d->qvel[i] = 0.3 * std::sin(1.0 + i);
  const double t0 = sim.time();
  std::vector<double> q0(d->qpos, d->qpos + sim.model()->nq);
  sim.Tick();
  EXPECT_EQ(sim.sensors().time, t0);
  EXPECT_EQ(sim.truth().time, t0);
  EXPECT_NEAR(sim.time(), t0 + 0.001, 1e-15);
  for (int k = 0; k < sim.layout().num_joints(); ++k) {
    // encoders and truth hold the state the step started from, not the integrated one
    EXPECT_EQ(sim.sensors().joint_positions(k), q0[sim.layout().joint_qpos_adr[k]]);
    EXPECT_EQ(sim.truth().q(k), q0[sim.layout().joint_qpos_adr[k]]);
  }
  // Two computations of the F/T wrench: MuJoCo's sensors and cfrc_int moved to the site.
  for (size_t i = 0; i < sim.layout().ft.size(); ++i) {
    EXPECT_LT((sim.sensors().ft[i].force - sim.truth().ft[i].force).norm(), kExact);
    EXPECT_LT((sim.sensors().ft[i].torque - sim.truth().ft[i].torque).norm(), kExact);
  }
  EXPECT_LT((sim.sensors().imu.linear_acceleration - sim.truth().imu.linear_acceleration).norm(), kExact);
  EXPECT_LT((sim.sensors().imu.angular_acceleration - sim.truth().imu.angular_acceleration).norm(), kExact);
  EXPECT_GT(sim.truth().imu.angular_velocity.norm(), 0.01);  // it moves
}

// The IMU and F/T truths (and MuJoCo's sensors) along a path that shares nothing with theirs:
// finite differences of the poses MuJoCo's kinematics put the frames and bodies in, over a smooth
// motion of the torso, neck and left arm. Euler (semi-implicit) moves q by h dq(t + h), so the
// central difference of a pose over ticks k - 1, k + 1 is the velocity at k plus h/2 times the
// acceleration, and the second difference is the acceleration, both to O(h^2) and O(h): the
// tolerances are those orders on this motion (measured errors in the comments).
TEST(Simulator, ImuAndForceTorqueTruthsEqualFiniteDifferencesOfThePoses) {
  Simulator sim(kRobotOnly);
  const mjModel* m = sim.model();
  const RobotLayout& layout = sim.layout();
  HoldController pd(sim);
  const double h = sim.timestep();
  const Eigen::Vector3d g = Vec3(m->opt.gravity);
  struct Pose {
    Eigen::Vector3d p;
    Eigen::Matrix3d R;
  };
  struct Sample {
    Pose imu;
    std::vector<Pose> com;  // every body: COM position and inertia frame
    std::vector<Pose> ft_site;
    TruthFrame truth;
    sensors::SensorFrame sensors;
  };
  const std::vector<std::string> moving = {"torso_pitch",      "torso_yaw",       "neck_pitch", "neck_yaw",
                                           "l_shoulder_pitch", "l_shoulder_roll", "l_elbow",    "l_wrist_prosup"};
  std::vector<Sample> samples;
  for (int tick = 0; tick < 400; ++tick) {
    const double t = sim.time();
    for (size_t j = 0; j < moving.size(); ++j) {
      const int k = layout.FindJoint(moving[j]);
      const double w = 2 * M_PI * (0.5 + 0.2 * j);
      pd.input.joint_position_reference(k) = sim.home_joint_positions()(k) + 0.15 * std::sin(w * t);
      pd.input.joint_velocity_reference(k) = 0.15 * w * std::cos(w * t);
    }
    sim.SetJointTorqueCommand(pd.Update(sim));
    sim.Tick();
    const mjData* d = sim.data();  // kinematics of t, the instant of the frames
    Sample sample{{Vec3(d->site_xpos + 3 * layout.imu.site), Mat3(d->site_xmat + 9 * layout.imu.site)},
                  {},
                  {},
                  sim.truth(),
                  sim.sensors()};
    for (int b = 0; b < m->nbody; ++b) sample.com.push_back({Vec3(d->xipos + 3 * b), Mat3(d->ximat + 9 * b)});
    for (const ForceTorqueSensorLayout& ft : layout.ft)
      sample.ft_site.push_back({Vec3(d->site_xpos + 3 * ft.site), Mat3(d->site_xmat + 9 * ft.site)});
    samples.push_back(std::move(sample));
  }
  auto vee = [](const Eigen::Matrix3d& S) -> Eigen::Vector3d {
    return Eigen::Vector3d(S(2, 1) - S(1, 2), S(0, 2) - S(2, 0), S(1, 0) - S(0, 1)) / 2;
  };
  // angular velocity in the world from the rotations around tick k (central difference)
  auto omega_world = [&](const Pose& before, const Pose& now, const Pose& after) -> Eigen::Vector3d {
    return vee((after.R - before.R) / (2 * h) * now.R.transpose());
  };
  double worst_gyro = 0, worst_accelerometer = 0, worst_force = 0, worst_torque = 0;
  double largest_omega = 0, largest_motion_acceleration = 0;  // the motion is no small test
  for (size_t k = 100; k + 2 < samples.size(); ++k) {         // after the PD's start-up transient
    const Sample &a = samples[k - 1], &s = samples[k], &b = samples[k + 1];
    // IMU, in its frame
    const Eigen::Vector3d w_fd = s.imu.R.transpose() * omega_world(a.imu, s.imu, b.imu);
    const Eigen::Vector3d a_fd = s.imu.R.transpose() * ((b.imu.p - 2 * s.imu.p + a.imu.p) / (h * h) - g);
    largest_omega = std::max(largest_omega, s.truth.imu.angular_velocity.norm());
    largest_motion_acceleration = std::max(largest_motion_acceleration, (a_fd + s.imu.R.transpose() * g).norm());
    for (const sensors::ImuMeasurement* imu : {&s.truth.imu, &s.sensors.imu}) {
      worst_gyro =
          std::max(worst_gyro, (w_fd - (imu->angular_velocity + h / 2 * s.truth.imu.angular_acceleration)).norm());
      worst_accelerometer = std::max(worst_accelerometer, (a_fd - imu->linear_acceleration).norm());
    }
    // F/T: the distal subtree's momentum rate minus its weight, by finite differences
    for (size_t i = 0; i < layout.ft.size(); ++i) {
      const ForceTorqueSensorLayout& ft = layout.ft[i];
      const Eigen::Vector3d o = s.ft_site[i].p;
      Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
      for (int body = ft.body; body < m->nbody; ++body) {
        int up = body;
        while (up > ft.body) up = m->body_parentid[up];
        if (up != ft.body) continue;
        const double mass = m->body_mass[body];
        const Eigen::Vector3d c = s.com[body].p;
        const Eigen::Vector3d f = mass * ((b.com[body].p - 2 * c + a.com[body].p) / (h * h) - g);
        // angular momentum about the COM, I_world w, at k +- 1 from the rotations around them
        auto spin = [&](size_t j) -> Eigen::Vector3d {
          const Pose& q = samples[j].com[body];
          const Eigen::Matrix3d I = q.R * Vec3(m->body_inertia + 3 * body).asDiagonal() * q.R.transpose();
          return I * omega_world(samples[j - 1].com[body], q, samples[j + 1].com[body]);
        };
        force += f;
        torque += (c - o).cross(f) + (spin(k + 1) - spin(k - 1)) / (2 * h);
      }
      // the proximal side pushes the distal part with (force, torque): the reading is its opposite
      const Eigen::Matrix3d& R = s.ft_site[i].R;
      for (const spatial::Wrench* w : {&s.truth.ft[i], &s.sensors.ft[i]}) {
        worst_force = std::max(worst_force, (w->force + R.transpose() * force).norm());
        worst_torque = std::max(worst_torque, (w->torque + R.transpose() * torque).norm());
      }
    }
  }
  // measured 1.0e-3 rad/s, 1.9e-3 m/s^2, 1.3e-2 N, 1.7e-3 N m: bounds at 3x
  EXPECT_LT(worst_gyro, 3e-3) << "rad/s";
  EXPECT_LT(worst_accelerometer, 6e-3) << "m/s^2";
  EXPECT_LT(worst_force, 4e-2) << "N";
  EXPECT_LT(worst_torque, 5e-3) << "N m";
  std::printf("finite differences: gyro %.2e rad/s, accelerometer %.2e m/s^2, F/T %.2e N %.2e N m\n", worst_gyro,
              worst_accelerometer, worst_force, worst_torque);
  EXPECT_GT(largest_omega, 100 * 3e-3);  // a frame or sign mistake would show far above the bounds
  EXPECT_GT(largest_motion_acceleration, 100 * 6e-3);
}

TEST(Simulator, JointTorqueIsMotorPlusPassiveMinusArmatureTimesAcceleration) {
  Simulator sim(kRobotOnly);
  const mjModel* m = sim.model();
  const RobotLayout& layout = sim.layout();
  std::mt19937_64 rng(3);
  HoldRandomStaticPose(sim, rng);
  std::uniform_real_distribution<double> u(-1, 1);
  mjData* d = sim.mutable_data();
  for (int i = 0; i < m->nv; ++i) d->qvel[i] = 0.5 * u(rng);
  Eigen::VectorXd tau(layout.num_joints());
  for (int k = 0; k < layout.num_joints(); ++k) tau(k) = 0.3 * u(rng) * layout.joint_effort_limit[k];
  sim.SetJointTorqueCommand(tau);
  sim.Tick();
  ASSERT_EQ(d->ncon, 0);
  for (int k = 0; k < layout.num_joints(); ++k) {
    const int dof = layout.joint_dof_adr[k];
    const double expected = d->qfrc_actuator[dof] + d->qfrc_passive[dof] - m->dof_armature[dof] * d->qacc[dof];
    EXPECT_NEAR(sim.truth().joint_torque(k), expected, kExact) << layout.joint_names[k];
    EXPECT_NEAR(d->qfrc_actuator[dof], tau(k), kExact);
  }
}

TEST(Simulator, PushAppearsInTruthAsTheAppliedWrench) {
  Simulator sim(kRobotOnly);
  const RobotLayout& layout = sim.layout();
  Push push;
  push.link = "l_forearm";
  push.point_in_link << 0.01, 0.09, 0.02;
  push.force_world << 3, -2, 5;
  push.torque_world << 0.1, 0, -0.05;
  push.start_time = 0.005;
  push.duration = 0.010;
  sim.AddPush(push);
  Push unsensed = push;
  unsensed.link = "chest";
  unsensed.sensed_by_skin = false;
  sim.AddPush(unsensed);
  const int link = layout.FindLink("l_forearm");
  const int chest = layout.FindLink("chest");
  int active_ticks = 0;
  for (int tick = 0; tick < 30; ++tick) {
    sim.Tick();
    const TruthFrame& truth = sim.truth();
    const ExternalWrenchTruth& e = truth.external[link];
    const bool expected_active = push.ActiveAt(truth.time);
    ASSERT_EQ(e.active, expected_active) << "t = " << truth.time;
    if (!expected_active) {
      EXPECT_LT(e.wrench_at_point_in_world.force.norm(), kExact);
      EXPECT_TRUE(sim.sensors().skin.empty());
      continue;
    }
    ++active_ticks;
    EXPECT_LT((e.wrench_at_point_in_world.force - push.force_world).norm(), kExact);
    EXPECT_LT((e.wrench_at_point_in_world.torque - push.torque_world).norm(), kExact);
    EXPECT_LT((e.point_in_link - push.point_in_link).norm(), kExact);
    EXPECT_EQ(e.num_points, 1);
    EXPECT_LT((truth.external[chest].wrench_at_point_in_world.force - push.force_world).norm(), kExact);
    // The skin feels the sensed push only, at its point.
    ASSERT_EQ(sim.sensors().skin.size(), 1u);
    EXPECT_EQ(sim.sensors().skin[0].link, link);
    EXPECT_EQ(sim.sensors().skin[0].num_points, 1);
    EXPECT_LT((sim.sensors().skin[0].centroid_in_link - push.point_in_link).norm(), kExact);
    // J^T w of both pushes against MuJoCo's Jacobians at their points, at the truth's state
    const mjModel* m = sim.model();
    MjDataPtr d(mj_makeData(m));
    for (int k = 0; k < layout.num_joints(); ++k) d->qpos[layout.joint_qpos_adr[k]] = truth.q(k);
    mj_kinematics(m, d.get());
    mj_comPos(m, d.get());
    Eigen::VectorXd expected = Eigen::VectorXd::Zero(layout.num_joints());
    for (int l : {link, chest}) {
      const ExternalWrenchTruth& w = truth.external[l];
      std::vector<mjtNum> jacp(3 * m->nv), jacr(3 * m->nv);
      mj_jac(m, d.get(), jacp.data(), jacr.data(), w.point_world.data(), layout.link_body[l]);
      for (int k = 0; k < layout.num_joints(); ++k)
        for (int r = 0; r < 3; ++r)
          expected(k) += jacp[r * m->nv + layout.joint_dof_adr[k]] * w.wrench_at_point_in_world.force(r) +
                         jacr[r * m->nv + layout.joint_dof_adr[k]] * w.wrench_at_point_in_world.torque(r);
    }
    EXPECT_LT((truth.external_joint_torque - expected).norm(), 1e-10) << truth.time;
    EXPECT_GT(expected.norm(), 0.5);
  }
  EXPECT_EQ(active_ticks, 10);
  EXPECT_EQ(sim.truth().external_joint_torque.norm(), 0.0);  // after the pushes
}

// A ramped push (a slowly varying force): a trapezoid in time, 0 -> full over the ramp, held,
// full -> 0 over the last ramp; the truth carries the force that acts at each instant.
TEST(Simulator, ARampedPushRisesAndFallsLinearly) {
  Simulator sim(kRobotOnly);
  Push push;
  push.link = "l_hand";
  push.force_world << 2, -4, 6;
  push.start_time = 0.004;
  push.duration = 0.020;
  push.ramp_time = 0.008;
  sim.AddPush(push);
  const int hand = sim.layout().FindLink("l_hand");
  for (int tick = 0; tick < 30; ++tick) {
    sim.Tick();
    const double t = sim.truth().time;
    // by hand: 0 before 4 ms, (t - 4 ms) / 8 ms up to 12 ms, 1 up to 16 ms, (24 ms - t) / 8 ms to 24 ms
    double expected = 0;
    if (t >= 0.004 - 1e-12 && t < 0.024 - 1e-12)
      expected = t < 0.012 ? (t - 0.004) / 0.008 : t < 0.016 ? 1.0 : (0.024 - t) / 0.008;
    EXPECT_LT((sim.truth().external[hand].wrench_at_point_in_world.force - expected * push.force_world).norm(), 1e-9)
        << "t = " << t;
  }
  Push bad = push;
  bad.ramp_time = 0.011;  // more than half the duration
  EXPECT_THROW(sim.AddPush(bad), SimError);
}

TEST(Simulator, StandingRobotContactForcesCarryItsWeight) {
  Simulator sim(kFloatingScene);
  const RobotLayout& layout = sim.layout();
  ASSERT_TRUE(layout.floating_base);
  HoldController pd(sim);
  const double weight = mj_getTotalmass(sim.model()) * 9.81;
  double sum_normal = 0, sum_external_z = 0;
  int samples = 0;
  for (int tick = 0; tick < 2000; ++tick) {
    sim.SetJointTorqueCommand(pd.Update(sim));
    sim.Tick();
    if (tick < 1500) continue;
    const TruthFrame& truth = sim.truth();
    for (const ContactTruth& c : truth.contacts) {
      const std::string& name = layout.link_names[c.link];
      EXPECT_TRUE(name == "l_foot" || name == "r_foot") << "unexpected contact on " << name;
      EXPECT_EQ(c.other_link, -1);
      EXPECT_GT(c.normal_world.z(), 0.99);  // floor normal, into the foot
      sum_normal += c.force_on_link_world.dot(c.normal_world);
    }
    for (const ExternalWrenchTruth& e : truth.external) sum_external_z += e.wrench_at_point_in_world.force.z();
    ++samples;
  }
  // Quasi-static after 1.5 s: the mean vertical force over 0.5 s equals the weight up to
  // m * (change of COM velocity) / 0.5 s, well under 1 % here.
  EXPECT_NEAR(sum_normal / samples, weight, 0.01 * weight);
  EXPECT_NEAR(sum_external_z / samples, sum_normal / samples, 1e-6 * weight);
  EXPECT_GT(sim.truth().base_position_world.z(), 0.55);  // still standing
}

// The truth's ddq is the acceleration that moves the state, (dq(t + h) - dq(t)) / h = ddq(t),
// for every joint of the standing robot with joint damping (set after loading, as a user might),
// an elbow pressed into its limit and both feet on the floor.
TEST(Simulator, TheTruthsAccelerationMovesTheStateWithDampingLimitsAndContacts) {
  Simulator sim(kFloatingScene);
  mjModel* m = sim.mutable_model();
  for (int k = 0; k < sim.layout().num_joints(); ++k) m->dof_damping[sim.layout().joint_dof_adr[k]] = 0.2;
  HoldController pd(sim);
  const int elbow = sim.layout().FindJoint("l_elbow");
  const int elbow_joint = mj_name2id(m, mjOBJ_JOINT, "l_elbow");
  pd.input.joint_position_reference(elbow) = m->jnt_range[2 * elbow_joint + 1] + 0.3;  // beyond the limit
  double worst = 0;
  int ticks_at_limit = 0, ticks_with_contacts = 0;
  Eigen::VectorXd previous_dq, previous_ddq;
  for (int tick = 0; tick < 1500; ++tick) {
    sim.SetJointTorqueCommand(pd.Update(sim));
    sim.Tick();
    const mjData* d = sim.data();
    for (int c = 0; c < d->nefc; ++c)
      ticks_at_limit += d->efc_type[c] == mjCNSTR_LIMIT_JOINT && d->efc_id[c] == elbow_joint;
    ticks_with_contacts += d->ncon > 0;
    if (tick > 0)
      worst = std::max(worst, ((sim.truth().dq - previous_dq) / sim.timestep() - previous_ddq).cwiseAbs().maxCoeff());
    previous_dq = sim.truth().dq;
    previous_ddq = sim.truth().ddq;
  }
  EXPECT_LT(worst, 1e-9) << "rad/s^2";
  EXPECT_GT(ticks_at_limit, 500);
  EXPECT_GT(ticks_with_contacts, 1400);                               // from the first touch of the feet on
  EXPECT_GT(previous_dq.cwiseAbs().maxCoeff(), 1e-3);                 // still moving
  EXPECT_EQ(m->dof_damping[sim.layout().joint_dof_adr[elbow]], 0.0);  // moved out of the model
  {  // ... and still applied: the same run without it ends elsewhere
    Simulator undamped(kFloatingScene);
    HoldController pd_undamped(undamped);
    pd_undamped.input.joint_position_reference = pd.input.joint_position_reference;
    for (int tick = 0; tick < 1500; ++tick) {
      undamped.SetJointTorqueCommand(pd_undamped.Update(undamped));
      undamped.Tick();
    }
    EXPECT_GT((undamped.truth().q - sim.truth().q).cwiseAbs().maxCoeff(), 1e-3) << "rad";
  }
  // Negative control: the last state, its joints set moving at 2 rad/s, stepped by MuJoCo with
  // the damping left in its model breaks the identity, by Euler's implicit damping.
  mjModel* plain = mj_copyModel(nullptr, m);
  mjData* d = mj_copyData(nullptr, plain, sim.data());
  for (int k = 0; k < sim.layout().num_joints(); ++k) {
    plain->dof_damping[sim.layout().joint_dof_adr[k]] = 0.2;
    d->qvel[sim.layout().joint_dof_adr[k]] = k % 2 ? 2.0 : -2.0;
  }
  mj_forward(plain, d);
  const Eigen::VectorXd qvel = Eigen::Map<Eigen::VectorXd>(d->qvel, plain->nv);
  const Eigen::VectorXd qacc = Eigen::Map<Eigen::VectorXd>(d->qacc, plain->nv);
  mj_step(plain, d);
  const double implicit_gap =
      ((Eigen::Map<Eigen::VectorXd>(d->qvel, plain->nv) - qvel) / plain->opt.timestep - qacc).cwiseAbs().maxCoeff();
  EXPECT_GT(implicit_gap, 1e-3) << "rad/s^2";
  mj_deleteData(d);
  mj_deleteModel(plain);
}

TEST(Simulator, ExternalWrenchTruthEqualsSumOfContactForces) {
  Simulator sim(kFloatingScene);
  const RobotLayout& layout = sim.layout();
  HoldController pd(sim);
  for (int tick = 0; tick < 300; ++tick) {
    sim.SetJointTorqueCommand(pd.Update(sim));
    sim.Tick();
  }
  const TruthFrame& truth = sim.truth();
  int checked = 0;
  for (int link = 0; link < layout.num_links(); ++link) {
    const ExternalWrenchTruth& e = truth.external[link];
    spatial::Wrench sum;
    int n = 0;
    for (const ContactTruth& c : truth.contacts) {
      if (c.link != link) continue;
      sum.force += c.force_on_link_world;
      sum.torque += (c.position_world - e.point_world).cross(c.force_on_link_world);
      ++n;
    }
    EXPECT_EQ(n, e.num_points);
    EXPECT_LT((sum.force - e.wrench_at_point_in_world.force).norm(), 1e-8) << layout.link_names[link];
    EXPECT_LT((sum.torque - e.wrench_at_point_in_world.torque).norm(), 1e-8) << layout.link_names[link];
    checked += n > 0;
  }
  EXPECT_EQ(checked, 2);  // both feet
  // The skin reports the same links and centroids.
  ASSERT_EQ(sim.sensors().skin.size(), 2u);
  for (const sensors::SkinContact& s : sim.sensors().skin)
    EXPECT_LT((s.centroid_in_link - truth.external[s.link].point_in_link).norm(), kExact);
}

TEST(Simulator, FloatingBaseTwistIsTheRootBodysVelocityInTheWorld) {
  Simulator sim(kModels + "/icub_mjcf/icub_floating.xml");  // no floor: free flight
  mjData* d = sim.mutable_data();
  const RobotLayout& layout = sim.layout();
  const int v = layout.free_joint_dof_adr;
  const Eigen::Vector3d linear(0.3, -0.2, 0.5), angular_in_body(0.4, 0.1, -0.7);
  for (int i = 0; i < 3; ++i) {
    d->qvel[v + i] = linear(i);
    d->qvel[v + 3 + i] = angular_in_body(i);
  }
  const Eigen::Vector3d x0 = BodyPosition(d, layout.root_body);
  sim.Tick();
  const TruthFrame& t = sim.truth();
  EXPECT_LT((t.base_position_world - x0).norm(), 1e-15);
  EXPECT_LT((t.base_linear_velocity_world - linear).norm(), 1e-15);
  // MuJoCo's own world-frame angular velocity of the root body (mj_objectVelocity, [rot, lin])
  mjtNum velocity[6];
  mj_objectVelocity(sim.model(), sim.data(), mjOBJ_BODY, layout.root_body, velocity, 0);
  EXPECT_LT((t.base_angular_velocity_world - Vec3(velocity)).norm(), 1e-12);
  // the base moves by its twist: x(t + h) - x(t) = h v + O(h^2 g) (qpos is already at t + h)
  const Eigen::Vector3d x1 = Vec3(sim.data()->qpos + layout.free_joint_qpos_adr);
  EXPECT_LT(((x1 - x0) / sim.timestep() - linear).norm(), 0.02);
}

TEST(Simulator, IdenticalSeedsGiveIdenticalStreams) {
  SensorNoiseSettings noise = SensorNoiseSettings::Realistic();
  noise.seed = 99;
  Simulator a(kRobotOnly, noise), b(kRobotOnly, noise);
  for (int tick = 0; tick < 200; ++tick) {
    a.Tick();
    b.Tick();
    for (size_t i = 0; i < a.sensors().ft.size(); ++i) ASSERT_EQ(a.sensors().ft[i].force, b.sensors().ft[i].force);
    ASSERT_EQ(a.sensors().joint_positions, b.sensors().joint_positions);
    ASSERT_EQ(a.sensors().imu.angular_velocity, b.sensors().imu.angular_velocity);
  }
  // and the noise is really there
  EXPECT_GT((a.sensors().ft[0].force - a.truth().ft[0].force).norm(), 1e-3);
}

TEST(Simulator, BadInputIsAClearError) {
  auto expect_error = [](auto&& f, const std::vector<std::string>& fragments) {
    try {
      f();
      ADD_FAILURE() << "expected SimError";
    } catch (const SimError& e) {
      for (const auto& frag : fragments)
        EXPECT_NE(std::string(e.what()).find(frag), std::string::npos) << "'" << frag << "' not in: " << e.what();
    }
  };
  expect_error([] { Simulator("/no/such/scene.xml"); }, {"/no/such/scene.xml", "cannot be opened"});
  const std::string broken = (std::filesystem::path(test_support::TestTempDir()) / "broken_scene.xml").string();
  std::ofstream(broken) << "<mujoco><worldbody><body name=\"a\"><geom type=\"sphere\" size=\"-1\"/></body>";
  expect_error([&] { Simulator s(broken); }, {"broken_scene.xml"});
  Simulator sim(kRobotOnly);
  expect_error([&] { sim.Reset("nope"); }, {"unknown key 'nope'"});
  expect_error([&] { sim.SetJointTorqueCommand(Eigen::VectorXd::Zero(3)); }, {"expected 32 values, got 3"});
  Eigen::VectorXd nan_command = Eigen::VectorXd::Zero(32);
  nan_command(9) = std::nan("");
  expect_error([&] { sim.SetJointTorqueCommand(nan_command); }, {sim.layout().joint_names[9], "finite"});
  Push push;
  push.link = "l_tentacle";
  expect_error([&] { sim.AddPush(push); }, {"unknown robot link 'l_tentacle'"});
  // Divergence stops the run with MuJoCo's diagnosis.
  push.link = "l_hand";
  push.force_world << 0, 0, 1e30;
  push.duration = 1;
  sim.AddPush(push);
  expect_error(
      [&] {
        for (int i = 0; i < 10; ++i) sim.Tick();
      },
      {"simulation stopped in the step from t ="});
}

// Sensor faults act on what the robot's software receives and never on the truth: with an offset
// on one F/T axis and a dropout on one encoder, the same open-loop run gives the same truth to
// the bit and the same sensor frame but for those two channels in their windows.
TEST(Simulator, SensorFaultsNeverReachTheTruth) {
  Simulator plain(kRobotOnly), faulty(kRobotOnly);
  SensorChannelNames names;
  for (const auto& ft : faulty.layout().ft) names.ft_sensors.push_back(ft.name);
  names.joints = faulty.layout().joint_names;
  SensorFault offset, dropout;
  offset.channel = "ft." + names.ft_sensors[0] + ".torque.y";
  offset.kind = SensorFault::Kind::kOffset;
  offset.magnitude = 0.25;
  offset.start = 0.01;
  dropout.channel = "encoder." + names.joints[2];
  dropout.kind = SensorFault::Kind::kDropout;
  dropout.start = 0.02;
  dropout.duration = 0.01;
  faulty.SetSensorFaults(SensorFaults({offset, dropout}, names, 1));
  plain.Reset();
  faulty.Reset();
  double held = 0;
  for (int n = 0; n < 40; ++n) {
    plain.Tick();
    faulty.Tick();
    const double t = plain.sensors().time;
    ASSERT_EQ(plain.truth().joint_torque, faulty.truth().joint_torque) << t;
    ASSERT_EQ(plain.truth().q, faulty.truth().q) << t;
    const sensors::SensorFrame &a = plain.sensors(), &b = faulty.sensors();
    EXPECT_EQ(b.ft[0].torque.y(), a.ft[0].torque.y() + (t >= 0.01 - 1e-9 ? 0.25 : 0.0)) << t;
    EXPECT_EQ(b.ft[0].force, a.ft[0].force);
    for (size_t i = 1; i < a.ft.size(); ++i) EXPECT_EQ(b.ft[i].torque, a.ft[i].torque);
    const bool stale = t >= 0.02 - 1e-9 && t < 0.03 - 1e-9;
    if (!stale) held = a.joint_positions(2);
    EXPECT_EQ(b.joint_positions(2), held) << t;
    EXPECT_EQ(b.joint_positions(3), a.joint_positions(3));
  }
}

}  // namespace
}  // namespace forcesim::sim
