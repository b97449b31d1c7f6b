// The generated MJCF against the URDF it comes from: both are loaded by their own parser
// (urdfdom, MuJoCo's compiler) and every number that must agree is compared.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "estimator/robot_description.h"
#include "models/tools/urdf_to_mjcf.h"
#include "sim/mujoco_eigen.h"
#include "sim/robot_layout.h"
#include "tests/support/files.h"
#include "tests/support/icub.h"
#include "tests/support/mjcf_options.h"

namespace forcesim {
namespace {

namespace fs = std::filesystem;
const std::string kModels = FORCESIM_MODELS_DIR;
const std::string kUrdf = kModels + "/icub_urdf/icub.urdf";
const std::string kOptions = kModels + "/icub_mjcf/generate.yaml";

// Same numbers through two parsers: only MuJoCo's eigen-decomposition of the inertia and
// quaternion round trips add round-off (~1e-16 relative).
constexpr double kTol = 1e-9;

using test_support::ReadFile;

Eigen::Matrix3d QuatToMatrix(const mjtNum* q) { return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix(); }

// One generated model and what its URDF says independently of the project's reader: the
// number of links with mass and their total (summed from the URDF text by hand, 2026-12-22),
// the hinges, the F/T sensors, the IMU frame, and whether a robot configuration's motors drive it.
struct GeneratedModel {
  std::string folder, file, urdf, config;  // config: models/<robot>/robot.yaml
  int bodies;                              // links with a body: with mass, plus massless moving links
  double total_mass;                       // [kg]
  int hinges, ft_sensors;
  std::string imu_site;
  bool motors;
};
std::ostream& operator<<(std::ostream& os, const GeneratedModel& g) { return os << g.file; }

const GeneratedModel kGeneratedModels[] = {
    // 46 URDF links, 9 of them massless frames; icub_params.md 25.9449 kg + 6 x 1 g repairs
    {"icub_mjcf", "icub.xml", "icub_urdf/icub.urdf", "icub", 37, 25.95087, 32, 4, "imu_frame", true},
    {"icub_mjcf", "icub_floating.xml", "icub_urdf/icub.urdf", "icub", 37, 25.95087, 32, 4, "imu_frame", true},
    // 161 URDF links, 39 with mass
    {"icub_genova02_mjcf", "icub_genova02.xml", "icub_genova02_urdf/model.urdf", "icub_genova02", 39, 33.0582287, 32, 6,
     "imu_frame", true},
    {"icub_genova02_mjcf", "icub_genova02_floating.xml", "icub_genova02_urdf/model.urdf", "icub_genova02", 39,
     33.0582287, 32, 6, "imu_frame", true},
    // 204 URDF links, 66 with mass
    {"ergocub_sn001_mjcf", "ergocub_sn001.xml", "ergocub_sn001_urdf/model.urdf", "ergocub_sn001", 66,
     56.650650198202726, 57, 8, "waist_imu_0", false},
    {"ergocub_sn001_mjcf", "ergocub_sn001_floating.xml", "ergocub_sn001_urdf/model.urdf", "ergocub_sn001", 66,
     56.650650198202726, 57, 8, "waist_imu_0", false},
};

class ModelConsistency : public ::testing::TestWithParam<GeneratedModel> {
 protected:
  void SetUp() override {
    robot_ = estimator::LoadRobotDescription(kModels + "/" + GetParam().urdf);
    model_ = sim::LoadMujocoModel(kModels + "/" + GetParam().folder + "/" + GetParam().file);
    data_.reset(mj_makeData(model_.get()));
    mj_forward(model_.get(), data_.get());  // at qpos0: all hinges at 0
  }
  int Body(const std::string& name) const { return mj_name2id(model_.get(), mjOBJ_BODY, name.c_str()); }
  // Pose of the URDF root link in the MuJoCo world at qpos0.
  Eigen::Isometry3d WorldFromRoot() const {
    const int root = Body(robot_.links[robot_.root_link].name);
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = sim::BodyPosition(data_.get(), root);
    X.linear() = sim::BodyRotation(data_.get(), root);
    return X;
  }

  models::MjcfOptions Options() const {
    return models::LoadMjcfOptions(kModels + "/" + GetParam().folder + "/generate.yaml");
  }

