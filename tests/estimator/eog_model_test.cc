// The EOG built from URDFs: the iCub's graph (Fig. 4.9: five sub-graphs), a generic small robot
// checked by hand, and the clear errors for models the equations cannot use.
#include "estimator/eog_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "estimator/eog_data.h"
#include "estimator/kinematic_pass.h"
#include "estimator/wrench_pass.h"
#include "tests/support/files.h"
#include "tests/support/icub.h"

namespace forcesim::estimator {
namespace {

const std::string kUrdf = std::string(FORCESIM_MODELS_DIR) + "/icub_urdf/icub.urdf";

EogOptions FloatingIcub() { return test_support::IcubEstimatorOptions(); }

TEST(EogModel, IcubGraphHasFiveSubgraphsCutAtTheProximalSensors) {
  const RobotDescription robot = LoadRobotDescription(kUrdf);
  const EogModel model(robot, FloatingIcub());
  EXPECT_EQ(model.num_joints(), 32);
  EXPECT_EQ(model.num_nodes(), 37);  // 32 moving links + root + 4 forward sub-links
  EXPECT_EQ(model.edges().size(), 36u);
  ASSERT_EQ(model.subgraphs().size(), 5u);
  ASSERT_EQ(model.ft_sensors().size(), 4u);
  // Mass of each sub-graph against the URDF: the distal ones are what lies beyond each sensor.
  double total = 0;
  for (const auto& g : model.subgraphs()) {
    double mass = 0;
    for (int v : g.nodes) mass += model.nodes()[v].mass;
    total += mass;
  }
  EXPECT_NEAR(total, robot.TotalMass(), 1e-12);
  for (const auto& s : model.ft_sensors()) {
    double distal = 0;
    for (int v : model.subgraphs()[s.child_subgraph].nodes) distal += model.nodes()[v].mass;
    const double expected = s.name.find("arm") != std::string::npos ? (s.name[0] == 'l' ? 1.540843 : 1.542) : 4.195;
    EXPECT_NEAR(distal, expected, 1e-9) << s.name;
    EXPECT_EQ(s.direction, spatial::FtMeasureDirection::kChildToParent);
    // each sensor separates the central sub-graph from a limb's
    EXPECT_EQ(model.nodes()[model.link_frames()[model.FindLink("root_link")].node].subgraph, s.parent_subgraph);
  }
  // The no-contact prediction's nodes: the four limbs' sub-graphs (found by the sub-graph cut),
  // each node before its parent.
  std::set<int> limb_nodes;
  for (const auto& s : model.ft_sensors())
    for (int v : model.subgraphs()[s.child_subgraph].nodes) limb_nodes.insert(v);
  const std::vector<int>& distal = model.ft_distal_nodes();
  EXPECT_EQ(std::set<int>(distal.begin(), distal.end()), limb_nodes);
  EXPECT_EQ(distal.size(), limb_nodes.size());
  for (size_t k = 0; k < distal.size(); ++k) {
    const int parent_edge = model.nodes()[distal[k]].parent_edge;
    const auto parent = std::find(distal.begin(), distal.end(), model.edges()[parent_edge].parent_node);
    EXPECT_TRUE(parent == distal.end() || parent > distal.begin() + k) << model.nodes()[distal[k]].name;
  }
  // The IMU is fused into the head node; the source is the head.
  EXPECT_EQ(model.nodes()[model.source_node()].name, "head");
  EXPECT_EQ(model.kinematic_order().size(), 37u);
  EXPECT_EQ(model.kinematic_order()[0].node, model.source_node());
  // Default unknowns: hands and soles on the limbs, root_link for the centre.
  const std::map<std::string, std::string> default_of_sensor = {
      {"l_arm_ft", "l_hand_dh_frame"}, {"r_arm_ft", "r_hand_dh_frame"}, {"l_leg_ft", "l_sole"}, {"r_leg_ft", "r_sole"}};
  for (const auto& s : model.ft_sensors()) {
    const EogSubgraph& limb = model.subgraphs()[s.child_subgraph];
    EXPECT_EQ(limb.default_link, default_of_sensor.at(s.name)) << s.name;
    EXPECT_EQ(model.nodes()[limb.default_node].subgraph, s.child_subgraph);
    EXPECT_EQ(model.subgraphs()[s.parent_subgraph].default_link, "root_link");
  }
  // The hand frame sits 0.0625 m along the hand's x axis (iKin's end-effector), in the hand node.
  const EogSubgraph& left_arm =
      model.subgraphs()[model.ft_sensors()[model.FindForceTorqueSensor("l_arm_ft")].child_subgraph];
  EXPECT_EQ(model.nodes()[left_arm.default_node].name, "l_hand");
  EXPECT_NEAR(left_arm.default_point_in_node.x(), 0.0625, 1e-12);
}

// A generic robot (nothing iCub): base -> j1 -> a (F/T cut) -> b -> j2 -> c.
std::string SmallRobot(const std::string& extra = "") {
  return R"(<robot name="small">
  <link name="base"><inertial><mass value="2"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="a"><inertial><origin xyz="0 0 0.1"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="b"><inertial><origin xyz="0 0 0.1"/><mass value="0.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="c"><inertial><origin xyz="0.2 0 0"/><mass value="0.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="tip"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="a"/><origin xyz="0 0 0.5"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="10" velocity="1"/></joint>
  <joint name="ft" type="fixed"><parent link="a"/><child link="b"/><origin xyz="0 0 0.2"/></joint>
  <joint name="j2" type="revolute"><parent link="b"/><child link="c"/><origin xyz="0 0 0.2"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="10" velocity="1"/></joint>
  <joint name="tipj" type="fixed"><parent link="c"/><child link="tip"/><origin xyz="0.4 0 0"/></joint>
  <sensor name="ft" type="force_torque"><parent joint="ft"/><force_torque><frame>child</frame><measure_direction>child_to_parent</measure_direction></force_torque></sensor>
)" + extra +
         "</robot>";
}

std::string Write(const std::string& text, const std::string& name = "small.urdf") {
  const std::string path = (std::filesystem::path(test_support::TestTempDir()) / name).string();
  std::ofstream(path) << text;
  return path;
}

TEST(EogModel, SmallFixedBaseArmMatchesHandStatics) {
  EogOptions o;
  o.fixed_base = true;
  o.base_link = "base";
  o.gravity_in_base = {0, 0, -9.81};
  o.default_contacts = {{"tip", {0, 0, 0}}};
  const EogModel model(LoadRobotDescription(Write(SmallRobot())), o);
  ASSERT_EQ(model.subgraphs().size(), 2u);
  EogMeasurements m(model);
  EogData data(model);
  // q = 0: a and b stand upright, c's centre of mass is 0.2 m out along +x.
  m.q.setZero();
  // The distal sub-graph (b, c) at rest: the sensor reads the weight of b and c pushing down on a,
  // and the torque of c's weight about the sensor: c's COM is 0.2 m along x, 0.2 m above the sensor.
  const double g = 9.81;
  m.ft[0].force = {0, 0, -(0.5 + 0.5) * g};
  m.ft[0].torque = Eigen::Vector3d(0.2, 0, 0.2).cross(Eigen::Vector3d(0, 0, -0.5 * g)) +
                   Eigen::Vector3d(0, 0, 0.1).cross(Eigen::Vector3d(0, 0, -0.5 * g));
  ComputeKinematics(model, m, data);
  ComputeWrenches(model, m, data);
  // Nothing touches the tip: the residual of the distal sub-graph is zero.
  const int distal = model.ft_sensors()[0].child_subgraph;
  EXPECT_LT(data.subgraphs[distal].wrench_at_point_in_link.force.norm(), 1e-12);
  EXPECT_LT(data.subgraphs[distal].wrench_at_point_in_link.torque.norm(), 1e-12);
  // j2 holds c: tau = -(0.5 g) * 0.2 about +y (c's weight at x = 0.2 pulls it down: r x F along +y)
  // joint torque = the moment the parent exerts on the child about the axis = -(r x W).y
  const double expected_j2 = -(Eigen::Vector3d(0.2, 0, 0).cross(Eigen::Vector3d(0, 0, -0.5 * g))).y();
  EXPECT_NEAR(data.joint_torques(model.FindJoint("j2")), expected_j2, 1e-12);
  // j1 holds a, b, c: moment of all three weights about the j1 axis (only c is off the axis)
  EXPECT_NEAR(data.joint_torques(model.FindJoint("j1")), expected_j2, 1e-12);
  // The base sub-graph's unknown is the ground reaction: total weight up.
  const int proximal = model.ft_sensors()[0].parent_subgraph;
  EXPECT_NEAR(data.subgraphs[proximal].wrench_at_point_in_link.force.z(), (2 + 1 + 0.5 + 0.5) * g, 1e-12);
}

TEST(EogModel, ErrorsNameTheProblem) {
  const std::string urdf = Write(SmallRobot());
  auto expect = [&](const EogOptions& o, const std::string& fragment, const std::string& file = "") {
    try {
      EogModel(LoadRobotDescription(file.empty() ? urdf : file), o);
      ADD_FAILURE() << "expected DescriptionError with '" << fragment << "'";
    } catch (const DescriptionError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(".urdf"), std::string::npos) << e.what();
    }
  };
  EogOptions o;
  o.imu_frame = "nose";
  expect(o, "IMU frame: unknown link 'nose'");
  o.fixed_base = true;
  o.base_link = "floor";
  expect(o, "base link: unknown link 'floor'");
  o = EogOptions{};
  o.imu_frame = "tip";
  o.default_contacts = {{"c", {0, 0, 0}}, {"tip", {0, 0, 0}}};
  expect(o, "already has one");
  o.default_contacts = {{"elbow", {0, 0, 0}}};
  expect(o, "default contact: unknown link 'elbow'");
  // A massless sub-graph: the sensor's distal side weighs nothing.
  std::string massless = SmallRobot();
  for (const char* name : {"b", "c"}) {
    const std::string open = std::string("<link name=\"") + name + "\">";
    const size_t start = massless.find(open);
    const size_t end = massless.find("</link>", start);
    massless.replace(start, end - start, open);
  }
  o.default_contacts.clear();
  expect(o, "has no mass", Write(massless, "massless.urdf"));
}

