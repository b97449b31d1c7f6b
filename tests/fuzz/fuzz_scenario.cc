// libFuzzer harness: the scenario loader (YAML text -> Scenario). Every rejected input must be a
// InputError (the file, the field and the expectation); anything else is a bug.
#include <cstdint>
#include <string>

#include "models/robot_config/input_error.h"
#include "scenarios/config/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // the robot configuration, scenes and URDFs that inputs name are read once (they are not what
  // is fuzzed here: tests/fuzz/fuzz_urdf.cc fuzzes the URDF loader)
  static const bool cached = (forcesim::scenarios::config::CacheScenarioFiles(true), true);
  (void)cached;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    // relative paths resolve against the shipped scenarios, so that seeds find their scenes
    forcesim::scenarios::config::LoadScenarioText(text, "fuzz.yaml", FORCESIM_SOURCE_DIR "/scenarios");
  } catch (const forcesim::robot::InputError&) {
  }
  return 0;
}
