// The folders are the architecture: the estimator and the controllers see only what the robot's
// software sees (no MuJoCo, no truth); the scenarios wire things together without reading
// MuJoCo's state; iCub's names live in its configuration files, not in the libraries' C++.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Hit {
  std::string file, line;
};

// Lines of the folder's .h/.cc files (recursively) that contain any of `words`, comments included.
std::vector<Hit> Find(const std::string& folder, const std::vector<std::string>& words, int* files = nullptr) {
  std::vector<Hit> hits;
  for (const auto& entry : fs::recursive_directory_iterator(std::string(FORCESIM_SOURCE_DIR) + "/" + folder)) {
    const std::string ext = entry.path().extension();
    if (ext != ".h" && ext != ".cc") continue;
    if (files) ++*files;
    std::ifstream in(entry.path());
    std::string line;
    while (std::getline(in, line))
      for (const auto& w : words)
        if (line.find(w) != std::string::npos) hits.push_back({entry.path().string(), line});
  }
  return hits;
}

void ExpectNone(const std::vector<Hit>& hits, const std::string& rule) {
  for (const Hit& h : hits) ADD_FAILURE() << rule << ": " << h.file << ": " << h.line;
}

TEST(Architecture, EstimatorIncludesNoMujoco) {
  int files = 0;
  ExpectNone(Find("estimator", {"mujoco", "mjData", "mjModel"}, &files), "estimator/ sees no simulator");
  EXPECT_GE(files, 10);
}

TEST(Architecture, ControllersSeeNeitherMujocoNorTheTruth) {
  int files = 0;
  ExpectNone(Find("controllers", {"mujoco", "mjData", "mjModel", "truth_frame", "TruthFrame", "simulator.h"}, &files),
             "controllers/ see measurements and estimates only");
  EXPECT_GE(files, 3);
}

TEST(Architecture, ScenariosNeverReadMujocosState) {
  int files = 0;
  ExpectNone(Find("scenarios",
                  {"mujoco", "mjData", "mjModel", "simulator().data()", "simulator().model()", "simulator.data()",
                   "simulator_.data()", "simulator.model()", "mutable_data"},
                  &files),
             "scenarios/ get what they need from the sensor and truth frames");
  EXPECT_GE(files, 20);
}

TEST(Architecture, IcubNamesLiveInItsConfigurationNotInTheLibraries) {
  // names only iCub has: its sensors, links and model paths
  const std::vector<std::string> icub = {
      "l_arm_ft",   "r_arm_ft",      "l_leg_ft\"",    "r_leg_ft\"", "l_hand_dh_frame", "r_hand_dh_frame", "\"l_sole\"",
      "\"r_sole\"", "\"root_link\"", "\"imu_frame\"", "icub_urdf",  "icub.urdf",       "robot.yaml\""};
  for (const char* folder : {"estimator", "sim", "controllers"}) ExpectNone(Find(folder, icub), "no iCub names");
  std::vector<Hit> hits;
  for (const Hit& h : Find("scenarios", icub))
    if (h.line.find("//") == std::string::npos) hits.push_back(h);  // examples in comments are fine
  // the one default: where the project's iCub configuration is
  std::vector<Hit> unexpected;
  for (const Hit& h : hits)
    if (h.file.find("robot_config.cc") == std::string::npos) unexpected.push_back(h);
  ExpectNone(unexpected, "iCub names outside robot_config.cc's default path");
}

}  // namespace
