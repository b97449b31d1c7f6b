// libFuzzer harness: the sensors.yaml beside a sensor log (what offline mode reads to estimate as
// the run did). Every rejected file must be the loader's InputError naming the file and the
// field; anything else (yaml-cpp's own exceptions, std::bad_alloc) escapes and is a bug.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "models/robot_config/input_error.h"
#include "scenarios/observers/recording/sensor_log_description.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = forcesim::fuzz::WriteScratch(data, size, "sensors.yaml");
  try {
    forcesim::scenarios::recording::LoadSensorLogDescription(path);
  } catch (const forcesim::robot::InputError&) {
  }
  return 0;
}