TEST(EogModel, DisconnectedTreeIsRejected) {
  const std::string path = Write(SmallRobot("<link name=\"orphan\"/>"), "disconnected.urdf");
  try {
    LoadRobotDescription(path);
    FAIL() << "expected DescriptionError";
  } catch (const DescriptionError& e) {
    EXPECT_NE(std::string(e.what()).find("disconnected.urdf"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("root"), std::string::npos) << e.what();  // urdfdom: two roots
  }
}

// The other F/T conventions of icub-models give the same physics: a sensor declared in the
// parent frame and measuring parent_to_child, fed the same wrench in its own convention, yields
// the same torques and residuals as the child_to_parent sensor in the child frame.
TEST(EogModel, SensorFramesAndDirectionsAreHonoured) {
  auto small_with_sensor = [](const std::string& frame, const std::string& direction) {
    std::string urdf = SmallRobot();
    urdf.replace(urdf.find("<frame>child</frame>"), 20, "<frame>" + frame + "</frame>");
    urdf.replace(urdf.find("child_to_parent"), 15, direction);
    return urdf;
  };
  EogOptions o;
  o.fixed_base = true;
  o.base_link = "base";
  o.default_contacts = {{"tip", {0, 0, 0}}};
  const EogModel reference(LoadRobotDescription(Write(SmallRobot(), "ft_child.urdf")), o);
  const EogModel parent_frame(
      LoadRobotDescription(Write(small_with_sensor("parent", "parent_to_child"), "ft_parent.urdf")), o);
  ASSERT_NEAR((parent_frame.ft_sensors()[0].X_child_sensor.translation() - Eigen::Vector3d(0, 0, -0.2)).norm(), 0,
              1e-15);
  EXPECT_EQ(parent_frame.ft_sensors()[0].direction, spatial::FtMeasureDirection::kParentToChild);
  EogMeasurements m_ref(reference), m_par(parent_frame);
  m_ref.q << 0.3, -0.7;
  m_ref.dq << 0.5, 1.0;
  m_ref.ddq << -2.0, 3.0;
  m_par.q = m_ref.q;
  m_par.dq = m_ref.dq;
  m_par.ddq = m_ref.ddq;
  // some reading in the child frame (b on a), and the same wrench as the parent-frame sensor sees
  // it: a on b, about the joint origin 0.2 m below b's origin
  m_ref.ft[0] = {Eigen::Vector3d(1.0, -2.0, -9.0), Eigen::Vector3d(0.3, 0.1, -0.2)};
  const spatial::Wrench a_on_b_at_child = spatial::Reaction(m_ref.ft[0]);
  m_par.ft[0] = spatial::ShiftWrench(a_on_b_at_child, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, -0.2));
  EogData d_ref(reference), d_par(parent_frame);
  ComputeKinematics(reference, m_ref, d_ref);
  ComputeWrenches(reference, m_ref, d_ref);
  ComputeKinematics(parent_frame, m_par, d_par);
  ComputeWrenches(parent_frame, m_par, d_par);
  for (int j = 0; j < 2; ++j) EXPECT_NEAR(d_par.joint_torques(j), d_ref.joint_torques(j), 1e-12);
  for (size_t g = 0; g < 2; ++g) {
    EXPECT_LT(
        (d_par.subgraphs[g].wrench_at_point_in_link.force - d_ref.subgraphs[g].wrench_at_point_in_link.force).norm(),
        1e-12);
    EXPECT_LT(
        (d_par.subgraphs[g].wrench_at_point_in_link.torque - d_ref.subgraphs[g].wrench_at_point_in_link.torque).norm(),
        1e-12);
  }
  // and a child_to_parent reading must not give the same numbers if declared parent_to_child
  const EogModel flipped(LoadRobotDescription(Write(small_with_sensor("child", "parent_to_child"), "ft_flipped.urdf")),
                         o);
  EogMeasurements m_flip(flipped);
  m_flip.q = m_ref.q;
  m_flip.dq = m_ref.dq;
  m_flip.ddq = m_ref.ddq;
  m_flip.ft = m_ref.ft;
  EogData d_flip(flipped);
  ComputeKinematics(flipped, m_flip, d_flip);
  ComputeWrenches(flipped, m_flip, d_flip);
  EXPECT_GT(std::abs(d_flip.joint_torques(1) - d_ref.joint_torques(1)), 0.1);
}

}  // namespace
}  // namespace forcesim::estimator
