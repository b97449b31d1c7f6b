// Today's robots (iCubGenova02, 6 F/T; ergoCub SN001, 8 F/T) as the generator makes them: their
// static F/T readings against the distal weight computed by KDL from the URDF (no project code
// reads the URDF there), standing 5 s on their soles with each foot sensor carrying its share,
// and the README listing every repair the generator reports; and every form of the URDF F/T tag
// on a synthetic arm, through generator, simulator and estimator.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <kdl/tree.hpp>
#include <kdl/treefksolverpos_recursive.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <map>
#include <random>
#include <string>

#include "estimator/eog_data.h"
#include "estimator/eog_model.h"
#include "estimator/ft_prediction.h"
#include "estimator/kinematic_pass.h"
#include "estimator/wrench_pass.h"
#include "models/robot_config/robot_config.h"
#include "models/tools/sole_box.h"
#include "models/tools/urdf_to_mjcf.h"
#include "scenarios/session/estimator_bridge.h"
#include "sim/mujoco_eigen.h"
#include "sim/simulator.h"
#include "tests/support/files.h"
#include "tests/support/mjcf_options.h"

namespace forcesim {
namespace {

namespace fs = std::filesystem;
const std::string kModels = FORCESIM_MODELS_DIR;

struct NewRobot {
  std::string name;  // models/<name>/, <name>_urdf/, <name>_mjcf/
  int ft_sensors, joints, groups;
  double stand_kp, stand_kd;  // the joint PD that holds it standing [N m/rad], [N m s/rad]
  bool motors;                // its configuration has motors and transmissions
};
std::ostream& operator<<(std::ostream& os, const NewRobot& r) { return os << r.name; }
const NewRobot kNewRobots[] = {{"icub_genova02", 6, 32, 6, 400, 8, true}, {"ergocub_sn001", 8, 57, 8, 1000, 10, false}};

std::string Mjcf(const NewRobot& r, bool floating) {
  return kModels + "/" + r.name + "_mjcf/" + (floating ? "scene_floating.xml" : r.name + ".xml");
}

class NewRobots : public ::testing::TestWithParam<NewRobot> {};

TEST_P(NewRobots, ConfigurationLoadsWithItsSensorsAndActuation) {
  const robot::RobotConfig config = robot::LoadRobotConfig(kModels + "/" + GetParam().name + "/robot.yaml");
  EXPECT_EQ(config.ft_sensors.size(), static_cast<size_t>(GetParam().ft_sensors));
  EXPECT_EQ(config.joint_groups.size(), static_cast<size_t>(GetParam().groups));
  EXPECT_EQ(config.has_motors(), GetParam().motors);
  if (GetParam().motors) {
    EXPECT_EQ(config.actuation.motors.size(), static_cast<size_t>(GetParam().joints));  // one per joint
  } else {
    EXPECT_NE(config.ideal_actuation_reason.find("NO SOURCE"), std::string::npos);
  }
  for (bool floating : {false, true}) {
    const sim::Simulator sim(Mjcf(GetParam(), floating));
    EXPECT_EQ(sim.layout().num_joints(), GetParam().joints);
    EXPECT_EQ(sim.layout().ft.size(), static_cast<size_t>(GetParam().ft_sensors));
    EXPECT_EQ(sim.layout().floating_base, floating);
  }
}

// KDL's segments below `segment` (itself included).
void CollectSubtree(const KDL::SegmentMap::const_iterator& element, std::vector<std::string>& out) {
  out.push_back(element->first);
  for (const auto& child : GetTreeElementChildren(element->second)) CollectSubtree(child, out);
}

// Still, at random postures (contacts off): MuJoCo's raw F/T reading, the wrench of the parent on
// the distal subtree, equals minus the distal weight and its moment about the sensor origin, summed
// by KDL over the URDF's segments below the sensor joint.
TEST_P(NewRobots, StaticForceTorqueEqualsTheDistalWeightFromKdl) {
  const std::string urdf_file = kModels + "/" + GetParam().name + "_urdf/model.urdf";
  const urdf::ModelInterfaceSharedPtr urdf_model = urdf::parseURDFFile(urdf_file);
  ASSERT_TRUE(urdf_model) << urdf_file;
  KDL::Tree tree;
  ASSERT_TRUE(kdl_parser::treeFromUrdfModel(*urdf_model, tree));
  KDL::TreeFkSolverPos_recursive fk(tree);
  sim::MjModelPtr m = sim::LoadMujocoModel(Mjcf(GetParam(), false));
  m->opt.disableflags |= mjDSBL_CONTACT;
  sim::MjDataPtr d(mj_makeData(m.get()));
  const int root = mj_name2id(m.get(), mjOBJ_BODY, "root_link");
  std::mt19937_64 rng(25);
  int checked = 0;
  for (int trial = 0; trial < 3; ++trial) {
    KDL::JntArray q(tree.getNrOfJoints());
    for (const auto& [name, element] : tree.getSegments()) {
      const KDL::Joint& joint = GetTreeElementSegment(element).getJoint();
      if (joint.getType() == KDL::Joint::Fixed) continue;
      const int j = mj_name2id(m.get(), mjOBJ_JOINT, joint.getName().c_str());
      ASSERT_GE(j, 0) << joint.getName();
      const double lo = m->jnt_range[2 * j], hi = m->jnt_range[2 * j + 1];
      q(GetTreeElementQNr(element)) = d->qpos[m->jnt_qposadr[j]] =
          lo + std::uniform_real_distribution<double>(0, 1)(rng) * (hi - lo);
    }
    mju_zero(d->qvel, m->nv);
    mju_zero(d->qacc, m->nv);
    mj_inverse(m.get(), d.get());  // the still robot: sensors of the acceleration stage included
    const Eigen::Isometry3d X_world_root = [&] {
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.translation() = sim::BodyPosition(d.get(), root);
      X.linear() = sim::BodyRotation(d.get(), root);
      return X;
    }();
    const Eigen::Vector3d g(m->opt.gravity[0], m->opt.gravity[1], m->opt.gravity[2]);
    for (const auto& [name, element] : tree.getSegments()) {
      const KDL::Segment& segment = GetTreeElementSegment(element);
      const std::string sensor = segment.getJoint().getName();  // <sensor>_sensor in both URDFs
      if (segment.getJoint().getType() != KDL::Joint::Fixed || sensor.size() < 7 ||
          sensor.compare(sensor.size() - 7, 7, "_sensor") != 0)
        continue;
      const std::string ft = sensor.substr(0, sensor.size() - 7);
      const int site = mj_name2id(m.get(), mjOBJ_SITE, ft.c_str());
      const int force = mj_name2id(m.get(), mjOBJ_SENSOR, (ft + "_force").c_str());
      const int torque = mj_name2id(m.get(), mjOBJ_SENSOR, (ft + "_torque").c_str());
      ASSERT_TRUE(site >= 0 && force >= 0 && torque >= 0) << ft;
      const Eigen::Vector3d p = sim::Vec3(d->site_xpos + 3 * site);
      Eigen::Vector3d F = Eigen::Vector3d::Zero(), M = Eigen::Vector3d::Zero();
      std::vector<std::string> distal;
      CollectSubtree(tree.getSegments().find(name), distal);
      double mass = 0;
      for (const std::string& s : distal) {
        KDL::Frame X;
        ASSERT_GE(fk.JntToCart(q, X, s), 0) << s;
        const KDL::RigidBodyInertia& I = GetTreeElementSegment(tree.getSegments().at(s)).getInertia();
        const KDL::Vector c = X * I.getCOG();
        const Eigen::Vector3d com = X_world_root * Eigen::Vector3d(c.x(), c.y(), c.z());
        F -= I.getMass() * g;  // the parent holds the distal weight
        M -= (com - p).cross(I.getMass() * g);
        mass += I.getMass();
      }
      const Eigen::Matrix3d R_world_site = sim::Mat3(d->site_xmat + 9 * site);
      const Eigen::Vector3d f_mj = sim::Vec3(d->sensordata + m->sensor_adr[force]);
      const Eigen::Vector3d t_mj = sim::Vec3(d->sensordata + m->sensor_adr[torque]);
      EXPECT_LT((f_mj - R_world_site.transpose() * F).norm(), 1e-9) << ft << " (" << mass << " kg beyond)";
      EXPECT_LT((t_mj - R_world_site.transpose() * M).norm(), 1e-9) << ft;
      EXPECT_GT(mass, 0.2) << ft;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 3 * GetParam().ft_sensors);
}

// Standing on the floor from keyframe `stand`, held by a joint PD at the standing angles: after
// 5 s the base has moved less than 1 cm and tilted less than 0.02 rad (a stiff PD without gravity
// compensation sags by about 0.01 rad); the foot sensors carry the
// weight above them (their vertical forces sum to it within 1 %), each sensor's sign is its
// URDF measure_direction's (child_to_parent: the foot pushes the ankle up; parent_to_child:
// the ankle pushes the foot down), and on ergoCub front and rear share each foot's load.
TEST_P(NewRobots, StandsFiveSecondsOnItsSoles) {
  sim::Simulator sim(Mjcf(GetParam(), true));
  sim.Reset("stand");
  const sim::RobotLayout& layout = sim.layout();
  const Eigen::VectorXd q_stand = sim.home_joint_positions();
  const Eigen::Vector3d base0 = sim::BodyPosition(sim.data(), layout.root_body);
  const Eigen::Matrix3d R0 = sim::BodyRotation(sim.data(), layout.root_body);
  const int n = layout.num_joints();
  Eigen::VectorXd q = q_stand, dq = Eigen::VectorXd::Zero(n);
  std::vector<double> mean_fz(layout.ft.size(), 0);
  for (int tick = 0; tick < 5000; ++tick) {
    sim.SetJointTorqueCommand(GetParam().stand_kp * (q_stand - q) - GetParam().stand_kd * dq);
    sim.Tick();
    q = sim.sensors().joint_positions;
    dq = sim.truth().dq;
    if (tick < 4900) continue;  // the last 100 ms: vertical force in the world, as the sensor reads it
    for (size_t i = 0; i < layout.ft.size(); ++i)
      mean_fz[i] += (sim::Mat3(sim.data()->site_xmat + 9 * layout.ft[i].site) * sim.sensors().ft[i].force).z() / 100;
  }
  const Eigen::Vector3d drift = sim::BodyPosition(sim.data(), layout.root_body) - base0;
  const double tilt = Eigen::AngleAxisd(R0.transpose() * sim::BodyRotation(sim.data(), layout.root_body)).angle();
  std::cout << GetParam().name << ": after 5 s the base moved " << drift.norm() << " m and turned " << tilt << " rad\n";
  EXPECT_LT(drift.norm(), 0.01) << drift.transpose();
  EXPECT_LT(tilt, 0.02);
  // the weight above the foot sensors: the whole robot minus the bodies below them
  const mjModel* m = sim.model();
  double below = 0, feet = 0;
  std::map<std::string, double> per_foot;
  for (size_t i = 0; i < layout.ft.size(); ++i) {
    const std::string& name = layout.ft[i].name;
    if (name.find("foot") == std::string::npos) continue;
    below += m->body_subtreemass[layout.ft[i].body];
    const bool pushes_up = layout.ft[i].direction == spatial::FtMeasureDirection::kChildToParent;
    EXPECT_GT(pushes_up ? mean_fz[i] : -mean_fz[i], 0) << name << " reads " << mean_fz[i] << " N upward";
    feet += std::abs(mean_fz[i]);
    per_foot[name.substr(0, 1)] += std::abs(mean_fz[i]);
  }
  const double weight_above = (mj_getTotalmass(m) - below) * 9.81;
  EXPECT_NEAR(feet, weight_above, 0.01 * weight_above);
  EXPECT_NEAR(per_foot["l"], per_foot["r"], 0.2 * weight_above);  // both feet carry it
  for (size_t i = 0; i < layout.ft.size(); ++i) {
    const std::string& name = layout.ft[i].name;
    if (name.find("front") == std::string::npos && name.find("rear") == std::string::npos) continue;
    EXPECT_GT(std::abs(mean_fz[i]), 0.1 * per_foot[name.substr(0, 1)]) << name << " carries almost nothing";
  }
}

// share_identical_geoms: a mesh's inertia box is one geom that collides and is drawn (group 2, the
// URDF's colour); no body keeps a visual geom equal to one of its collision geoms, and the models
// collide with the same geometry as without the option.
TEST_P(NewRobots, IdenticalVisualAndCollisionGeomsAreOne) {
  models::MjcfOptions options = models::LoadMjcfOptions(kModels + "/" + GetParam().name + "_mjcf/generate.yaml");
  ASSERT_TRUE(options.share_identical_geoms);
  const auto load = [&](bool share) {
    options.share_identical_geoms = share;
    const fs::path file = fs::path(test_support::TestTempDir()) / (GetParam().name + (share ? "_shared.xml" : ".xml"));
    std::ofstream(file) << models::GenerateMjcf(options, options.outputs[1]);
    return sim::LoadMujocoModel(file.string());
  };
  const sim::MjModelPtr shared = load(true), separate = load(false);
  int drawn_colliding = 0, colliding_shared = 0, colliding_separate = 0;
  for (int g = 0; g < shared->ngeom; ++g) {
    const bool collides = shared->geom_contype[g] != 0;
    colliding_shared += collides;
    drawn_colliding += collides && shared->geom_group[g] == 2;
  }
  for (int g = 0; g < separate->ngeom; ++g) colliding_separate += separate->geom_contype[g] != 0;
  EXPECT_EQ(colliding_shared, colliding_separate);              // the same collision geometry
  EXPECT_EQ(separate->ngeom - shared->ngeom, drawn_colliding);  // each shared geom replaced a visual one
  EXPECT_GT(drawn_colliding, 30);
}

// The model's README lists every repair the generator reports for it.
TEST_P(NewRobots, ReadmeListsEveryRepair) {
  const std::string folder = kModels + "/" + GetParam().name + "_mjcf";
  const models::MjcfOptions options = models::LoadMjcfOptions(folder + "/generate.yaml");
  std::vector<std::string> repairs;
  models::GenerateMjcf(options, options.outputs[0], &repairs);
  const std::string readme = test_support::ReadFile(folder + "/README.md");
  EXPECT_GT(repairs.size(), 10u);
  for (const std::string& repair : repairs)
    EXPECT_NE(readme.find("- " + repair + "\n"), std::string::npos) << "not in " << folder << "/README.md: " << repair;
}

// A foot link's sole box by hand: one collision box 0.2 x 0.1 x 0.05 m centred 3 cm above a sole
// frame turned 0.3 rad about z: the footprint's bounding rectangle in the sole plane, the bottom
// face on it; geometry below the plane is refused, naming the sole frame's direction.
TEST(SoleBox, FootprintOnTheSolePlaneAndGeometryBelowItRefused) {
  models::LinkBox foot;
  foot.X_link_box.translation() << 0.05, 0, 0.03;
  foot.half_size << 0.1, 0.05, 0.025;
  Eigen::Isometry3d X_link_sole = Eigen::Isometry3d::Identity();
  X_link_sole.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const models::LinkBox sole = models::FlatSoleBox({foot}, X_link_sole, 0.01);
  // the foot's corners (+-0.1, +-0.05) seen from axes turned by 0.3 rad
  const double c = std::cos(0.3), s = std::sin(0.3);
  EXPECT_NEAR(sole.half_size.x(), 0.1 * c + 0.05 * s, 1e-12);
  EXPECT_NEAR(sole.half_size.y(), 0.1 * s + 0.05 * c, 1e-12);
  EXPECT_NEAR(sole.half_size.z(), 0.005, 1e-15);
  const Eigen::Vector3d centre_in_sole = X_link_sole.inverse() * sole.X_link_box.translation();
  EXPECT_NEAR(centre_in_sole.x(), 0.05 * c, 1e-12);
  EXPECT_NEAR(centre_in_sole.y(), -0.05 * s, 1e-12);
  EXPECT_NEAR(centre_in_sole.z(), 0.005, 1e-15);  // bottom face at z = 0
  EXPECT_LT((sole.X_link_box.linear() - X_link_sole.linear()).norm(), 1e-15);
  foot.X_link_box.translation().z() = -0.03;  // the foot below its sole: the frame's z points out
  try {
    models::FlatSoleBox({foot}, X_link_sole, 0.01);
    FAIL() << "geometry below the sole plane was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("z axis to point into the foot"), std::string::npos) << e.what();
  }
}

// The standing keyframe refuses a posture whose soles are not on one plane, and one whose centre
// of mass is outside the soles, naming the options file and the field.
TEST(StandingKeyframe, UnevenSolesAndAnUnbalancedPostureAreRefused) {
  models::MjcfOptions options = models::LoadMjcfOptions(kModels + "/icub_genova02_mjcf/generate.yaml");
  const auto refusal = [&](std::vector<std::pair<std::string, double>> standing) {
    options.standing = std::move(standing);
    try {
      models::GenerateMjcf(options, options.outputs[1]);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string uneven = refusal({{"l_knee", -0.5}});  // one knee bent: that sole lifts and tilts
  EXPECT_NE(uneven.find("generate.yaml: standing: sole"), std::string::npos) << uneven;
  EXPECT_NE(uneven.find("not flat on the floor"), std::string::npos) << uneven;
  // hips and ankles bent the same way: flat soles, the body far in front of them
  const std::string leaning = refusal({{"l_hip_pitch", 0.3},
                                       {"l_knee", -0.6},
                                       {"l_ankle_pitch", 0.3},
                                       {"r_hip_pitch", 0.3},
                                       {"r_knee", -0.6},
                                       {"r_ankle_pitch", 0.3}});
  EXPECT_NE(leaning.find("outside the support polygon"), std::string::npos) << leaning;
  EXPECT_EQ(refusal({{"l_hip_pitch", 0.3},
                     {"l_knee", -0.6},
                     {"l_ankle_pitch", -0.3},
                     {"r_hip_pitch", 0.3},
                     {"r_knee", -0.6},
                     {"r_ankle_pitch", -0.3}}),
            "accepted");  // a squat: the centre of mass stays above the soles
}

// Every form of the URDF F/T sensor tag (frame child, parent or sensor; measure_direction
// child_to_parent or parent_to_child) on a small synthetic arm: the simulator's reading and the
// estimator's no-contact prediction both equal the distal weight's wrench computed here by hand
// (a one-hinge chain's poses, the lower link's weight and its moment), in the named frame and sense.
struct FtConvention {
  std::string frame, direction;
};
class FtConventions : public ::testing::TestWithParam<FtConvention> {};

std::string SyntheticArmUrdf(const FtConvention& c) {
  const std::string inertia = "<inertia ixx='0.01' iyy='0.02' izz='0.015' ixy='0' ixz='0' iyz='0'/>";
  return "<robot name='arm'><link name='base'><inertial><mass value='1'/>" + inertia + "</inertial></link>" +
         "<link name='imu_frame'/><joint name='imu_joint' type='fixed'><parent link='base'/><child link='imu_frame'/>"
         "</joint><link name='upper'><inertial><mass value='1'/>" +
         inertia + "</inertial></link>" +
         "<joint name='shoulder' type='revolute'><parent link='base'/><child link='upper'/><axis xyz='0 1 0'/>"
         "<limit lower='-2' upper='2' effort='50' velocity='1'/></joint>"
         "<link name='lower'><inertial><origin xyz='0.05 0.02 -0.1'/><mass value='2'/>" +
         inertia + "</inertial></link>" +
         "<joint name='arm_ft_joint' type='fixed'><parent link='upper'/><child link='lower'/>"
         "<origin xyz='0 0 -0.2' rpy='0.3 0 0.5'/></joint>"
         "<sensor name='arm_ft' type='force_torque'><parent joint='arm_ft_joint'/><force_torque><frame>" +
         c.frame + "</frame><measure_direction>" + c.direction + "</measure_direction></force_torque>" +
         (c.frame == "sensor" ? "<origin xyz='0.01 0 -0.02' rpy='0 0.4 0'/>" : "") + "</sensor></robot>";
}

// The expected reading at shoulder angle q, by hand: the parent holds the lower link's weight.
spatial::Wrench ExpectedReading(const FtConvention& c, double q) {
  const Eigen::Isometry3d X_world_upper(Eigen::AngleAxisd(q, Eigen::Vector3d::UnitY()));
  Eigen::Isometry3d X_upper_lower = Eigen::Isometry3d::Identity();
  X_upper_lower.translation() << 0, 0, -0.2;
  X_upper_lower.linear() =
      (Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();  // rpy = (0.3, 0, 0.5)
  const Eigen::Isometry3d X_world_lower = X_world_upper * X_upper_lower;
  Eigen::Isometry3d X_lower_sensor = Eigen::Isometry3d::Identity();
  X_lower_sensor.translation() << 0.01, 0, -0.02;
  X_lower_sensor.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Isometry3d X_world_frame = c.frame == "child"    ? X_world_lower
                                          : c.frame == "parent" ? X_world_upper
                                                                : X_world_lower * X_lower_sensor;
  const Eigen::Vector3d weight(0, 0, -2 * 9.81), com = X_world_lower * Eigen::Vector3d(0.05, 0.02, -0.1);
  const Eigen::Vector3d p = X_world_frame.translation();
  const double sense = c.direction == "parent_to_child" ? 1 : -1;  // parent on child, or its reaction
  spatial::Wrench w;
  w.force = sense * X_world_frame.linear().transpose() * (-weight);
  w.torque = sense * X_world_frame.linear().transpose() * (-(com - p).cross(weight));
  return w;
}

TEST_P(FtConventions, SimulatorAndEstimatorReadTheDistalWeightInTheTagsFrameAndSense) {
  const fs::path dir = fs::path(test_support::TestTempDir()) / (GetParam().frame + "_" + GetParam().direction);
  fs::create_directories(dir);
  std::ofstream(dir / "arm.urdf") << SyntheticArmUrdf(GetParam());
  const models::MjcfOptions options = test_support::SyntheticMjcfOptions(dir, "arm");
  models::WriteMjcfFiles(options);
  sim::Simulator sim((dir / "arm.xml").string());
  estimator::EogOptions eog;
  eog.fixed_base = true;
  eog.base_link = "base";
  eog.gravity_in_base = sim.gravity_in_root_link();
  const estimator::EogModel model(estimator::LoadRobotDescription(options.urdf), eog);
  const scenarios::session::SimEstimatorMap maps(model, sim.layout());
  estimator::EogMeasurements measurements(model);
  estimator::EogData data(model);
  for (double q : {0.0, 0.7, -1.2}) {
    mjData* d = sim.mutable_data();
    mj_resetData(sim.model(), d);
    d->qpos[sim.layout().joint_qpos_adr[0]] = q;
    mj_inverse(sim.model(), d);  // the torque that holds it still
    sim.SetJointTorqueCommand(Eigen::VectorXd::Constant(1, d->qfrc_inverse[sim.layout().joint_dof_adr[0]]));
    sim.Tick();  // the sensors describe the state at the start of the tick
    const spatial::Wrench expected = ExpectedReading(GetParam(), q);
    EXPECT_LT((sim.sensors().ft[0].force - expected.force).norm(), 1e-9) << "q " << q;
    EXPECT_LT((sim.sensors().ft[0].torque - expected.torque).norm(), 1e-9) << "q " << q;
    scenarios::session::CopySensorFrame(sim.sensors(), maps, measurements);
    scenarios::session::CopyExactDerivatives(sim.truth(), maps, measurements);
    estimator::ComputeKinematics(model, measurements, data);
    estimator::ComputeWrenches(model, measurements, data);
    estimator::PredictForceTorque(model, data);
    EXPECT_LT((data.predicted_ft[0].force - expected.force).norm(), 1e-9) << "q " << q;
    EXPECT_LT((data.predicted_ft[0].torque - expected.torque).norm(), 1e-9) << "q " << q;
  }
}

INSTANTIATE_TEST_SUITE_P(
    EveryTagForm, FtConventions,
    ::testing::Values(FtConvention{"child", "child_to_parent"}, FtConvention{"child", "parent_to_child"},
                      FtConvention{"parent", "child_to_parent"}, FtConvention{"parent", "parent_to_child"},
                      FtConvention{"sensor", "child_to_parent"}, FtConvention{"sensor", "parent_to_child"}),
    [](const auto& info) { return info.param.frame + "_" + info.param.direction; });

INSTANTIATE_TEST_SUITE_P(TodaysRobots, NewRobots, ::testing::ValuesIn(kNewRobots),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace forcesim
