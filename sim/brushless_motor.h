// The electrics of one brushless motor driven by the boards' PWM (thesis eq. 5.1-5.3):
//   L di/dt + R i = V - k_omega omega_m,   tau_m = k_t i,   V = duty / h,
// V saturated at the supply and duty at the board's full scale. L/R (about 0.5 ms on iCub) is
// shorter than the 1 ms step, so the current is integrated exactly over a step with V and the
// shaft speed held (the first-order solution), never by explicit Euler:
//   i(t0 + s) = i_ss + (i0 - i_ss) e^(-s R / L),   i_ss = (V - k_omega omega_m) / R,
// and the step's mean current (its exact integral / dt) gives the torque impulse of the step.
#pragma once

#include "sim/actuation_parameters.h"

namespace forcesim::actuation {

// The voltage the bridge applies for a duty command: duty clamped to +-duty_full_scale, divided
// by h, clamped to +-supply_voltage [V].
double MotorVoltageFromDuty(const BrushlessMotorParameters& motor, double duty);

struct MotorCurrentStep {
  double current_end = 0;   // i(t0 + dt) [A]
  double current_mean = 0;  // (1/dt) integral of i over the step [A]
};

// One step of dt [s] from current i0 [A] with `voltage` [V] and the shaft speed [rad/s] held.
// With L = 0 the current is the steady state at once.
MotorCurrentStep StepMotorCurrent(const BrushlessMotorParameters& motor, double voltage, double shaft_speed,
                                  double current, double dt);

}  // namespace forcesim::actuation