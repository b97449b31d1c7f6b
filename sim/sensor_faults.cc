#include "sim/sensor_faults.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sim/transmission.h"

namespace forcesim::sim {
namespace {

std::vector<std::string> Split(const std::string& channel) {
  std::vector<std::string> parts;
  std::stringstream s(channel);
  for (std::string part; std::getline(s, part, '.');) parts.push_back(part);
  return parts;
}

int IndexOf(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

std::string List(const std::vector<std::string>& names) {
  std::string all;
  for (const std::string& n : names) all += (all.empty() ? "" : ", ") + n;
  return all.empty() ? "none" : all;
}

[[noreturn]] void Refuse(const std::string& channel, const std::string& what) {
  throw std::invalid_argument("'" + channel + "': " + what);
}

// Components 0-2 of one three-axis stream, or the one an axis names.
std::vector<int> Axes(const std::vector<std::string>& parts, size_t at, const std::string& channel) {
  if (parts.size() == at) return {0, 1, 2};
  if (parts.size() == at + 1 && parts[at].size() == 1 && parts[at][0] >= 'x' && parts[at][0] <= 'z')
    return {parts[at][0] - 'x'};
  Refuse(channel, "expected an axis x, y or z at its end, or none (all three)");
}

}  // namespace

std::vector<std::string> MotorNames(const actuation::ActuationParameters& parameters,
                                    const std::vector<std::string>& joint_names) {
  const actuation::Transmission transmission(parameters, joint_names);
  std::vector<std::string> names;
  for (int k : transmission.motor_parameters_index()) names.push_back(parameters.motors[k].name);
  return names;
}

const std::vector<std::string>& SensorFaultKindNames() {
  static const std::vector<std::string> names = {"saturation", "dropout", "burst_loss", "nan",  "garbage",
                                                 "offset",     "drift",   "bias_walk",  "spike"};
  return names;
}

SensorFaults::SensorFaults(std::vector<SensorFault> faults, const SensorChannelNames& names, uint64_t seed)
    : faults_(std::move(faults)), seed_(seed) {
  using Stream = Slot::Stream;
  for (const SensorFault& fault : faults_) {
    const std::string& c = fault.channel;
    const std::vector<std::string> parts = Split(c);
    std::vector<Slot> slots;
    auto add = [&](Stream stream, int index, const std::vector<int>& components) {
      for (int k : components) slots.push_back({stream, index, k});
    };
    if (parts.size() >= 2 && parts[0] == "ft") {
      const int i = IndexOf(names.ft_sensors, parts[1]);
      if (i < 0) Refuse(c, "unknown F/T sensor '" + parts[1] + "'; the sensors are: " + List(names.ft_sensors));
      if (parts.size() == 2) {
        add(Stream::kFtForce, i, {0, 1, 2});
        add(Stream::kFtTorque, i, {0, 1, 2});
      } else if (parts[2] == "force" || parts[2] == "torque") {
        add(parts[2] == "force" ? Stream::kFtForce : Stream::kFtTorque, i, Axes(parts, 3, c));
      } else {
        Refuse(c, "expected ft.<sensor>, ft.<sensor>.force or .torque, with an axis or none");
      }
    } else if (parts.size() == 1 && parts[0] == "imu") {  // its three streams, as one frame
      for (Stream stream : {Stream::kGyro, Stream::kAccelerometer, Stream::kAngularAcceleration})
        add(stream, 0, {0, 1, 2});
    } else if (parts.size() >= 2 && parts[0] == "imu") {
      const std::vector<std::string> streams = {"angular_velocity", "linear_acceleration", "angular_acceleration"};
      const int s = IndexOf(streams, parts[1]);
      if (s < 0) Refuse(c, "expected imu, imu.angular_velocity, imu.linear_acceleration or imu.angular_acceleration");
      add(s == 0   ? Stream::kGyro
          : s == 1 ? Stream::kAccelerometer
                   : Stream::kAngularAcceleration,
          0, Axes(parts, 2, c));
    } else if (parts.size() == 2 && (parts[0] == "encoder" || parts[0] == "motor_encoder")) {
      const bool motor = parts[0] == "motor_encoder";
      const std::vector<std::string>& list = motor ? names.motors : names.joints;
      const int i = IndexOf(list, parts[1]);
      if (i < 0)
        Refuse(c, std::string("unknown ") + (motor ? "motor" : "joint") + " '" + parts[1] + "'; the " +
                      (motor ? "motors (with the motors in the loop)" : "joints") + " are: " + List(list));
      add(motor ? Stream::kMotorEncoder : Stream::kEncoder, i, {0});
    } else {
      Refuse(c,
             "expected ft.<sensor>[.force|.torque[.x|.y|.z]], imu[.<stream>[.x|.y|.z]], encoder.<joint> or "
             "motor_encoder.<motor>");
    }
    if (fault.kind == SensorFault::Kind::kBurstLoss && !(fault.lost > 0 && fault.lost <= fault.of))
      Refuse(c, "burst_loss: expected 0 < lost <= of frames, got lost " + std::to_string(fault.lost) + " of " +
                    std::to_string(fault.of));
    held_.emplace_back(slots.size(), 0.0);
    held_sampled_at_.emplace_back(slots.size(), 0.0);
    walk_.emplace_back(slots.size(), 0.0);
    slots_.push_back(std::move(slots));
  }
  frames_in_fault_.assign(faults_.size(), 0);
  Reset();
}

void SensorFaults::Reset() {
  generator_.seed(seed_ ^ 0x5eedfa17u);  // a stream of its own: the noise's is the same with or without faults
  for (auto& h : held_) std::fill(h.begin(), h.end(), 0.0);
  for (auto& h : held_sampled_at_) std::fill(h.begin(), h.end(), 0.0);
  for (auto& w : walk_) std::fill(w.begin(), w.end(), 0.0);
  std::fill(frames_in_fault_.begin(), frames_in_fault_.end(), 0);
}

double& SensorFaults::Value(sensors::SensorFrame& frame, const Slot& slot) {
  switch (slot.stream) {
    case Slot::Stream::kFtForce:
      return frame.ft[slot.index].force(slot.component);
    case Slot::Stream::kFtTorque:
      return frame.ft[slot.index].torque(slot.component);
    case Slot::Stream::kGyro:
      return frame.imu.angular_velocity(slot.component);
    case Slot::Stream::kAccelerometer:
      return frame.imu.linear_acceleration(slot.component);
    case Slot::Stream::kAngularAcceleration:
      return frame.imu.angular_acceleration(slot.component);
    case Slot::Stream::kEncoder:
      return frame.joint_positions(slot.index);
    case Slot::Stream::kMotorEncoder:
      break;
  }
  return frame.motor_positions(slot.index);
}

double& SensorFaults::SampleTime(sensors::SensorFrame& frame, const Slot& slot) {
  switch (slot.stream) {
    case Slot::Stream::kFtForce:
    case Slot::Stream::kFtTorque:
      return frame.sampled_at.ft[slot.index];
    case Slot::Stream::kGyro:
    case Slot::Stream::kAccelerometer:
    case Slot::Stream::kAngularAcceleration:
      return frame.sampled_at.imu;
    case Slot::Stream::kEncoder:
      return frame.sampled_at.joints(slot.index);
    case Slot::Stream::kMotorEncoder:
      break;
  }
  return frame.sampled_at.motors(slot.index);
}

spatial::Wrench SensorFaults::ForceTorqueOffset(int sensor, double time) const {
  using Kind = SensorFault::Kind;
  spatial::Wrench offset;
  for (size_t f = 0; f < faults_.size(); ++f) {
    const SensorFault& fault = faults_[f];
    if ((fault.kind != Kind::kOffset && fault.kind != Kind::kDrift) || time < fault.start - 1e-9 ||
        time >= fault.start + fault.duration - 1e-9)
      continue;
    const double value = fault.kind == Kind::kOffset ? fault.magnitude : fault.magnitude * (time - fault.start);
    for (const Slot& slot : slots_[f]) {
      if (slot.index != sensor) continue;
      if (slot.stream == Slot::Stream::kFtForce) offset.force(slot.component) += value;
      if (slot.stream == Slot::Stream::kFtTorque) offset.torque(slot.component) += value;
    }
  }
  return offset;
}

SensorFaults::Target SensorFaults::TargetOf(size_t f) const {
  const Slot& slot = slots_[f].front();  // every slot of a fault is of one unit
  switch (slot.stream) {
    case Slot::Stream::kFtForce:
    case Slot::Stream::kFtTorque:
      return {Target::Unit::kForceTorque, slot.index};
    case Slot::Stream::kEncoder:
      return {Target::Unit::kJoint, slot.index};
    case Slot::Stream::kMotorEncoder:
      return {Target::Unit::kMotor, slot.index};
    default:
      break;
  }
  return {Target::Unit::kImu, 0};
}

void SensorFaults::Apply(sensors::SensorFrame& frame, double dt) {
  for (size_t f = 0; f < faults_.size(); ++f) ApplyOne(f, frame, dt);
}

void SensorFaults::ApplyOne(size_t f, sensors::SensorFrame& frame, double dt) {
  using Kind = SensorFault::Kind;
  const SensorFault& fault = faults_[f];
  const double t = frame.time, eps = 1e-9;
  const bool active = t >= fault.start - eps && t < fault.start + fault.duration - eps;
  std::vector<double>& held = held_[f];
  const long n = frames_in_fault_[f];
  const bool lost =
      active && (fault.kind == Kind::kDropout || (fault.kind == Kind::kBurstLoss && n % fault.of < fault.lost));
  for (size_t k = 0; k < slots_[f].size(); ++k) {
    double& x = Value(frame, slots_[f][k]);
    double& sampled_at = SampleTime(frame, slots_[f][k]);
    if (lost) {  // not received: the last value and its time stamp stay
      x = held[k];
      sampled_at = held_sampled_at_[f][k];
      continue;
    }
    held_sampled_at_[f][k] = sampled_at;
    if (!active) {
      held[k] = x;  // what the software received last
      continue;
    }
    switch (fault.kind) {
      case Kind::kSaturation:
        x = std::clamp(x, -fault.magnitude, fault.magnitude);
        break;
      case Kind::kDropout:
      case Kind::kBurstLoss:
        break;
      case Kind::kNan:
        x = std::numeric_limits<double>::quiet_NaN();
        break;
      case Kind::kGarbage:
        x = fault.magnitude * uniform_(generator_);
        break;
      case Kind::kOffset:
        x += fault.magnitude;
        break;
      case Kind::kDrift:
        x += fault.magnitude * (t - fault.start);
        break;
      case Kind::kBiasWalk:
        walk_[f][k] += fault.magnitude * std::sqrt(dt) * normal_(generator_);
        x += walk_[f][k];
        break;
      case Kind::kSpike:
        if (n == 0) x += fault.magnitude;
        break;
    }
    held[k] = x;
  }
  if (active) ++frames_in_fault_[f];
}

}  // namespace forcesim::sim
