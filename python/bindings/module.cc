// The Python module icub_forcesim._core (pybind11): scenarios, the session stepped tick by tick with
// its sensor, truth, estimate and control frames as numpy arrays, commands and pushes from Python.
// The project's own types only, never MuJoCo objects. Every accessor returns new arrays (copies):
// a frame read stays as it was when the session steps on.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <utility>

#include "estimator/robot_description.h"
#include "models/robot_config/input_error.h"
#include "python/bindings/estimator.h"
#include "python/bindings/frames.h"
#include "python/bindings/py_session.h"
#include "scenarios/config/scenario.h"
#include "scenarios/config/scenario_schema.h"
#include "scenarios/session/session.h"
#include "sim/robot_layout.h"

namespace py = pybind11;

namespace forcesim::python {
namespace {

using scenarios::config::Scenario;
using scenarios::config::ScenarioOverride;
using scenarios::session::Session;

// {"controllers[0].gains.kp": 3, "noise": {"preset": "realistic"}} -> --set overrides (YAML values).
std::vector<ScenarioOverride> Overrides(const py::dict& overrides) {
  std::vector<ScenarioOverride> out;
  const py::object dumps = py::module_::import("json").attr("dumps");
  for (const auto& [key, value] : overrides) {
    // JSON is YAML: numbers, strings, lists and maps keep their types
    out.push_back({py::str(key).cast<std::string>(), dumps(value).cast<std::string>()});
  }
  return out;
}

void BindScenario(py::module_& m) {
  py::class_<Scenario>(m, "Scenario",
                       "A scenario, read and checked against its scene and robot (scenarios/README.md). "
                       "Make one with load_scenario, scenario_from_text or default_scenario.")
      .def_readonly("name", &Scenario::name, "names the output folder")
      .def_readonly("description", &Scenario::description, "free text")
      .def_readonly("source", &Scenario::source, "the file it was read from")
      .def_readonly("scene_file", &Scenario::scene_file, "the MJCF scene, resolved")
      .def_readonly("duration", &Scenario::duration, "[s]")
      .def("__repr__", [](const Scenario& s) { return "<Scenario " + s.name + " from " + s.source + ">"; });
  m.def(
      "load_scenario",
      [](const std::string& path, const py::dict& overrides) {
        Scenario s = scenarios::config::LoadScenarioFile(path, Overrides(overrides));
        s.overrides = Overrides(overrides);
        return s;
      },
      py::arg("path"), py::arg("overrides") = py::dict(),
      "Reads a scenario file. overrides: {field path: value}, as the command line's --set "
      "(e.g. {'duration': 1.0, 'controllers[0].gains.kp': 30}). Raises InputError naming the file, the field "
      "and what was expected.");
  m.def(
      "scenario_from_text",
      [](const std::string& text, const std::string& base_dir, const py::dict& overrides) {
        Scenario s = scenarios::config::LoadScenarioText(text, "<text>", base_dir, Overrides(overrides));
        s.overrides = Overrides(overrides);
        return s;
      },
      py::arg("text"), py::arg("base_dir") = ".", py::arg("overrides") = py::dict(),
      "Reads a scenario from YAML text; relative paths resolve in base_dir, then in the project's models.");
  m.def(
      "default_scenario",
      [](const py::dict& overrides) { return scenarios::config::DefaultScenario(Overrides(overrides)); },
      py::arg("overrides") = py::dict(),
      "The built-in default: the fixed-base iCub moves its left arm while its left hand is pushed.");
  m.def(
      "scenario_schema", [] { return robot::JsonSchema(scenarios::config::ScenarioSchema()); },
      "The scenario files' JSON Schema (as `icub_forcesim_run schema`).");
}

// Joint names -> robot joint indices; ValueError naming an unknown one.
std::vector<int> JointIndices(const Session& s, const std::vector<std::string>& names) {
  std::vector<int> joints;
  for (const std::string& name : names) {
    const int j = s.layout().FindJoint(name);
    if (j < 0) throw py::value_error("unknown joint '" + name + "'; joints are: " + JoinNames(s.layout().joint_names));
    joints.push_back(j);
  }
  return joints;
}

// {joint name: value} -> the joints' indices and their values (ValueError for an unknown name).
std::pair<std::vector<int>, Eigen::VectorXd> JointValues(const Session& s, const py::dict& values) {
  std::vector<std::string> names;
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  for (const auto& [key, value] : values) {
    v(static_cast<Eigen::Index>(names.size())) = value.cast<double>();
    names.push_back(py::str(key).cast<std::string>());
  }
  return {JointIndices(s, names), v};
}

void SetJointTorques(PySession& p, const py::dict& torques) {
  const auto [joints, values] = JointValues(p.session, torques);
  p.session.SetJointTorqueOverride(joints, values);
}

void SetJointAccelerations(PySession& p, const py::dict& accelerations) {
  const auto [joints, values] = JointValues(p.session, accelerations);
  p.session.SetJointAccelerationOverride(joints, values);
}

void AddPush(PySession& p, const std::string& link, const Eigen::Vector3d& force, const Eigen::Vector3d& point,
             const Eigen::Vector3d& torque, double duration, std::optional<double> start, bool sensed_by_skin,
             double ramp) {
  Session& s = p.session;
  sim::Push push;
  push.link = link;
  push.force_world = force;
  push.point_in_link = point;
  push.torque_world = torque;
  push.duration = duration;
  push.start_time = start.value_or(s.tick() * s.timestep());
  push.sensed_by_skin = sensed_by_skin;
  push.ramp_time = ramp;
  s.AddPush(push);
}

void BindSessionCommands(py::class_<PySession>& c) {
  c.def("set_joint_torques", &SetJointTorques, py::arg("torques"),
        "Joint torques [N m] from Python, {joint name: torque}, in place of those joints' laws from the next step "
        "on, held until changed; the scenario's laws keep the other joints. Raises ValueError for an unknown joint, a "
        "non-finite torque or a joint whose law commands joint accelerations.");
  c.def(
      "clear_joint_torques", [](PySession& p) { p.session.ClearJointTorqueOverride(); },
      "Gives the joints back to their laws.");
  c.def("set_joint_accelerations", &SetJointAccelerations, py::arg("accelerations"),
        "Joint accelerations [rad/s^2] from Python, {joint name: y}, the decoupled input of eq. 5.24 that the boards "
        "turn into duty (eq. 5.25), in place of those joints' laws (position, impedance, torque) from the next step "
        "on, held until changed. Raises ValueError for a joint whose law commands torques.");
  c.def(
      "clear_joint_accelerations", [](PySession& p) { p.session.ClearJointAccelerationOverride(); },
      "Gives the joints back to their laws.");
  c.def("push", &AddPush, py::arg("link"), py::arg("force"), py::arg("point") = Eigen::Vector3d::Zero(),
        py::arg("torque") = Eigen::Vector3d::Zero(), py::arg("duration") = 1.0, py::arg("start") = py::none(),
        py::arg("sensed_by_skin") = true, py::arg("ramp") = 0.0,
        "Pushes a link: force [N] and torque [N m] in the world frame at point [m] of the link frame, for duration "
        "[s] from start [s since reset()] (default: now). Kept by reset(). Raises SimulationError for an unknown link "
        "or a bad value.");
}

// n ticks, each followed by the recording's observers; a failure finishes the recording first
// (its files complete to the last tick), then propagates.
void Step(PySession& p, long n) {
  if (n < 0) throw py::value_error("step: expected n >= 0 ticks, got " + std::to_string(n));
  for (long k = 0; k < n && !p.session.finished(); ++k) {
    if (!p.recording) {
      p.session.Step();
      continue;
    }
    try {
      p.session.Step();
    } catch (const std::exception& e) {
      scenarios::observer::RunSummary summary;
      summary.stopped =
          std::string("stopped by an error at tick ") + std::to_string(p.session.tick()) + ": " + e.what();
      summary.failure = std::current_exception();
      auto recording = std::move(p.recording);
      recording->Finish(std::move(summary));  // rethrows the failure
    }
    p.recording->OnTick();
  }
}

// The recording's files finished; its summary table. A session not at its end says where it stopped.
std::string FinishRecording(PySession& p) {
  if (!p.recording) throw py::value_error("finish: this session records nothing (Session(..., record=folder))");
  scenarios::observer::RunSummary summary;
  if (!p.session.finished())
    summary.stopped = "stopped from Python at t = " + std::to_string(p.session.tick() * p.session.timestep()) + " s";
  auto recording = std::move(p.recording);
  return recording->Finish(std::move(summary)).table;
}

std::unique_ptr<PySession> MakeSession(const Scenario& scenario, const std::optional<std::string>& record, bool csv,
                                       bool plots, bool video) {
  auto p = std::make_unique<PySession>(scenario);
  if (record) {
    scenarios::app::RunOptions options;
    options.output_root = *record;
    options.csv = csv;
    options.plots = plots;
    options.video = video;
    p->recording = std::make_unique<scenarios::app::RunRecording>(p->session, options);
  }
  return p;
}

void BindSessionState(py::class_<PySession>& c) {
  c.def_property_readonly(
       "time", [](const PySession& p) { return p.session.tick() * p.session.timestep(); }, "[s] since reset()")
      .def_property_readonly(
          "tick", [](const PySession& p) { return p.session.tick(); }, "ticks stepped since reset()")
      .def_property_readonly(
          "num_ticks", [](const PySession& p) { return p.session.num_ticks(); }, "the scenario's duration in ticks")
      .def_property_readonly(
          "finished", [](const PySession& p) { return p.session.finished(); }, "the scenario's duration is reached")
      .def_property_readonly(
          "timestep", [](const PySession& p) { return p.session.timestep(); }, "[s]")
      .def_property_readonly(
          "has_estimator", [](const PySession& p) { return p.session.has_estimator(); },
          "the scenario runs the estimator")
      .def_property_readonly(
          "estimated_this_tick", [](const PySession& p) { return p.session.estimated_this_tick(); },
          "the estimator published in the last step")
      .def_property_readonly(
          "recording",
          [](const PySession& p) { return p.recording ? py::cast(p.recording->output_dir()) : py::none(); },
          "the folder the session records into, or None");
}

// For the benchmark (benchmarks/python_benchmark.py): a session stepped in C++ alone, timed there.
double CppTicksPerSecond(const Scenario& scenario, long ticks) {
  Session session(scenario);
  const auto start = std::chrono::steady_clock::now();
  for (long k = 0; k < ticks && !session.finished(); ++k) session.Step();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return session.tick() / seconds;
}

void BindSession(py::module_& m) {
  m.def("_cpp_ticks_per_second", &CppTicksPerSecond, py::arg("scenario"), py::arg("ticks"),
        py::call_guard<py::gil_scoped_release>(), "benchmark helper: a C++ session's ticks per second");
  py::class_<PySession> c(m, "Session",
                          "One run of a scenario stepped tick by tick (1 ms): the scenario's control laws, the "
                          "motors, the physics, the estimator at its period. With record=folder it writes what the "
                          "command line writes into folder/<scenario name>/ (finish() completes the files).");
  c.def(py::init(&MakeSession), py::arg("scenario"), py::arg("record") = py::none(), py::arg("csv") = true,
        py::arg("plots") = true, py::arg("video") = false)
      .def(
          "reset",
          [](PySession& p) {
            if (p.recording) throw py::value_error("reset: finish() the recording first");
            p.session.Reset();
          },
          "Back to t = 0 at the scenario's keyframe; pushes kept.")
      .def("step", &Step, py::arg("n") = 1, py::call_guard<py::gil_scoped_release>(),
           "Steps n ticks in C++ (the GIL released), stopping at the end of the scenario. Raises SimulationError on a "
           "divergence (a recording's files are then complete to the last tick).")
      .def("finish", &FinishRecording,
           "Completes a recording (files, plots, summary.txt, metrics.csv) and returns its summary table.");
  BindSessionState(c);
  BindFrames(c);
  BindSessionCommands(c);
}

}  // namespace

void BindModule(py::module_& m) {
  m.doc() =
      "icub_forcesim: the MuJoCo iCub's sensor streams, ground truth and EOG estimates as numpy arrays "
      "(python/README.md).";
  // a bad input file or value: the message names the file, the field and what was expected
  static py::exception<robot::InputError> input_error(m, "InputError", PyExc_ValueError);
  // the simulation diverged, or a run-time push was refused
  static py::exception<sim::SimError> simulation_error(m, "SimulationError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const robot::InputError& e) {
      input_error(e.what());
    } catch (const estimator::DescriptionError& e) {  // a URDF the estimator cannot read
      input_error(e.what());
    } catch (const sim::SimError& e) {
      simulation_error(e.what());
    }
  });
  BindScenario(m);
  BindSession(m);
  BindEstimator(m);
}

}  // namespace forcesim::python

PYBIND11_MODULE(_core, m) { forcesim::python::BindModule(m); }
