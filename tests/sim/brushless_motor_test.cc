// The motor electrics against their closed forms (thesis eq. 5.1-5.3): stall current V/R and
// torque k_t V/R, the electrical time constant L/R, the exactness of the first-order step at any
// step size, the mean current as the integral, no-load speed k_t V / (k_t k_omega + R D_m) ~ V/k_omega,
// and the duty and supply saturations.
#include "sim/brushless_motor.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/icub.h"

namespace forcesim::sim {
namespace {

const actuation::BrushlessMotorParameters& ShoulderMotor1() {
  const actuation::ActuationParameters& a = test_support::Icub().actuation;
  return a.motors[a.FindMotor("l_shoulder_m0")];
}

TEST(BrushlessMotor, IcubShoulderMotorIsTable51sM1) {
  const actuation::BrushlessMotorParameters& m = ShoulderMotor1();
  EXPECT_EQ(m.resistance, 0.664);
  EXPECT_EQ(m.torque_constant, 0.0410);
  EXPECT_EQ(m.back_emf_constant, 0.0410);
  EXPECT_EQ(m.rotor_inertia, 9.2e-6);
  EXPECT_EQ(m.viscous_friction, 2.09e-6);
  EXPECT_EQ(m.duty_per_volt, 33.25);
  EXPECT_NE(m.source.find("Table 5.1"), std::string::npos);
  // L/R about 0.5 ms, shorter than the 1 ms step (why the step is solved exactly)
  EXPECT_GT(m.inductance / m.resistance, 3e-4);
  EXPECT_LT(m.inductance / m.resistance, 1e-3);
}

TEST(BrushlessMotor, StallCurrentAndTorqueAndTimeConstant) {
  const actuation::BrushlessMotorParameters& m = ShoulderMotor1();
  const double V = 12, tau_e = m.inductance / m.resistance;
  double i = 0;
  for (int k = 0; k < 100; ++k) i = actuation::StepMotorCurrent(m, V, 0, i, 1e-3).current_end;
  EXPECT_NEAR(i, V / m.resistance, 1e-12);                         // stall current V/R
  EXPECT_NEAR(m.torque_constant * i, 0.0410 * 12 / 0.664, 1e-12);  // stall torque k_t V/R
  // one electrical time constant from rest: 1 - 1/e of the stall current
  EXPECT_NEAR(actuation::StepMotorCurrent(m, V, 0, 0, tau_e).current_end, V / m.resistance * (1 - std::exp(-1.0)),
              1e-12);
  // the exact solution does not depend on the step: 1000 steps of 1 us = one of 1 ms
  double fine = 0, integral = 0;
  for (int k = 0; k < 1000; ++k) {
    const actuation::MotorCurrentStep s = actuation::StepMotorCurrent(m, V, 3.0, fine, 1e-6);
    integral += s.current_mean * 1e-6;
    fine = s.current_end;
  }
  const actuation::MotorCurrentStep coarse = actuation::StepMotorCurrent(m, V, 3.0, 0, 1e-3);
  EXPECT_NEAR(coarse.current_end, fine, 1e-10);
  EXPECT_NEAR(coarse.current_mean * 1e-3, integral, 1e-12);  // the mean is the step's exact integral
}

TEST(BrushlessMotor, NoLoadSpeedIsTheBackEmfBalance) {
  // I_m dw/dt = k_t i - D_m w with the step's mean current; integrated at 0.1 ms, 2 s.
  const actuation::BrushlessMotorParameters& m = ShoulderMotor1();
  const double V = 6, dt = 1e-4;
  double i = 0, w = 0;
  for (int k = 0; k < 20000; ++k) {
    const actuation::MotorCurrentStep s = actuation::StepMotorCurrent(m, V, w, i, dt);
    i = s.current_end;
    w += dt * (m.torque_constant * s.current_mean - m.viscous_friction * w) / m.rotor_inertia;
  }
  const double w_free =
      m.torque_constant * V / (m.torque_constant * m.back_emf_constant + m.resistance * m.viscous_friction);
  EXPECT_NEAR(w, w_free, 1e-6 * w_free);
  EXPECT_NEAR(w, V / m.back_emf_constant, 1e-3 * V / m.back_emf_constant);  // R D_m << k_t k_omega
}

TEST(BrushlessMotor, DutyAndSupplySaturate) {
  actuation::BrushlessMotorParameters m = ShoulderMotor1();
  EXPECT_DOUBLE_EQ(actuation::MotorVoltageFromDuty(m, 332.5), 10.0);        // h = 33.25 duty/V
  EXPECT_DOUBLE_EQ(actuation::MotorVoltageFromDuty(m, 5000), 800 / 33.25);  // the board's full scale binds first
  EXPECT_DOUBLE_EQ(actuation::MotorVoltageFromDuty(m, -5000), -800 / 33.25);
  m.supply_voltage = 12;
  EXPECT_DOUBLE_EQ(actuation::MotorVoltageFromDuty(m, 600), 12.0);  // then the supply
}

}  // namespace
}  // namespace forcesim::sim
