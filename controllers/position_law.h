// Position control through the decoupled input (thesis Sect. 5.2.1), registered as `position`:
//   y = q_d'' + K_d (q_d' - q') + K_p (q_d - q) + K_i integral (q_d - q)   (eq. 5.26; eq. 5.29 with K_i)
// so that with an exact decoupling (theta_j'' = y, eq. 5.24) the error obeys
//   e'' + K_d e' + K_p e = 0   (eq. 5.27),
// and the integral removes the steady error that a model mismatch zeta leaves (eq. 5.28-5.30).
// The joint velocity is the boards' derivative: the mean of the last `derivative_samples`
// backward differences of the encoders, i.e. (q_k - q_{k-N}) / (N dt) (N = 10 on the brushless
// boards, icub-firmware pid.c; 1 is the plain backward difference). The integral is clamped at
// +-integral_limit [rad s], as the boards clamp theirs.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "controllers/board/board_derivative.h"
#include "controllers/control_law.h"

namespace forcesim::controllers {

class PositionLaw : public ControlLaw {
 public:
  // Gains per joint: kp [1/s^2], kd [1/s], ki [1/s^3], integral_limit [rad s], derivative_samples.
  explicit PositionLaw(const ControlLawSetup& setup);

  void Reset() override;
  void Update(const ControllerInput& input, ActuatorCommand& command) override;

  static ControlLawInfo Info();

 private:
  std::vector<int> joints_;
  double period_;
  Eigen::VectorXd kp_, kd_, ki_, integral_limit_;
  std::unique_ptr<board::BoardDerivative> derivative_;
  Eigen::VectorXd integral_;
};

}  // namespace forcesim::controllers
