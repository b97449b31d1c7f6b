// libFuzzer harness: the MJCF generator's configuration (generate.yaml). Every rejected file must
// be a std::runtime_error naming the file, the field and the expectation; anything else is a bug.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "models/tools/urdf_to_mjcf.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // in a scratch folder: relative paths resolve against it, so seeds name the URDF and the robot
  // configuration by absolute paths (scripts/fuzz.sh rewrites the shipped generate.yaml so)
  const std::string path = forcesim::fuzz::WriteScratch(data, size, "generate.yaml");
  try {
    forcesim::models::LoadMjcfOptions(path);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
