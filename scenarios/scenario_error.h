// The error of every input file the runner reads (scenario, robot configuration).
#pragma once

#include <stdexcept>

namespace forcesim::scenarios {

// A malformed or inconsistent scenario or robot configuration; what() is
// "<file>: <field>: <expectation>".
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace forcesim::scenarios