  estimator::RobotDescription robot_;
  sim::MjModelPtr model_;
  sim::MjDataPtr data_;
};

TEST_P(ModelConsistency, MassPropertiesAgreePerLink) {
  const mjModel* m = model_.get();
  int compared = 0;
  for (const estimator::LinkDescription& link : robot_.links) {
    const int b = Body(link.name);
    if (b < 0) {
      // a fused frame: must be massless (the generator refuses otherwise)
      EXPECT_EQ(link.mass, 0.0) << link.name;
      continue;
    }
    ++compared;
    EXPECT_NEAR(m->body_mass[b], link.mass, kTol) << link.name;
    if (link.mass == 0) continue;
    EXPECT_LT((sim::Vec3(m->body_ipos + 3 * b) - link.com_in_link).norm(), kTol) << link.name;
    const Eigen::Matrix3d R = QuatToMatrix(m->body_iquat + 4 * b);
    const Eigen::Matrix3d I = R * sim::Vec3(m->body_inertia + 3 * b).asDiagonal() * R.transpose();
    EXPECT_LT((I - link.inertia_about_com_in_link).norm(), kTol * link.inertia_about_com_in_link.norm()) << link.name;
  }
  EXPECT_EQ(compared, GetParam().bodies);  // the other URDF links: massless frames fused into sites
  EXPECT_NEAR(mj_getTotalmass(m), robot_.TotalMass(), kTol);
  EXPECT_NEAR(robot_.TotalMass(), GetParam().total_mass, 1e-7);
}

TEST_P(ModelConsistency, LinkFramesAgreeAtZeroPose) {
  const auto X_root_link = robot_.ZeroPosePoses();
  const Eigen::Isometry3d X_world_root = WorldFromRoot();
  for (size_t i = 0; i < robot_.links.size(); ++i) {
    const Eigen::Isometry3d X = X_world_root * X_root_link[i];
    const int b = Body(robot_.links[i].name);
    const int s = mj_name2id(model_.get(), mjOBJ_SITE, robot_.links[i].name.c_str());
    ASSERT_TRUE(b >= 0 || s >= 0) << robot_.links[i].name << " is neither a body nor a site";
    const Eigen::Vector3d p = b >= 0 ? Eigen::Vector3d(sim::BodyPosition(data_.get(), b))
                                     : Eigen::Vector3d(sim::Vec3(data_->site_xpos + 3 * s));
    const Eigen::Matrix3d R = b >= 0 ? Eigen::Matrix3d(sim::BodyRotation(data_.get(), b))
                                     : Eigen::Matrix3d(sim::Mat3(data_->site_xmat + 9 * s));
    // a frame link named as an F/T sensor is that sensor's site (the generator's repair); ergoCub
    // SN001's URDF gives such a frame and its sensor tag orientations 7e-6 rad apart
    const bool sensor_site = b < 0 && robot_.FindForceTorqueSensor(robot_.links[i].name) >= 0;
    EXPECT_LT((p - X.translation()).norm(), kTol) << robot_.links[i].name;
    EXPECT_LT((R - X.linear()).norm(), sensor_site ? 1e-5 : kTol) << robot_.links[i].name;
  }
}

TEST_P(ModelConsistency, JointsAxesLimitsAndMotorsAgree) {
  const mjModel* m = model_.get();
  int hinges = 0;
  for (const estimator::JointDescription& joint : robot_.joints) {
    if (!joint.movable()) continue;
    ++hinges;
    const int j = mj_name2id(m, mjOBJ_JOINT, joint.name.c_str());
    ASSERT_GE(j, 0) << joint.name;
    EXPECT_EQ(m->jnt_type[j], mjJNT_HINGE);
    EXPECT_EQ(m->jnt_bodyid[j], Body(robot_.links[joint.child_link].name)) << joint.name;
    EXPECT_LT((sim::Vec3(m->jnt_axis + 3 * j) - joint.axis_in_child).norm(), kTol) << joint.name;
    EXPECT_LT(sim::Vec3(m->jnt_pos + 3 * j).norm(), kTol) << joint.name;  // joint frame = child frame
    EXPECT_TRUE(m->jnt_limited[j]) << joint.name;
    EXPECT_NEAR(m->jnt_range[2 * j], joint.lower, kTol) << joint.name;
    EXPECT_NEAR(m->jnt_range[2 * j + 1], joint.upper, kTol) << joint.name;
    // the URDF's damping="1" has no physical source: the joints get generate.yaml's (0); the
    // motors' friction lives on their tendons
    EXPECT_NEAR(m->dof_damping[m->jnt_dofadr[j]], Options().joint_damping, kTol) << joint.name;
    const int a = mj_name2id(m, mjOBJ_ACTUATOR, joint.name.c_str());
    ASSERT_GE(a, 0) << "no motor named after " << joint.name;
    EXPECT_EQ(m->actuator_trnid[2 * a], j);
    EXPECT_NEAR(m->actuator_ctrlrange[2 * a + 1], joint.effort, kTol) << joint.name;
    EXPECT_NEAR(m->actuator_ctrlrange[2 * a], -joint.effort, kTol) << joint.name;
  }
  EXPECT_EQ(hinges, GetParam().hinges);
  // an ideal torque motor per joint, and a motor per tendon where the motors are modelled
  EXPECT_EQ(m->nu, GetParam().motors ? 2 * hinges : hinges);
  if (!GetParam().motors)  // the stand-in rotor inertia of generate.yaml on every hinge
    for (int d = 0; d < m->nv; ++d)
      if (m->dof_jntid[d] >= 0 && m->jnt_type[m->dof_jntid[d]] == mjJNT_HINGE)
        EXPECT_EQ(m->dof_armature[d], Options().stand_in_armature) << d;
}

// The motors' tendons against the robot configuration by hand: coefficients = N M2J^-1 row by
// row, friction on the tendon, and each hinge's armature = sum over its motors of I_m g^2 (the
// diagonal of G^T I_m G, eq. 5.18) from the tendons' own coefficients.
TEST_P(ModelConsistency, MotorTendonsAndArmatureFollowTheTransmissions) {
  if (!GetParam().motors) GTEST_SKIP() << "no motors in this model (ideal joint torques)";
  const mjModel* m = model_.get();
  const actuation::ActuationParameters actuation =
      robot::LoadRobotConfig(kModels + "/" + GetParam().config + "/robot.yaml").actuation;
  Eigen::VectorXd armature = Eigen::VectorXd::Zero(m->njnt);
  int tendons = 0;
  for (const actuation::TransmissionParameters& t : actuation.transmissions) {
    const Eigen::MatrixXd J2M = t.motor_to_joint.inverse();
    for (size_t r = 0; r < t.motors.size(); ++r) {
      const actuation::BrushlessMotorParameters& motor = actuation.motors[actuation.FindMotor(t.motors[r])];
      const int tendon = mj_name2id(m, mjOBJ_TENDON, motor.name.c_str());
      ASSERT_GE(tendon, 0) << motor.name;
      ++tendons;
      EXPECT_EQ(m->tendon_damping[tendon], motor.viscous_friction) << motor.name;
      EXPECT_EQ(m->tendon_frictionloss[tendon], motor.static_friction) << motor.name;
      for (size_t c = 0; c < t.joints.size(); ++c) {
        const int j = mj_name2id(m, mjOBJ_JOINT, t.joints[c].c_str());
        double coef = 0;
        for (int w = m->tendon_adr[tendon]; w < m->tendon_adr[tendon] + m->tendon_num[tendon]; ++w)
          if (m->wrap_objid[w] == j) coef = m->wrap_prm[w];
        EXPECT_NEAR(coef, t.gear_ratio(r) * J2M(r, c), 1e-9) << motor.name << " on " << t.joints[c];
        armature(j) += motor.rotor_inertia * coef * coef;
      }
      const int a = mj_name2id(m, mjOBJ_ACTUATOR, motor.name.c_str());
      ASSERT_GE(a, 0) << motor.name;
      EXPECT_EQ(m->actuator_trntype[a], mjTRN_TENDON);
      EXPECT_EQ(m->actuator_trnid[2 * a], tendon);
    }
  }
  EXPECT_EQ(tendons, 32);
  for (int j = 0; j < m->njnt; ++j)
    if (m->jnt_type[j] == mjJNT_HINGE) {
      EXPECT_NEAR(m->dof_armature[m->jnt_dofadr[j]], armature(j), 1e-12) << j;
    }
  // the shoulder's motors reflect several times an uncoupled joint's 100^2 I_m
  EXPECT_GT(m->dof_armature[m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "l_shoulder_pitch")]], 0.5);
}

