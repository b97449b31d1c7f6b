#include "sim/brushless_motor.h"

#include <algorithm>
#include <cmath>

namespace forcesim::actuation {

double MotorVoltageFromDuty(const BrushlessMotorParameters& motor, double duty) {
  const double clamped_duty = std::clamp(duty, -motor.duty_full_scale, motor.duty_full_scale);
  return std::clamp(clamped_duty / motor.duty_per_volt, -motor.supply_voltage, motor.supply_voltage);
}

MotorCurrentStep StepMotorCurrent(const BrushlessMotorParameters& motor, double voltage, double shaft_speed,
                                  double current, double dt) {
  // eq. 5.2 at steady state: R i_ss = V - k_omega omega_m
  const double steady = (voltage - motor.back_emf_constant * shaft_speed) / motor.resistance;
  if (!(motor.inductance > 0)) return {steady, steady};
  const double rate = motor.resistance / motor.inductance;  // 1 / (L/R) [1/s]
  const double decay = std::exp(-rate * dt);
  // i(t) = i_ss + (i0 - i_ss) e^(-t R/L); its mean over dt: i_ss + (i0 - i_ss) (1 - e^(-dt R/L)) / (dt R/L)
  const double mean = steady + (current - steady) * (-std::expm1(-rate * dt)) / (rate * dt);
  return {steady + (current - steady) * decay, mean};
}

}  // namespace forcesim::actuation