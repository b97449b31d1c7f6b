// libFuzzer harness: the URDF loader (urdfdom + the project's checks), with the simulator's mass
// property checks. Every rejected file must be a DescriptionError; anything else is a bug.
#include <cstdint>
#include <string>

#include "estimator/robot_description.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = forcesim::fuzz::WriteScratch(data, size, "robot.urdf");
  try {
    forcesim::estimator::LoadRobotDescription(path, forcesim::estimator::MassPropertyCheck::kSimulation);
  } catch (const forcesim::estimator::DescriptionError&) {
  }
  return 0;
}