TEST_P(ModelConsistency, SensorFramesAgree) {
  const auto X_root_link = robot_.ZeroPosePoses();
  const Eigen::Isometry3d X_world_root = WorldFromRoot();
  ASSERT_EQ(robot_.ft_sensors.size(), static_cast<size_t>(GetParam().ft_sensors));
  for (const estimator::ForceTorqueSensorDescription& ft : robot_.ft_sensors) {
    const estimator::JointDescription& joint = robot_.joints[ft.joint];
    const Eigen::Isometry3d X = X_world_root * X_root_link[joint.child_link] * ft.X_child_sensor;
    const int s = mj_name2id(model_.get(), mjOBJ_SITE, ft.name.c_str());
    ASSERT_GE(s, 0) << ft.name;
    // the site sits on the distal body of the split link
    EXPECT_EQ(model_->site_bodyid[s], Body(robot_.links[joint.child_link].name)) << ft.name;
    EXPECT_LT((sim::Vec3(data_->site_xpos + 3 * s) - X.translation()).norm(), kTol) << ft.name;
    EXPECT_LT((sim::Mat3(data_->site_xmat + 9 * s) - X.linear()).norm(), kTol) << ft.name;
  }
  const sim::RobotLayout layout = sim::DiscoverRobotLayout(model_.get(), GetParam().file);
  EXPECT_EQ(layout.imu.site_name, GetParam().imu_site);
  EXPECT_EQ(layout.ft.size(), static_cast<size_t>(GetParam().ft_sensors));
  // the URDF's measure_direction: iCub's all child_to_parent; ergoCub SN001's 4 of 8
  // parent_to_child (the feet's), counted in its text
  int parent_to_child = 0;
  for (const auto& ft : layout.ft) {
    const int i = robot_.FindForceTorqueSensor(ft.name);
    ASSERT_GE(i, 0) << ft.name;
    EXPECT_EQ(ft.direction, robot_.ft_sensors[i].direction) << ft.name;
    parent_to_child += ft.direction == spatial::FtMeasureDirection::kParentToChild;
  }
  EXPECT_EQ(parent_to_child, GetParam().folder == "ergocub_sn001_mjcf" ? 4 : 0);
}

