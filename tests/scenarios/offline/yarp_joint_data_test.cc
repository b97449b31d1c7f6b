// stateExt:o lines as yarpdatadumper writes them (YARP's jointData printed as a Bottle), written
// here by hand in each layout YARP has had: positions and torques taken from the right vectors,
// the [fail] tags read, and every malformed line an error saying what was expected.
#include "scenarios/offline/yarp_joint_data.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace forcesim::scenarios::offline {
namespace {

// The 11 tagged vectors; tags[k] follows vector k.
std::string Tagged(const std::vector<std::string>& vectors, const std::vector<std::string>& tags) {
  std::string line;
  for (size_t k = 0; k < vectors.size(); ++k) line += "(" + vectors[k] + ") [" + tags[k] + "] ";
  return line;
}

const std::vector<std::string> kVectors = {"10.5 -20 30.25", "0.1 0.2 0.3", "0 0 0", "1 2 3", "",     "4 5 6",
                                           "1.5 -2.5 3.5",   "7 8 9",       "",      "1 1 1", "0 0 0"};

TEST(YarpJointData, TheTaggedLayoutGivesPositionsAndTorques) {
  const JointDataSample s = ParseJointData(Tagged(kVectors, std::vector<std::string>(11, "ok")));
  EXPECT_EQ(s.vectors, 11);
  EXPECT_EQ(s.joint_position, (std::vector<double>{10.5, -20, 30.25}));
  EXPECT_EQ(s.torque, (std::vector<double>{1.5, -2.5, 3.5}));  // the 7th vector
  EXPECT_TRUE(s.joint_position_valid);
  EXPECT_TRUE(s.torque_valid);
}

TEST(YarpJointData, FailTagsMarkTheirVectorInvalid) {
  std::vector<std::string> tags(11, "ok");
  tags[6] = "fail";  // the torques
  JointDataSample s = ParseJointData(Tagged(kVectors, tags));
  EXPECT_TRUE(s.joint_position_valid);
  EXPECT_FALSE(s.torque_valid);
  tags[6] = "ok", tags[0] = "fail";
  s = ParseJointData(Tagged(kVectors, tags));
  EXPECT_FALSE(s.joint_position_valid);
  EXPECT_TRUE(s.torque_valid);
}

TEST(YarpJointData, OlderLayoutsWithoutTags) {
  std::string ten;  // jointPosition ... motorAcceleration, torque, pidOutput, control and interaction modes
  for (int k = 0; k < 10; ++k) ten += "(" + kVectors[k] + ")";  // no spaces between vectors either
  JointDataSample s = ParseJointData(ten);
  EXPECT_EQ(s.vectors, 10);
  EXPECT_EQ(s.torque, (std::vector<double>{1.5, -2.5, 3.5}));
  // before the motor fields: position, velocity, acceleration, torque, pidOutput, modes
  s = ParseJointData("(1 2) (0 0) (0 0) (-4.5 6) (0 0) (1 1) (0 0)");
  EXPECT_EQ(s.vectors, 7);
  EXPECT_EQ(s.joint_position, (std::vector<double>{1, 2}));
  EXPECT_EQ(s.torque, (std::vector<double>{-4.5, 6}));  // the 4th vector
}

TEST(YarpJointData, MalformedLinesSayWhatWasExpected) {
  auto error = [](const std::string& line) {
    try {
      ParseJointData(line);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::vector<std::string> tags(11, "ok");
  tags[3] = "maybe";
  EXPECT_NE(error(Tagged(kVectors, tags)).find("expected the tag [ok] or [fail] after a vector, got [maybe]"),
            std::string::npos);
  EXPECT_NE(error("(1 2 3) [ok] (4 5").find("a '(' without its ')'"), std::string::npos);
  EXPECT_NE(error("(1 2 3)) [ok]").find("a ')' without its '('"), std::string::npos);
  EXPECT_NE(error("(1 (2) 3)").find("nested"), std::string::npos);
  EXPECT_NE(error("(1 nan 3)").find("expected finite numbers inside the parentheses, got 'nan'"), std::string::npos);
  EXPECT_NE(error("1 2 3").find("outside them"), std::string::npos);  // a state:o line given as stateExt
  EXPECT_NE(error("(1) [ok] (2) [ok]").find("got 2 vectors and 2 tags"), std::string::npos);
  EXPECT_NE(error("[ok] (1)").find("only after a vector"), std::string::npos);
}

}  // namespace
}  // namespace forcesim::scenarios::offline
