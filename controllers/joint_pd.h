// Joint-space PID tracking from the encoders only, joint torques out:
//   tau = Kp (q_ref - q) + Kd (dq_ref - dq_hat) + clamp(integral of Ki (q_ref - q) dt, +-integral_limit),
// with dq_hat a first-order low-pass of the encoder backward difference over the law's period.
// Through the motors' nominal static model (joint_torque_to_duty.h) it is the 2010 boards'
// position PID on the joint encoders, PWM = (kp e + kd de + ki sum e) >> shift, once its gains are
// converted to joint torque (scenarios/yoga_realistic.yaml shows the conversion). Registered as
// `joint_pd`.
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
  Eigen::VectorXd kp_, kd_, ki_, integral_limit_, filter_alpha_;
  Eigen::VectorXd integral_;  // [N m], the integral term
  bool has_previous_ = false;
  Eigen::VectorXd q_previous_, dq_hat_;
};

}  // namespace forcesim::controllers