INSTANTIATE_TEST_SUITE_P(EveryRobot, ModelConsistency, ::testing::ValuesIn(kGeneratedModels), [](const auto& info) {
  std::string name = info.param.file.substr(0, info.param.file.size() - 4);
  return name;
});

TEST(GeneratedMjcf, CommittedFilesAreUpToDate) {
  for (const char* folder : {"icub_mjcf", "icub_genova02_mjcf", "ergocub_sn001_mjcf"}) {
    const auto options = models::LoadMjcfOptions(kModels + "/" + folder + "/generate.yaml");
    const fs::path tmp = fs::path(test_support::TestTempDir()) / folder;
    fs::create_directories(tmp);
    const auto written = models::WriteMjcfFiles(options, tmp.string());
    ASSERT_EQ(written.size(), options.outputs.size());
    for (const auto& output : options.outputs) {
      const std::string committed = ReadFile(kModels + "/" + folder + "/" + output.file);
      const std::string fresh = ReadFile((tmp / output.file).string());
      EXPECT_FALSE(fresh.empty());
      EXPECT_TRUE(committed == fresh) << "models/" << folder << "/" << output.file
                                      << " is stale: run `cmake --build build --target regenerate_mjcf` and commit";
    }
  }
}

// Without a robot configuration (a robot without sourced motors): no motor tendons and their
// actuators, no armature; the same bodies, joints, F/T sites and joint-torque actuators.
TEST(GeneratedMjcf, WithoutARobotConfigurationTheModelHasNoMotors) {
  auto options = models::LoadMjcfOptions(kOptions);
  options.robot_config.clear();
  const fs::path tmp = fs::path(test_support::TestTempDir()) / "no_motors";
  fs::create_directories(tmp);
  const std::string xml = models::GenerateMjcf(options, options.outputs[0]);
  std::ofstream(tmp / "icub_ideal.xml") << xml;
  char error[1000] = "";
  mjModel* ideal = mj_loadXML((tmp / "icub_ideal.xml").c_str(), nullptr, error, sizeof error);
  ASSERT_NE(ideal, nullptr) << error;
  const sim::MjModelPtr motors = sim::LoadMujocoModel(kModels + "/icub_mjcf/icub.xml");
  EXPECT_EQ(ideal->ntendon, 0);
  EXPECT_GT(motors->ntendon, 0);
  EXPECT_EQ(ideal->nu, motors->nu - motors->ntendon);  // the joints' torque actuators only
  EXPECT_EQ(ideal->nbody, motors->nbody);
  EXPECT_EQ(ideal->njnt, motors->njnt);
  EXPECT_EQ(ideal->nsite, motors->nsite);
  for (int d = 0; d < ideal->nv; ++d) EXPECT_EQ(ideal->dof_armature[d], 0.0) << d;
  mj_deleteModel(ideal);
}

