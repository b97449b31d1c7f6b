#include "controllers/position_law.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace forcesim::controllers {

PositionLaw::PositionLaw(const ControlLawSetup& setup) : joints_(setup.joints), period_(setup.period) {
  const Eigen::Index n = static_cast<Eigen::Index>(joints_.size());
  auto gain = [&](const char* name) {
    const auto it = setup.gains.find(name);
    if (it == setup.gains.end() || it->second.size() != n)
      throw std::invalid_argument(std::string("position: expected gain ") + name + " for each of " + std::to_string(n) + " joints");
    return it->second;
  };
  kp_ = gain("kp");
  kd_ = gain("kd");
  ki_ = gain("ki");
  integral_limit_ = gain("integral_limit");
  const Eigen::VectorXd samples = gain("derivative_samples");
  derivative_samples_.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    derivative_samples_(k) = static_cast<int>(std::lround(samples(k)));
    if (derivative_samples_(k) < 1 || std::abs(samples(k) - derivative_samples_(k)) > 1e-9)
      throw std::invalid_argument("position: derivative_samples: expected a whole number >= 1");
    longest_ = std::max(longest_, derivative_samples_(k));
  }
  past_q_ = Eigen::MatrixXd::Zero(longest_ + 1, n);
  integral_ = Eigen::VectorXd::Zero(n);
}

void PositionLaw::Reset() {
  newest_ = -1;
  filled_ = 0;
  integral_.setZero();
}

void PositionLaw::Update(const ControllerInput& input, ActuatorCommand& command) {
  const Eigen::VectorXd& q = input.sensors->joint_positions;
  const int rows = longest_ + 1;
  newest_ = (newest_ + 1) % rows;
  ++filled_;
  for (size_t k = 0; k < joints_.size(); ++k) {
    const int j = joints_[k];
    past_q_(newest_, k) = q(j);
    // the boards' derivative: mean of the last N backward differences = (q_k - q_{k-N}) / (N dt)
    const int N = std::min(derivative_samples_(k), filled_ - 1);
    const double dq = N > 0 ? (q(j) - past_q_((newest_ - N + rows) % rows, k)) / (N * period_) : 0.0;
    const double e = input.joint_position_reference(j) - q(j);
    integral_(k) = std::clamp(integral_(k) + e * period_, -integral_limit_(k), integral_limit_(k));
    // eq. 5.26 (5.29 with the integral)
    command.joint_acceleration(j) = input.joint_acceleration_reference(j) +
                                    kd_(k) * (input.joint_velocity_reference(j) - dq) + kp_(k) * e + ki_(k) * integral_(k);
  }
}

ControlLawInfo PositionLaw::Info() {
  ControlLawInfo info;
  info.name = "position";
  info.description = "position control through the decoupled motor input (thesis eq. 5.26, 5.29): y = q_d'' + kd e' + kp e + ki int e";
  info.gains = {{"kp", "1/s^2", 100, 0, "stiffness of the error dynamics e'' + kd e' + kp e = 0"},
                {"kd", "1/s", 20, 0, "damping of the error dynamics"},
                {"ki", "1/s^3", 0, 0, "integral of the position error (eq. 5.29)"},
                {"integral_limit", "rad s", 0.1, 0, "clamp of the error integral"},
                {"derivative_samples", "samples", 10, 1, "the boards' derivative: mean of the last N differences"}};
  info.make = [](const ControlLawSetup& setup) { return std::make_unique<PositionLaw>(setup); };
  return info;
}

FORCESIM_REGISTER_CONTROL_LAW(PositionLaw::Info())

}  // namespace forcesim::controllers
