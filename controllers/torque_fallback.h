// What a law on virtual joint torques does without them (the boards' watchdog): when a joint's
// torque is not a number (unobservable, e.g. between two contacts) or older than `watchdog`
// seconds (200 ms on the boards), the joint holds the position it had at that moment with a PD on
// the decoupled input, y = hold_kp (q_hold - q) - hold_kd q', until torques return.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "controllers/control_law.h"

namespace forcesim::controllers {

class TorqueFallback {
 public:
  // Gains per joint of the law: watchdog [s], hold_kp [1/s^2], hold_kd [1/s].
  TorqueFallback(const ControlLawSetup& setup, const std::string& law);
  void Reset() { holding_.assign(holding_.size(), false); }
  // For the law's k-th joint (robot joint j): true, with y in `acceleration`, while it holds.
  bool Hold(int k, int j, const ControllerInput& input, double dq, double& acceleration);

  // The gains every law using it takes.
  static std::vector<GainSpec> Gains();

 private:
  Eigen::VectorXd watchdog_, hold_kp_, hold_kd_, q_hold_;
  std::vector<bool> holding_;
};

}  // namespace forcesim::controllers
