// What the estimator's input checks flagged over a run (estimator/input_checks.h): per channel
// (an F/T sensor, a joint encoder, the IMU) and reason, the estimator updates flagged and when
// the first and the last were. Summary lines and metrics "estimator.input_flags.<channel>".
#pragma once

#include <string>
#include <vector>

#include "scenarios/observers/run_observer.h"

namespace forcesim::scenarios::grading {

class InputFlagsObserver : public observer::RunObserver {
 public:
  explicit InputFlagsObserver(const session::Session& session);
  void OnTick(const session::Session& session) override;
  void Finish(const session::Session& session, observer::RunSummary& summary) override;

  struct Channel {
    std::string name;  // "ft.l_arm_ft", "encoder.l_knee", "imu"
    long not_finite = 0, saturated = 0, stale = 0;
    double first = -1, last = -1;  // [s]
  };

 private:
  void Count(Channel& c, estimator::InputFlag flag, double t);
  std::vector<Channel> channels_;  // F/T sensors, then joints, then the IMU (estimator order)
  long all_flagged_ = 0;           // updates whose every estimate the IMU's flag made NaN
};

}  // namespace forcesim::scenarios::grading
