// Loading URDFs: the project model, and the clear errors for broken ones.
#include "estimator/robot_description.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/support/files.h"

namespace forcesim::estimator {
namespace {

const std::string kUrdf = std::string(FORCESIM_MODELS_DIR) + "/icub_urdf/icub.urdf";

TEST(RobotDescription, LoadsTheProjectIcub) {
  const RobotDescription robot = LoadRobotDescription(kUrdf);
  int movable = 0;
  for (const auto& j : robot.joints) movable += j.movable();
  EXPECT_EQ(movable, 32);
  EXPECT_EQ(robot.links[robot.root_link].name, "root_link");
  ASSERT_EQ(robot.ft_sensors.size(), 4u);
  // icub_params.md: mass beyond each sensor, 1.5398 / 1.5410 kg (arms, +1 g wrist repair), 4.1950 kg (legs)
  auto distal_mass = [&](const std::string& sensor) {
    return robot.MassBeyond(robot.ft_sensors[robot.FindForceTorqueSensor(sensor)].joint);
  };
  EXPECT_NEAR(distal_mass("l_arm_ft"), 1.539843 + 0.001, 1e-6);
  EXPECT_NEAR(distal_mass("r_arm_ft"), 1.541 + 0.001, 1e-6);
  EXPECT_NEAR(distal_mass("l_leg_ft"), 4.195, 1e-6);
  EXPECT_NEAR(distal_mass("r_leg_ft"), 4.195, 1e-6);
  for (const auto& ft : robot.ft_sensors) {
    EXPECT_EQ(ft.direction, spatial::FtMeasureDirection::kChildToParent);
    EXPECT_EQ(ft.frame, ForceTorqueSensorDescription::Frame::kChild);
  }
  EXPECT_GE(robot.FindLink("imu_frame"), 0);
}

class BrokenUrdf : public ::testing::Test {
 protected:
  std::string Write(const std::string& body) {
    const std::string path = (std::filesystem::path(test_support::TestTempDir()) / "broken.urdf").string();
    std::ofstream(path) << "<robot name=\"r\">" << body << "</robot>";
    return path;
  }
  void ExpectError(const std::string& body, const std::vector<std::string>& fragments,
                   MassPropertyCheck check = MassPropertyCheck::kEquations) {
    const std::string path = Write(body);
    try {
      LoadRobotDescription(path, check);
      FAIL() << "expected DescriptionError for: " << body;
    } catch (const DescriptionError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("broken.urdf"), std::string::npos) << what;
      for (const auto& f : fragments)
        EXPECT_NE(what.find(f), std::string::npos) << "missing '" << f << "' in: " << what;
    }
  }
  static std::string Link(const std::string& name, const std::string& inertial = "") {
    return "<link name=\"" + name + "\">" + inertial + "</link>";
  }
  static std::string Inertial(double mass, double ixx, double iyy, double izz) {
    return "<inertial><mass value=\"" + std::to_string(mass) + "\"/><inertia ixx=\"" + std::to_string(ixx) +
           "\" ixy=\"0\" ixz=\"0\" iyy=\"" + std::to_string(iyy) + "\" iyz=\"0\" izz=\"" + std::to_string(izz) +
           "\"/></inertial>";
  }
  static std::string Joint(const std::string& name, const std::string& type, const std::string& parent,
                           const std::string& child) {
    return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent + "\"/><child link=\"" +
           child + "\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>";
  }
};

TEST_F(BrokenUrdf, MissingFile) { EXPECT_THROW(LoadRobotDescription("/nonexistent/robot.urdf"), DescriptionError); }

TEST_F(BrokenUrdf, NotXml) { ExpectError("<link name=\"a\">", {"not a valid URDF"}); }

TEST_F(BrokenUrdf, SensorOnMissingJoint) {
  ExpectError(Link("a", Inertial(1, 1, 1, 1)) +
                  "<sensor name=\"ft\" type=\"force_torque\"><parent joint=\"nope\"/><force_torque><frame>child</frame>"
                  "<measure_direction>child_to_parent</measure_direction></force_torque></sensor>",
              {"ft", "unknown joint 'nope'"});
}

TEST_F(BrokenUrdf, SensorOnMovableJoint) {
  ExpectError(Link("a", Inertial(1, 1, 1, 1)) + Link("b", Inertial(1, 1, 1, 1)) + Joint("j", "revolute", "a", "b") +
                  "<sensor name=\"ft\" type=\"force_torque\"><parent joint=\"j\"/><force_torque><frame>child</frame>"
                  "<measure_direction>child_to_parent</measure_direction></force_torque></sensor>",
              {"movable", "expected a fixed joint"});
}

TEST_F(BrokenUrdf, UnknownMeasureDirection) {
  ExpectError(Link("a", Inertial(1, 1, 1, 1)) + Link("b", Inertial(1, 1, 1, 1)) + Joint("j", "fixed", "a", "b") +
                  "<sensor name=\"ft\" type=\"force_torque\"><parent joint=\"j\"/><force_torque><frame>child</frame>"
                  "<measure_direction>sideways</measure_direction></force_torque></sensor>",
              {"measure_direction", "sideways"});
}

TEST_F(BrokenUrdf, InertiaBreakingTriangleInequalityIsNotSimulatable) {
  ExpectError(Link("a", Inertial(1, 0.1, 0.1, 1.0)), {"link 'a'", "triangle inequality"},
              MassPropertyCheck::kSimulation);
  EXPECT_NO_THROW(LoadRobotDescription(Write(Link("a", Inertial(1, 0.1, 0.1, 1.0)))));  // the equations do not mind
}

TEST_F(BrokenUrdf, InertiaWithoutMassIsNotSimulatable) {
  ExpectError(Link("a", Inertial(0, 0.1, 0.1, 0.1)), {"link 'a'", "zero mass"}, MassPropertyCheck::kSimulation);
}

TEST_F(BrokenUrdf, NegativeInertiaIsMeaningless) {
  ExpectError(Link("a", Inertial(1, -0.1, 0.1, 0.1)), {"link 'a'", "positive semi-definite"});
  ExpectError(Link("a", Inertial(-1, 0.1, 0.1, 0.1)), {"link 'a'", "mass >= 0"});
}

// What real icub-models files contain: meshes, point masses, massless links with inertia.
TEST_F(BrokenUrdf, RealRobotFilesLoadForTheEquations) {
  const std::string body =
      "<link name=\"a\"><inertial><mass value=\"4.72\"/><inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" "
      "izz=\"0\"/></inertial><visual><geometry><mesh "
      "filename=\"package://iCub/meshes/a.dae\"/></geometry></visual></link>" +
      Link("b", Inertial(0, 0.0004, 0.001, 0.001)) + Joint("j", "revolute", "a", "b");
  const RobotDescription robot = LoadRobotDescription(Write(body));
  ASSERT_EQ(robot.links.size(), 2u);
  ASSERT_EQ(robot.links[0].visuals.size(), 1u);
  EXPECT_EQ(robot.links[0].visuals[0].shape, GeometryDescription::Shape::kMesh);
  EXPECT_EQ(robot.links[0].visuals[0].mesh_filename, "package://iCub/meshes/a.dae");
  EXPECT_THROW(LoadRobotDescription(Write(body), MassPropertyCheck::kSimulation), DescriptionError);
}

// urdfdom 3.0.1 uses the text of a malformed <origin> as a printf format: the loader refuses a '%'
// there with its own message before urdfdom reads the file (the fuzzer found "%.864905312e-05",
// which made printf allocate 3.4 GB; "%s" would read an argument that is not there).
TEST_F(BrokenUrdf, PercentSignsUrdfdomWouldFormatAreRefused) {
  const std::string joint =
      "<joint name=\"j\" type=\"fixed\"><origin xyz=\"0 %s %.864905312e-05\"/><parent "
      "link=\"a\"/><child link=\"b\"/></joint>";
  ExpectError(Link("a", Inertial(1, 1, 1, 1)) + Link("b", Inertial(1, 1, 1, 1)) + joint,
              {"<origin> (line 1) attribute 'xyz'", "expected numbers without '%'", "%.864905312e-05"});
  ExpectError("<link name=\"a\"><inertial><mass value=\"%n\"/></inertial></link>", {"<mass>", "'value'", "'%n'"});
  ExpectError("<material name=\"50% grey\"><color rgba=\"x\"/></material>" + Link("a", Inertial(1, 1, 1, 1)),
              {"<material>", "expected a name without '%'"});
  // Outside its UTF-8 mode (no XML declaration here) urdfdom's TinyXML keeps a character
  // reference's low byte: "&#4294967333;" is a '%' to it, while tinyxml2 drops the reference, so
  // the guard must see TinyXML's tree, not tinyxml2's.
  ExpectError(Link("a", Inertial(1, 1, 1, 1)) + Link("b", Inertial(1, 1, 1, 1)) +
                  "<joint name=\"j\" type=\"fixed\"><origin xyz=\"0 0 &#4294967333;x.&#4294967333;x\"/><parent "
                  "link=\"a\"/><child link=\"b\"/></joint>",
              {"<origin> (line 1) attribute 'xyz'", "expected numbers without '%'", "'0 0 %x.%x'"});
  // The same with a hexadecimal reference (0x125), in a mass.
  ExpectError("<link name=\"a\"><inertial><mass value=\"&#x125;.900000000e\"/></inertial></link>",
              {"<mass>", "'value'", "'%.900000000e'"});
  // A '%' elsewhere (a mesh file name) is urdfdom's %s argument, not its format: it loads.
  const RobotDescription robot = LoadRobotDescription(
      Write("<link name=\"a\"><visual><geometry><mesh filename=\"meshes/100%25.stl\"/></geometry></visual></link>"));
  EXPECT_EQ(robot.links[0].visuals[0].mesh_filename, "meshes/100%25.stl");
}

// What the loader refuses before any XML parser recurses into it or reads it without end.
TEST_F(BrokenUrdf, DeepNestingIsRefusedByTheDepthLimitedParser) {
  // TinyXML 1 (urdfdom's parser) recurses once per level: 50 000 levels overflowed the stack.
  std::string deep;
  for (int i = 0; i < 50000; ++i) deep += "<a>";
  for (int i = 0; i < 50000; ++i) deep += "</a>";
  ExpectError(Link("a", Inertial(1, 1, 1, 1)) + deep, {"not a valid URDF (XML error", "nesting is too deep"});
}

TEST(RobotDescriptionFile, DirectoriesAndDevicesAreRefused) {
  for (const std::string& path : std::vector<std::string>{test_support::TestTempDir(), "/dev/zero"}) {
    try {
      LoadRobotDescription(path);
      ADD_FAILURE() << "expected DescriptionError for " << path;
    } catch (const DescriptionError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what, path + ": file: is not a regular file; expected a URDF file");
    }
  }
  try {
    LoadRobotDescription("/nonexistent/robot.urdf");
    ADD_FAILURE() << "expected DescriptionError";
  } catch (const DescriptionError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/robot.urdf: file: cannot be opened; expected a readable URDF file");
  }
}

TEST_F(BrokenUrdf, UnsupportedJointType) {
  ExpectError(Link("a", Inertial(1, 1, 1, 1)) + Link("b", Inertial(1, 1, 1, 1)) + Joint("j", "prismatic", "a", "b"),
              {"joint 'j'", "unsupported joint type"});
}

}  // namespace
}  // namespace forcesim::estimator