// The error of every input file the project reads (scenario, robot configuration, sweep,
// sensors.yaml, yarpdatadumper mapping).
#pragma once

#include <stdexcept>

namespace forcesim::robot {

// A malformed or inconsistent input file; what() is "<file>: <field>: <expectation>".
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace forcesim::robot