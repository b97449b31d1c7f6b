// icub_forcesim.Estimator: the EOG estimator alone on numpy arrays of a whole log, set up as offline
// mode sets it up (scenarios/offline/offline_setup.h), so that its estimates equal offline mode's
// on the same sensors.csv bit for bit.
#include "python/bindings/estimator.h"

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <optional>

#include "estimator/estimation_loop.h"
#include "models/robot_config/robot_config.h"
#include "scenarios/offline/offline_setup.h"

namespace py = pybind11;

namespace forcesim::python {
namespace {

using scenarios::offline::OfflineOptions;
using Rows = py::array_t<double, py::array::c_style | py::array::forcecast>;

struct PyEstimator {
  robot::RobotConfig robot;
  OfflineOptions options;
  std::optional<scenarios::recording::SensorLogDescription> described;
  std::unique_ptr<estimator::EogModel> model;
};

std::unique_ptr<PyEstimator> MakeEstimator(const std::optional<std::string>& robot_config,
                                           const std::optional<std::string>& urdf,
                                           const std::optional<std::string>& sensors_yaml,
                                           std::optional<bool> fixed_base) {
  auto e = std::make_unique<PyEstimator>();
  e->robot = robot::LoadRobotConfig(robot_config.value_or(robot::DefaultRobotConfigFile()));
  e->options.urdf = urdf.value_or("");
  e->options.fixed_base_kinematics = fixed_base;
  if (sensors_yaml) e->described = scenarios::recording::LoadSensorLogDescription(*sensors_yaml);
  e->model = scenarios::offline::MakeOfflineModel(e->options, e->robot, e->described);
  return e;
}

// An array of the given shape ((-1): any length along that axis), else ValueError naming it.
void CheckShape(const Rows& a, const char* name, std::vector<py::ssize_t> shape) {
  bool ok = a.ndim() == static_cast<py::ssize_t>(shape.size());
  for (size_t k = 0; ok && k < shape.size(); ++k) ok = shape[k] < 0 || a.shape(k) == shape[k];
  if (ok) return;
  std::string expected = "(", got = "(";
  for (size_t k = 0; k < shape.size(); ++k)
    expected += (k ? ", " : "") + (shape[k] < 0 ? "T" : std::to_string(shape[k]));
  for (py::ssize_t k = 0; k < a.ndim(); ++k) got += (k ? ", " : "") + std::to_string(a.shape(k));
  throw py::value_error(std::string(name) + ": expected an array of shape " + expected + "), got " + got + ")");
}

struct LogArrays {
  Rows time, q, ft, gyro, accelerometer;
  std::optional<Rows> angular_acceleration;
  std::vector<std::tuple<double, std::string, Eigen::Vector3d>> skin;  // time-sorted
};

// What the run keeps per published row.
struct EstimateRows {
  std::vector<double> time, tau, dq, ddq, wrench, predicted;
  std::vector<int> contacts;
};

void Record(const estimator::WholeBodyEstimator& est, double t, EstimateRows& out) {
  const estimator::EogData& d = est.data();
  const estimator::EogMeasurements& m = est.measurements();
  out.time.push_back(t);
  for (Eigen::Index j = 0; j < d.joint_torques.size(); ++j) {
    out.tau.push_back(d.joint_torques(j));
    out.dq.push_back(m.dq(j));
    out.ddq.push_back(m.ddq(j));
  }
  for (const estimator::SubgraphEstimate& g : d.subgraphs) {
    for (int k = 0; k < 3; ++k) out.wrench.push_back(g.wrench_at_point_in_link.force(k));
    for (int k = 0; k < 3; ++k) out.wrench.push_back(g.wrench_at_point_in_link.torque(k));
    out.contacts.push_back(g.num_contacts);
  }
  for (const spatial::Wrench& w : d.predicted_ft) {
    for (int k = 0; k < 3; ++k) out.predicted.push_back(w.force(k));
    for (int k = 0; k < 3; ++k) out.predicted.push_back(w.torque(k));
  }
}

// Row r's measurements; the skin contacts within half a sample of it (as offline mode joins them).
void FillRow(const PyEstimator& e, const LogArrays& log, bool with_angular_acceleration, py::ssize_t r, double dt,
             size_t& next_skin, estimator::EogMeasurements& in) {
  const int n = e.model->num_joints(), n_ft = static_cast<int>(e.model->ft_sensors().size());
  for (int j = 0; j < n; ++j) in.q(j) = log.q.at(r, j);
  for (int i = 0; i < n_ft; ++i) {
    in.ft[i].force << log.ft.at(r, i, 0), log.ft.at(r, i, 1), log.ft.at(r, i, 2);
    in.ft[i].torque << log.ft.at(r, i, 3), log.ft.at(r, i, 4), log.ft.at(r, i, 5);
  }
  in.imu_angular_velocity << log.gyro.at(r, 0), log.gyro.at(r, 1), log.gyro.at(r, 2);
  in.imu_linear_acceleration << log.accelerometer.at(r, 0), log.accelerometer.at(r, 1), log.accelerometer.at(r, 2);
  if (with_angular_acceleration) {
    const Rows& a = *log.angular_acceleration;
    in.imu_angular_acceleration << a.at(r, 0), a.at(r, 1), a.at(r, 2);
  }
  in.contacts.clear();
  const double t = log.time.at(r);
  for (; next_skin < log.skin.size() && std::get<0>(log.skin[next_skin]) <= t + dt / 2; ++next_skin) {
    const auto& [time, link, centroid] = log.skin[next_skin];
    if (time < t - dt / 2)
      throw py::value_error("skin: contact at t = " + std::to_string(time) +
                            " s matches no row (within half a sample)");
    const int l = e.model->FindLink(link);
    if (l < 0) throw py::value_error("skin: unknown link '" + link + "'");
    in.contacts.push_back({l, centroid});
  }
}

py::dict Outputs(const PyEstimator& e, const EstimateRows& out) {
  const auto rows = static_cast<py::ssize_t>(out.time.size());
  const auto n = static_cast<py::ssize_t>(e.model->num_joints());
  const auto n_sub = static_cast<py::ssize_t>(e.model->subgraphs().size());
  const auto n_ft = static_cast<py::ssize_t>(e.model->ft_sensors().size());
  auto array = [](const std::vector<double>& v, std::vector<py::ssize_t> shape) {
    py::array_t<double> a(shape);
    std::copy(v.begin(), v.end(), a.mutable_data());
    return a;
  };
  py::dict d;
  d["time"] = array(out.time, {rows});
  d["joint_torques"] = array(out.tau, {rows, n});
  d["dq"] = array(out.dq, {rows, n});
  d["ddq"] = array(out.ddq, {rows, n});
  d["external_wrench"] = array(out.wrench, {rows, n_sub, 6});
  py::array_t<std::int32_t> contacts({rows, n_sub});
  std::copy(out.contacts.begin(), out.contacts.end(), contacts.mutable_data());
  d["num_contacts"] = contacts;
  d["predicted_ft"] = array(out.predicted, {rows, n_ft, 6});
  return d;
}

LogArrays CheckedLog(const PyEstimator& e, Rows time, Rows q, Rows ft, Rows gyro, Rows accelerometer,
                     std::optional<Rows> angular_acceleration, const py::list& skin) {
  const py::ssize_t rows = time.shape(0);
  CheckShape(time, "time", {-1});
  CheckShape(q, "joint_positions", {rows, e.model->num_joints()});
  CheckShape(ft, "ft", {rows, static_cast<py::ssize_t>(e.model->ft_sensors().size()), 6});
  CheckShape(gyro, "imu_angular_velocity", {rows, 3});
  CheckShape(accelerometer, "imu_linear_acceleration", {rows, 3});
  if (angular_acceleration) CheckShape(*angular_acceleration, "imu_angular_acceleration", {rows, 3});
  LogArrays log{time, q, ft, gyro, accelerometer, angular_acceleration, {}};
  for (const py::handle& c : skin) {
    const auto entry = c.cast<std::tuple<double, std::string, Eigen::Vector3d>>();
    if (!log.skin.empty() && std::get<0>(entry) < std::get<0>(log.skin.back()))
      throw py::value_error("skin: expected contacts in time order");
    log.skin.push_back(entry);
  }
  return log;
}

py::dict Run(const PyEstimator& e, Rows time, Rows q, Rows ft, Rows gyro, Rows accelerometer,
             std::optional<Rows> angular_acceleration, const py::list& skin) {
  if (time.ndim() != 1) throw py::value_error("time: expected a 1-dimensional array");
  const LogArrays log = CheckedLog(e, time, q, ft, gyro, accelerometer, angular_acceleration, skin);
  const py::ssize_t rows = time.shape(0);
  const std::vector<double> times(time.data(), time.data() + rows);
  double dt = 0;
  try {
    dt = scenarios::offline::UniformSampleTime(
        times, "arrays", [](size_t row) { return "row " + std::to_string(row); }, "time: expected at least two rows");
  } catch (const std::runtime_error& error) {
    throw py::value_error(error.what());
  }
  const scenarios::offline::OfflineEstimatorSetup setup =
      scenarios::offline::SetUpOfflineEstimator(e.options, e.described, dt);
  if (setup.imu_has_angular_acceleration && !angular_acceleration)
    throw py::value_error("imu_angular_acceleration: the description says the IMU measures it; expected the array");
  estimator::EstimationLoop loop(*e.model, setup.settings, setup.schedule);
  EstimateRows out;
  size_t next_skin = 0;
  for (py::ssize_t r = 0; r < rows; ++r) {
    FillRow(e, log, setup.imu_has_angular_acceleration, r, dt, next_skin, loop.input());
    if (!loop.IsDue(r)) continue;
    bool published = false;
    try {
      published = loop.Update(times[r] - times[0]);
    } catch (const std::invalid_argument& error) {
      throw py::value_error("row " + std::to_string(r) + ": " + error.what());
    }
    if (published) Record(loop.estimator(), times[r], out);
  }
  return Outputs(e, out);
}

}  // namespace

void BindEstimator(py::module_& m) {
  py::class_<PyEstimator>(m, "Estimator",
                          "The EOG estimator alone on arrays of a whole log, set up as offline mode sets it up: its "
                          "estimates equal offline mode's on the same sensors.csv bit for bit.")
      .def(py::init(&MakeEstimator), py::arg("robot") = py::none(), py::arg("urdf") = py::none(),
           py::arg("sensors_yaml") = py::none(), py::arg("fixed_base") = py::none(),
           "robot: a robot.yaml (default: the project iCub's); urdf: the estimator's model (default: the "
           "configuration's); sensors_yaml: what stands behind the log, as a run writes it (its estimator's windows, "
           "period and F/T offset calibration); fixed_base: kinematics from the fixed base instead of the IMU.")
      .def_property_readonly(
          "joint_names", [](const PyEstimator& e) { return e.model->joint_names(); },
          "the model's joints: the columns of joint_positions and of the joint outputs")
      .def_property_readonly(
          "ft_sensor_names",
          [](const PyEstimator& e) {
            std::vector<std::string> names;
            for (const auto& s : e.model->ft_sensors()) names.push_back(s.name);
            return names;
          },
          "the model's F/T sensors: the order of ft and predicted_ft")
      .def_property_readonly(
          "subgraph_names",
          [](const PyEstimator& e) {
            std::vector<std::string> names;
            for (const auto& g : e.model->subgraphs()) names.push_back(g.default_link);
            return names;
          },
          "the sub-graphs (named after their default link): the order of external_wrench")
      .def(
          "run", &Run, py::arg("time"), py::arg("joint_positions"), py::arg("ft"), py::arg("imu_angular_velocity"),
          py::arg("imu_linear_acceleration"), py::arg("imu_angular_acceleration") = py::none(),
          py::arg("skin") = py::list(),
          "Estimates every row: time (T,) [s], uniformly sampled; joint_positions (T, joints) [rad] in joint_names "
          "order; ft (T, sensors, 6) [N, N m] in ft_sensor_names order, each sensor's frame; the IMU's (T, 3) [rad/s], "
          "[m/s^2] (and [rad/s^2] when it measures it); skin: [(time, link, [x, y, z] in the link frame)] in time "
          "order. Returns the published rows: time, joint_torques, dq, ddq (T', joints), external_wrench (T', "
          "sub-graphs, 6; link frame), num_contacts, predicted_ft (T', sensors, 6).");
}

}  // namespace forcesim::python
