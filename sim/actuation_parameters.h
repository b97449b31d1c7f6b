// The robot's actuation as data: brushless motors and the transmissions (gears and cable or
// tendon couplings) from motors to joints (thesis Sect. 5.1). Plain parameters, no MuJoCo: the
// simulator's plant and the controllers' nominal models are both built from them, each from its
// own copy. Loaded from the robot configuration (models/<robot>/robot.yaml).
//
// Conventions (robots-configuration's, e.g. iCubLisboa01/hardware/mechanicals/*-mec.xml):
//  - q_m: motor angles after the gearbox; q_j = M2J q_m (the coupling, motor -> joint), so
//    q_m = J2M q_j with J2M = M2J^-1 (thesis eq. 5.8/5.9, T_mj = J2M).
//  - theta_m = N q_m: the motor shaft angles, N the gear ratio per motor (100 for iCub's
//    harmonic drives). Together theta_m = G q_j with G = N J2M.
//  - Torques by power conservation across the rigid transmission (eq. 5.12): tau_j = G^T tau_m
//    (eq. 5.14), tau_m the shaft torques.
//  - Rotor inertia and viscous friction reflected to the joints: G^T I_m G and G^T D_m G
//    (eq. 5.18), full matrices where motors are coupled.
#pragma once

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

namespace forcesim::actuation {

// One brushless motor and its power stage (thesis eq. 5.1-5.3, Table 5.1).
struct BrushlessMotorParameters {
  std::string name;
  double resistance = 0;         // R [ohm]
  double inductance = 0;         // L [H]
  double torque_constant = 0;    // k_t [N m/A]
  double back_emf_constant = 0;  // k_omega [V s/rad]
  double rotor_inertia = 0;      // I_m [kg m^2]
  double viscous_friction = 0;   // D_m [N m s/rad], shaft side
  double static_friction = 0;    // Coulomb friction [N m], shaft side
  double supply_voltage = 0;     // [V], the largest |V| the bridge can apply
  double duty_per_volt = 0;      // h [duty/V]: the boards' PWM units per volt
  double duty_full_scale = 0;    // largest |duty| the board accepts
  std::string source;            // where each value comes from (thesis table, robotology file)
};

// The motor parameters a scenario may scale on the plant (model error on purpose), by name.
inline const std::vector<std::pair<std::string, double BrushlessMotorParameters::*>>& ScalableMotorParameters() {
  static const std::vector<std::pair<std::string, double BrushlessMotorParameters::*>> parameters = {
      {"resistance", &BrushlessMotorParameters::resistance},
      {"inductance", &BrushlessMotorParameters::inductance},
      {"torque_constant", &BrushlessMotorParameters::torque_constant},
      {"back_emf_constant", &BrushlessMotorParameters::back_emf_constant},
      {"rotor_inertia", &BrushlessMotorParameters::rotor_inertia},
      {"viscous_friction", &BrushlessMotorParameters::viscous_friction},
      {"static_friction", &BrushlessMotorParameters::static_friction}};
  return parameters;
}

// Motors coupled to joints by one coupling matrix (one joint group of a board, or one joint).
struct TransmissionParameters {
  std::string name;
  std::vector<std::string> joints;  // q_j order of the matrix rows
  std::vector<std::string> motors;  // q_m order of its columns (BrushlessMotorParameters::name)
  Eigen::MatrixXd motor_to_joint;   // M2J (joints x motors), square and invertible
  Eigen::VectorXd gear_ratio;       // N per motor
  std::string source;
};

struct ActuationParameters {
  std::vector<BrushlessMotorParameters> motors;
  std::vector<TransmissionParameters> transmissions;
  int FindMotor(const std::string& name) const {
    for (size_t k = 0; k < motors.size(); ++k)
      if (motors[k].name == name) return static_cast<int>(k);
    return -1;
  }
};

}  // namespace forcesim::actuation