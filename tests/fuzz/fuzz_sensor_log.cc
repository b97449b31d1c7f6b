// libFuzzer harness: offline mode's sensor-log reader (sensors.csv text -> estimates), with the
// project iCub's model loaded once. Every rejected log must be a std::runtime_error naming the
// file, the line and the column; anything else is a bug.
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "estimator/robot_description.h"
#include "models/robot_config/robot_config.h"
#include "scenarios/offline/offline_estimation.h"
#include "scenarios/session/estimator_bridge.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

struct Robot {
  forcesim::robot::RobotConfig config = forcesim::robot::LoadRobotConfig(forcesim::robot::DefaultRobotConfigFile());
  forcesim::estimator::EogModel model{forcesim::estimator::LoadRobotDescription(config.estimator_urdf),
                                      forcesim::robot::EstimatorOptions(config, false, {0, 0, -9.81})};
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const Robot robot;
  forcesim::scenarios::offline::OfflineOptions o;
  o.sensors_csv = forcesim::fuzz::WriteScratch(data, size, "sensors.csv");
  o.skin_csv = forcesim::fuzz::WriteScratch(nullptr, 0, "skin.csv");  // the log alone
  o.output_dir = o.sensors_csv.substr(0, o.sensors_csv.rfind('/')) + "/offline";
  o.plots = false;
  try {
    forcesim::scenarios::offline::RunOfflineEstimation(o, robot.config, robot.model);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
