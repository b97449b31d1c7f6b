// Joint-space PD tracking from the encoders only, on ideal joint-torque actuation:
//   tau = Kp (q_ref - q) + Kd (dq_ref - dq_hat),
// with dq_hat a first-order low-pass of the encoder backward difference over the law's period.
// The placeholder until the thesis' position, torque and impedance laws arrive (registered as
// `joint_pd`).
#pragma once

#include <Eigen/Core>

#include "controllers/control_law.h"

namespace forcesim::controllers {

class JointPdLaw : public ControlLaw {
 public:
  // Gains: kp [N m/rad], kd [N m s/rad], velocity_filter_cutoff [Hz], one per joint of `setup`.
  explicit JointPdLaw(const ControlLawSetup& setup);

  void Reset() override;
  void Update(const ControllerInput& input, ActuatorCommand& command) override;

  static ControlLawInfo Info();

 private:
  std::vector<int> joints_;
  double period_;
  Eigen::VectorXd kp_, kd_, filter_alpha_;
  bool has_previous_ = false;
  Eigen::VectorXd q_previous_, dq_hat_;
};

}  // namespace forcesim::controllers
