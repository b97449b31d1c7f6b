// Generator options for a small synthetic URDF written by a test: <dir>/<name>.urdf in, one fixed
// output <dir>/<name>.xml, the IMU on a frame link named imu_frame.
#pragma once

#include <filesystem>
#include <string>

#include "models/tools/urdf_to_mjcf.h"

namespace forcesim::test_support {

inline models::MjcfOptions SyntheticMjcfOptions(const std::filesystem::path& dir, const std::string& name) {
  models::MjcfOptions options;
  options.options_file = (dir / "generate.yaml").string();
  options.urdf = (dir / (name + ".urdf")).string();
  options.model_name = name;
  options.imu_frame = "imu_frame";
  options.imu_name = "imu";
  models::MjcfOutputSpec output;
  output.file = name + ".xml";
  options.outputs = {output};
  return options;
}

}  // namespace forcesim::test_support
