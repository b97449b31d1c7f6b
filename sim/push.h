// A scripted external wrench on one link over a time window (a push by a hand, a tool).
#pragma once

#include <Eigen/Core>
#include <string>

namespace forcesim::sim {

struct Push {
  std::string link;                                         // robot link name
  Eigen::Vector3d point_in_link = Eigen::Vector3d::Zero();  // application point, link frame [m]
  Eigen::Vector3d force_world = Eigen::Vector3d::Zero();    // on the link, world frame [N]
  Eigen::Vector3d torque_world = Eigen::Vector3d::Zero();   // pure couple on the link, world frame [N m]
  double start_time = 0;                                    // [s]
  double duration = 0;                                      // [s]; active on [start, start + duration)
  bool sensed_by_skin = true;                               // the skin reports the push point like a contact
  // [s], <= duration / 2: the force and couple rise linearly from zero over the first ramp_time
  // and fall back over the last (a slowly varying push); 0: a step.
  double ramp_time = 0;

  bool ActiveAt(double t) const { return t >= start_time && t < start_time + duration; }
  // The fraction of force_world and torque_world applied at t (0 outside the window).
  double ScaleAt(double t) const {
    if (!ActiveAt(t)) return 0;
    if (!(ramp_time > 0)) return 1;
    const double in = (t - start_time) / ramp_time, out = (start_time + duration - t) / ramp_time;
    return in < 1 || out < 1 ? (in < out ? in : out) : 1.0;
  }
};

// A push resolved against a model: link index instead of name.
struct ResolvedPush {
  Push push;
  int link = -1;
};

}  // namespace forcesim::sim
