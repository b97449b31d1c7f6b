#include "python/bindings/frames.h"

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>

#include "estimator/eog_data.h"
#include "sim/robot_layout.h"
#include "sim/sensor_frame.h"
#include "sim/truth_frame.h"

namespace py = pybind11;

namespace forcesim::python {

// Records of the structured arrays (numpy dtypes below).
struct SkinRecord {
  std::int32_t link;    // index into link_names
  double centroid[3];   // [m], link frame
  std::int32_t points;  // contact points in the patch
};
struct ContactRecord {
  std::int32_t link;   // the robot link touched, index into link_names
  std::int32_t other;  // the other robot link for a self-contact, -1 for the environment
  double position[3];  // [m], world
  double normal[3];    // world, from the other body towards the link
  double force[3];     // [N], world, by the other body on the link
};
struct ExternalRecord {
  std::int32_t link;        // index into link_names
  double point[3];          // [m], world: the centroid of the link's contact and push points
  double point_in_link[3];  // [m], link frame
  double force[3];          // [N], world, on the link
  double torque[3];         // [N m], world, about point
  std::int32_t points;
};

namespace {

using scenarios::session::Session;
using Array = py::array_t<double>;

Array Vector(const Eigen::VectorXd& v) {
  Array a(v.size());
  std::copy(v.data(), v.data() + v.size(), a.mutable_data());
  return a;
}

Array Vector3(const Eigen::Vector3d& v) { return Vector(Eigen::VectorXd(v)); }

// One row [fx, fy, fz, tx, ty, tz] per wrench.
Array Wrenches(const std::vector<spatial::Wrench>& wrenches) {
  Array a({static_cast<py::ssize_t>(wrenches.size()), py::ssize_t{6}});
  double* out = a.mutable_data();
  for (const spatial::Wrench& w : wrenches) {
    for (int k = 0; k < 3; ++k) *out++ = w.force(k);
    for (int k = 0; k < 3; ++k) *out++ = w.torque(k);
  }
  return a;
}

void Copy3(const Eigen::Vector3d& v, double* out) {
  for (int k = 0; k < 3; ++k) out[k] = v(k);
}

py::array_t<SkinRecord> Skin(const sensors::SensorFrame& s) {
  py::array_t<SkinRecord> a(static_cast<py::ssize_t>(s.skin.size()));
  SkinRecord* out = a.mutable_data();
  for (const sensors::SkinContact& c : s.skin) {
    out->link = c.link;
    Copy3(c.centroid_in_link, out->centroid);
    out->points = c.num_points;
    ++out;
  }
  return a;
}

py::dict Sensors(const Session& session) {
  const sensors::SensorFrame& s = session.sensors();
  py::dict d;
  d["time"] = s.time;
  d["joint_positions"] = Vector(s.joint_positions);
  d["ft"] = Wrenches(s.ft);
  d["imu_angular_velocity"] = Vector3(s.imu.angular_velocity);
  d["imu_linear_acceleration"] = Vector3(s.imu.linear_acceleration);
  d["imu_angular_acceleration"] = Vector3(s.imu.angular_acceleration);
  d["motor_positions"] = Vector(s.motor_positions);
  d["motor_currents"] = Vector(s.motor_currents);
  d["skin"] = Skin(s);
  return d;
}

py::array_t<ContactRecord> Contacts(const sim::TruthFrame& t) {
  py::array_t<ContactRecord> a(static_cast<py::ssize_t>(t.contacts.size()));
  ContactRecord* out = a.mutable_data();
  for (const sim::ContactTruth& c : t.contacts) {
    out->link = c.link;
    out->other = c.other_link;
    Copy3(c.position_world, out->position);
    Copy3(c.normal_world, out->normal);
    Copy3(c.force_on_link_world, out->force);
    ++out;
  }
  return a;
}

py::array_t<ExternalRecord> External(const sim::TruthFrame& t) {
  py::ssize_t n = 0;
  for (const auto& e : t.external) n += e.active;
  py::array_t<ExternalRecord> a(n);
  ExternalRecord* out = a.mutable_data();
  for (size_t link = 0; link < t.external.size(); ++link) {
    const sim::ExternalWrenchTruth& e = t.external[link];
    if (!e.active) continue;
    out->link = static_cast<std::int32_t>(link);
    Copy3(e.point_world, out->point);
    Copy3(e.point_in_link, out->point_in_link);
    Copy3(e.wrench_at_point_in_world.force, out->force);
    Copy3(e.wrench_at_point_in_world.torque, out->torque);
    out->points = e.num_points;
    ++out;
  }
  return a;
}

py::dict Motors(const sim::MotorTruth& m) {
  py::dict d;
  d["shaft_angle"] = Vector(m.shaft_angle);
  d["shaft_speed"] = Vector(m.shaft_speed);
  d["duty"] = Vector(m.duty);
  d["voltage"] = Vector(m.voltage);
  d["back_emf_voltage"] = Vector(m.back_emf_voltage);
  d["current"] = Vector(m.current);
  d["mean_current"] = Vector(m.mean_current);
  d["shaft_torque"] = Vector(m.shaft_torque);
  d["electrical_power"] = Vector(m.electrical_power);
  d["mechanical_power"] = Vector(m.mechanical_power);
  return d;
}

py::dict Truth(const Session& session) {
  const sim::TruthFrame& t = session.truth();
  py::dict d;
  d["time"] = t.time;
  d["q"] = Vector(t.q);
  d["dq"] = Vector(t.dq);
  d["ddq"] = Vector(t.ddq);
  d["joint_torques"] = Vector(t.joint_torque);
  d["joint_wrenches"] = Wrenches(t.joint_wrench_parent_on_child_at_joint_in_child);
  d["ft"] = Wrenches(t.ft);
  d["base_position"] = Vector3(t.base_position_world);
  const Eigen::Quaterniond& q = t.base_orientation_world;
  d["base_orientation"] = Vector(Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()));
  d["base_linear_velocity"] = Vector3(t.base_linear_velocity_world);
  d["base_angular_velocity"] = Vector3(t.base_angular_velocity_world);
  d["imu_angular_velocity"] = Vector3(t.imu.angular_velocity);
  d["imu_linear_acceleration"] = Vector3(t.imu.linear_acceleration);
  d["imu_angular_acceleration"] = Vector3(t.imu.angular_acceleration);
  d["contacts"] = Contacts(t);
  d["external"] = External(t);
  d["motors"] = Motors(t.motors);
  return d;
}

// Per estimator sub-graph: its external wrench in the contact link frame, the contact counts and
// the least squares' rank and residual.
void AddSubgraphEstimates(const estimator::EogData& e, py::dict& d) {
  const auto n = static_cast<py::ssize_t>(e.subgraphs.size());
  std::vector<spatial::Wrench> wrenches;
  Array point({n, py::ssize_t{3}}), residual(n);
  py::array_t<std::int32_t> link(n), contacts(n), rank(n);
  py::array_t<bool> contact(n);
  for (py::ssize_t g = 0; g < n; ++g) {
    const estimator::SubgraphEstimate& s = e.subgraphs[g];
    wrenches.push_back(s.wrench_at_point_in_link);
    Copy3(s.point_in_link, point.mutable_data() + 3 * g);
    residual.mutable_data()[g] = s.residual_norm;
    link.mutable_data()[g] = s.link;
    contacts.mutable_data()[g] = s.num_contacts;
    rank.mutable_data()[g] = s.rank;
    contact.mutable_data()[g] = s.contact;
  }
  d["external_wrench"] = Wrenches(wrenches);
  d["external_point"] = point;
  d["external_link"] = link;
  d["contact"] = contact;
  d["num_contacts"] = contacts;
  d["rank"] = rank;
  d["residual"] = residual;
}

// None without the estimator. Joint and F/T arrays in the robot's orders (as sensors and truth),
// NaN where the estimator has no such joint; sub-graphs in the estimator's order.
py::object Estimates(const Session& session) {
  if (!session.has_estimator()) return py::none();
  const estimator::EogData& e = session.estimator().data();
  const estimator::EogMeasurements& m = session.estimator().measurements();
  const scenarios::session::SimEstimatorMap& map = session.estimator_map();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Eigen::VectorXd tau = Eigen::VectorXd::Constant(session.layout().num_joints(), nan), dq = tau, ddq = tau;
  for (size_t j = 0; j < map.sim_joint_of_estimator_joint.size(); ++j) {
    tau(map.sim_joint_of_estimator_joint[j]) = e.joint_torques(j);
    dq(map.sim_joint_of_estimator_joint[j]) = m.dq(j);
    ddq(map.sim_joint_of_estimator_joint[j]) = m.ddq(j);
  }
  std::vector<spatial::Wrench> predicted(session.layout().ft.size());
  for (size_t i = 0; i < map.sim_ft_of_estimator_ft.size(); ++i)
    predicted[map.sim_ft_of_estimator_ft[i]] = e.predicted_ft[i];
  py::dict d;
  d["published"] = session.estimated_this_tick();
  d["joint_torques"] = Vector(tau);
  d["dq"] = Vector(dq);
  d["ddq"] = Vector(ddq);
  d["predicted_ft"] = Wrenches(predicted);
  AddSubgraphEstimates(e, d);
  return std::move(d);
}

py::dict Controls(const Session& session) {
  const controllers::ControllerInput& in = session.controller_input();
  const controllers::ActuatorCommand& c = session.command();
  py::dict d;
  d["time"] = in.time;
  d["joint_position_reference"] = Vector(in.joint_position_reference);
  d["joint_velocity_reference"] = Vector(in.joint_velocity_reference);
  d["joint_acceleration_reference"] = Vector(in.joint_acceleration_reference);
  d["joint_positions_seen"] = Vector(session.law_joint_positions());
  d["virtual_joint_torques"] = Vector(in.virtual_joint_torques);
  d["virtual_torques_time"] = in.virtual_torques_time;
  d["gravity_torques"] = Vector(in.gravity_torques);
  d["joint_torque_command"] = Vector(c.joint_torque);
  d["joint_acceleration_command"] = Vector(c.joint_acceleration);
  d["motor_duty"] = Vector(c.motor_duty);
  d["desired_torque"] = Vector(c.desired_torque);
  d["fallback"] = Vector(c.joint_fallback.cast<double>());
  return d;
}

// What each array holds: "<frame>.<key>" -> unit, frame and convention, as the CSV headers say.
std::map<std::string, std::string> Descriptions() {
  return {
      {"sensors.time", "[s] the instant every field describes"},
      {"sensors.joint_positions", "[rad] joint encoders, joint_names order"},
      {"sensors.ft",
       "[N, N m] per F/T sensor (ft_sensor_names) fx fy fz tx ty tz in its sensor frame, its URDF's "
       "measure direction (iCub: the distal part on the proximal part), torque about the sensor origin"},
      {"sensors.imu_angular_velocity", "[rad/s] IMU frame"},
      {"sensors.imu_linear_acceleration", "[m/s^2] IMU frame, proper acceleration (+9.81 up at rest)"},
      {"sensors.imu_angular_acceleration", "[rad/s^2] IMU frame; zero when the IMU lacks it"},
      {"sensors.motor_positions", "[rad] motor shaft, hall encoders, motor_names order (empty without motors)"},
      {"sensors.motor_currents", "[A] motor_names order"},
      {"sensors.skin", "structured: link (index into link_names), centroid [m] link frame, points"},
      {"truth.q", "[rad] joint_names order"},
      {"truth.dq", "[rad/s]"},
      {"truth.ddq", "[rad/s^2]"},
      {"truth.joint_torques", "[N m] transmitted torque per joint"},
      {"truth.joint_wrenches", "[N, N m] per joint: parent on child at the joint origin, child link frame"},
      {"truth.ft", "[N, N m] noise-free F/T, as sensors.ft"},
      {"truth.base_position", "[m] world"},
      {"truth.base_orientation", "quaternion w x y z, world"},
      {"truth.base_linear_velocity", "[m/s] world"},
      {"truth.base_angular_velocity", "[rad/s] world"},
      {"truth.contacts",
       "structured: link, other (-1: environment), position [m] world, normal world (towards the "
       "link), force [N] world on the link"},
      {"truth.external",
       "structured, per link with contacts or pushes: point [m] world, point_in_link [m], force "
       "[N] and torque [N m] world on the link about point, points"},
      {"truth.motors",
       "per motor (motor_names): shaft_angle [rad], shaft_speed [rad/s], duty, voltage [V], "
       "back_emf_voltage [V], current [A], mean_current [A], shaft_torque [N m], powers [W]"},
      {"estimates.joint_torques", "[N m] virtual joint torques (eq. 4.1), joint_names order; NaN where undetermined"},
      {"estimates.dq", "[rad/s] what the estimator used"},
      {"estimates.ddq", "[rad/s^2] what the estimator used"},
      {"estimates.predicted_ft", "[N, N m] the no-contact F/T prediction, as sensors.ft"},
      {"estimates.external_wrench",
       "[N, N m] per sub-graph (subgraph_names): on external_link about "
       "external_point, in the link frame"},
      {"estimates.external_point", "[m] link frame"},
      {"estimates.external_link", "index into estimator_link_names"},
      {"estimates.contact", "the skin reports a contact on the sub-graph"},
      {"estimates.rank", "rank of several contacts' least squares (0: one contact or none)"},
      {"estimates.residual", "[N] of several contacts' least squares"},
      {"controls.virtual_joint_torques", "[N m] held, as the laws saw them; NaN until the first delivery"},
      {"controls.joint_torque_command", "[N m] joint_names order"},
      {"controls.joint_acceleration_command", "[rad/s^2] the decoupled input (eq. 5.24)"},
      {"controls.motor_duty", "PWM duty per motor, the boards' units"},
  };
}

void BindNames(py::class_<PySession>& c) {
  c.def_property_readonly(
      "joint_names",
      [](const PySession& p) {
        const Session& s = p.session;
        return s.layout().joint_names;
      },
      "the robot's movable joints, the order of every joint array");
  c.def_property_readonly(
      "link_names",
      [](const PySession& p) {
        const Session& s = p.session;
        return s.layout().link_names;
      },
      "the robot's links (bodies), what link indices of sensors and truth index");
  c.def_property_readonly(
      "ft_sensor_names",
      [](const PySession& p) {
        const Session& s = p.session;
        std::vector<std::string> names;
        for (const auto& ft : s.layout().ft) names.push_back(ft.name);
        return names;
      },
      "the F/T sensors, the order of every F/T array");
  c.def_property_readonly(
      "motor_names",
      [](const PySession& p) {
        const Session& s = p.session;
        return s.simulator().has_motors() ? s.simulator().motors().motor_names() : std::vector<std::string>{};
      },
      "the motors (empty with ideal joint torques), the order of every motor array");
  c.def_property_readonly(
      "subgraph_names",
      [](const PySession& p) {
        const Session& s = p.session;
        std::vector<std::string> names;
        if (s.has_estimator())
          for (const auto& g : s.estimator_model().subgraphs()) names.push_back(g.default_link);
        return names;
      },
      "the estimator's sub-graphs (named after their default link), the order of its external wrenches");
  c.def_property_readonly(
      "estimator_link_names",
      [](const PySession& p) {
        const Session& s = p.session;
        return s.has_estimator() ? s.estimator_model().link_names() : std::vector<std::string>{};
      },
      "the estimator model's links, what estimates()['external_link'] indexes");
  c.def(
      "subgraph_of_link",
      [](const PySession& p, const std::string& link) {
        const Session& s = p.session;
        const int l = s.has_estimator() ? s.estimator_model().FindLink(link) : -1;
        if (l < 0) throw py::value_error("no estimator link '" + link + "'");
        const estimator::EogModel& model = s.estimator_model();
        return model.nodes()[model.link_frames()[l].node].subgraph;
      },
      py::arg("link"), "The estimator's sub-graph (index into subgraph_names) that holds a link.");
}

}  // namespace

std::string JoinNames(const std::vector<std::string>& names) {
  std::string all;
  for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
  return all;
}

void BindFrames(py::class_<PySession>& c) {
  PYBIND11_NUMPY_DTYPE(SkinRecord, link, centroid, points);
  PYBIND11_NUMPY_DTYPE(ContactRecord, link, other, position, normal, force);
  PYBIND11_NUMPY_DTYPE(ExternalRecord, link, point, point_in_link, force, torque, points);
  c.def(
      "sensors", [](const PySession& p) { return Sensors(p.session); },
      "What the robot measured in the last step (a dict of new arrays; describe()).");
  c.def(
      "truth", [](const PySession& p) { return Truth(p.session); },
      "What really happened at the same instant (a dict of new arrays; describe()).");
  c.def(
      "estimates", [](const PySession& p) { return Estimates(p.session); },
      "The estimator's outputs of its last update, held between updates; None without the estimator.");
  c.def(
      "controls", [](const PySession& p) { return Controls(p.session); },
      "What the control laws saw and commanded in the last step.");
  c.def_static("describe", &Descriptions, "'<frame>.<key>' -> unit, frame and convention of each array.");
  BindNames(c);
}

}  // namespace forcesim::python