// The inertia box of a mesh link: MuJoCo, computing a box geom's inertia from its size and mass,
// gives back the link's principal moments (an independent computation); a flat inertia clamps.
TEST(GeneratedMjcf, AnInertiaBoxHasTheLinksMassAndInertia) {
  Eigen::Matrix3d R = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Vector3d moments(0.012, 0.009, 0.005);  // [kg m^2], meeting the triangle inequalities
  const double mass = 1.7;
  const models::InertiaBox box = models::InertiaBoxOf(mass, R * moments.asDiagonal() * R.transpose());
  EXPECT_FALSE(box.clamped);
  EXPECT_NEAR((box.R_link_box.transpose() * box.R_link_box - Eigen::Matrix3d::Identity()).norm(), 0, 1e-12);
  EXPECT_NEAR(box.R_link_box.determinant(), 1, 1e-12);
  const fs::path file = fs::path(test_support::TestTempDir()) / "inertia_box.xml";
  std::ofstream xml(file);
  xml << std::setprecision(17) << "<mujoco><worldbody><body><freejoint/><geom type='box' size='" << box.size.x() / 2
      << " " << box.size.y() / 2 << " " << box.size.z() / 2 << "' mass='" << mass << "'/></body></worldbody></mujoco>";
  xml.close();
  char error[500] = "";
  mjModel* m = mj_loadXML(file.c_str(), nullptr, error, sizeof error);
  ASSERT_NE(m, nullptr) << error;
  // MuJoCo's body inertia is diagonal in the box's axes; the solver's moments ascend along them
  const Eigen::Matrix3d I_link = R * moments.asDiagonal() * R.transpose();
  const Eigen::Matrix3d I_box = box.R_link_box.transpose() * I_link * box.R_link_box;
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(m->body_inertia[3 + k], I_box(k, k), 1e-6 * moments.maxCoeff()) << k;
  EXPECT_NEAR(m->body_mass[1], mass, 1e-6);
  mj_deleteModel(m);
  const models::InertiaBox flat = models::InertiaBoxOf(0.5, Eigen::Vector3d(0.002, 0.001, 0.001).asDiagonal());
  EXPECT_TRUE(flat.clamped);  // I_xx = I_yy + I_zz: a plate of no thickness
  EXPECT_DOUBLE_EQ(flat.size.minCoeff(), 0.01);
}

// A frame link named as the F/T sensor beside it (iCub 2's l_arm_ft, met before the sensor's
// joint): the sensor's site alone, the repair listed; a mesh becomes an inertia box.
TEST(GeneratedMjcf, AFrameNamedAsItsSensorKeepsTheSensorsName) {
  const fs::path dir = fs::path(test_support::TestTempDir()) / "frame_named_as_sensor";
  fs::create_directories(dir);
  const std::string inertial =
      "<inertial><mass value='1'/><inertia ixx='0.01' iyy='0.01' izz='0.01' ixy='0' "
      "ixz='0' iyz='0'/></inertial>";
  std::ofstream(dir / "arm.urdf")
      << "<robot name='arm'>"
      << "<link name='base'>" << inertial << "<visual><geometry><mesh filename='base.stl'/></geometry></visual></link>"
      << "<link name='upper'>" << inertial << "</link><link name='lower'>" << inertial << "</link>"
      << "<link name='arm_ft'/><link name='imu_frame'/>"
      << "<joint name='shoulder' type='revolute'><parent link='base'/><child link='upper'/><axis xyz='0 1 0'/>"
      << "<limit lower='-1' upper='1' effort='10' velocity='1'/></joint>"
      << "<joint name='arm_ft_frame_joint' type='fixed'><parent link='upper'/><child link='arm_ft'/>"
      << "<origin xyz='0 0 -0.2'/></joint>"
      << "<joint name='arm_ft_joint' type='fixed'><parent link='upper'/><child link='lower'/>"
      << "<origin xyz='0 0 -0.2'/></joint>"
      << "<joint name='imu_joint' type='fixed'><parent link='base'/><child link='imu_frame'/></joint>"
      << "<sensor name='arm_ft' type='force_torque'><parent joint='arm_ft_joint'/><force_torque><frame>child</frame>"
      << "<measure_direction>child_to_parent</measure_direction></force_torque></sensor></robot>";
  models::MjcfOptions options = test_support::SyntheticMjcfOptions(dir, "arm");
  options.mesh_geometry = "inertia_box";
  const models::MjcfOutputSpec& output = options.outputs[0];
  std::vector<std::string> repairs;
  const std::string xml = models::GenerateMjcf(options, output, &repairs);
  std::ofstream(dir / "arm.xml") << xml;
  char error[500] = "";
  mjModel* m = mj_loadXML((dir / "arm.xml").c_str(), nullptr, error, sizeof error);
  ASSERT_NE(m, nullptr) << error;
  EXPECT_GE(mj_name2id(m, mjOBJ_SITE, "arm_ft"), 0);
  int named = 0;
  for (int k = 0; k < m->nsite; ++k) named += std::string(mj_id2name(m, mjOBJ_SITE, k)).rfind("arm_ft", 0) == 0;
  EXPECT_EQ(named, 1);
  EXPECT_GE(mj_name2id(m, mjOBJ_SENSOR, "arm_ft_force"), 0);
  mj_deleteModel(m);
  ASSERT_EQ(repairs.size(), 2u);
  EXPECT_NE(repairs[0].find("link 'base' <visual>: mesh 'base.stl' -> inertia box"), std::string::npos) << repairs[0];
  EXPECT_NE(repairs[1].find("frame link 'arm_ft' has the name of an F/T sensor: no site of its own"), std::string::npos)
      << repairs[1];
  options.mesh_geometry = "error";  // the default: meshes refused, naming the option
  try {
    models::GenerateMjcf(options, output);
    FAIL() << "a mesh was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("mesh_geometry: inertia_box"), std::string::npos) << e.what();
  }
}

TEST(GeneratedMjcf, CollisionGeometryCoversTheBody) {
  const sim::MjModelPtr m = sim::LoadMujocoModel(kModels + "/icub_mjcf/icub.xml");
  for (const char* link :
       {"l_hand", "r_hand", "l_forearm", "r_forearm", "l_upper_arm", "r_upper_arm", "l_upper_leg", "r_upper_leg",
        "l_lower_leg", "r_lower_leg", "l_foot", "r_foot", "chest", "head", "root_link"}) {
    const int b = mj_name2id(m.get(), mjOBJ_BODY, link);
    ASSERT_GE(b, 0) << link;
    int colliding = 0;
    for (int g = 0; g < m->ngeom; ++g)
      if (m->geom_bodyid[g] == b && (m->geom_contype[g] || m->geom_conaffinity[g])) ++colliding;
    EXPECT_GE(colliding, 1) << link << " has no collision geom";
  }
}

TEST(GeneratedMjcf, OptionsErrorsNameFileAndField) {
  const fs::path tmp = fs::path(test_support::TestTempDir()) / "bad_generate.yaml";
  std::ofstream(tmp) << "urdf: ../icub_urdf/icub.urdf\nmodel_name: icub\ntimestep: -1\n";
  try {
    models::LoadMjcfOptions(tmp.string());
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad_generate.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("timestep"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace forcesim
