// Real-time factor of the closed loop on the default scenario's scene and motion, through the
// same Session the runner uses (controllers -> actuation -> physics -> sensor and truth frames
// -> estimator), without rendering or file output. One iteration = one 1 ms tick; the counter
// sim_seconds is a rate: simulated seconds per wall second = real-time factor.
#include <benchmark/benchmark.h>

#include "models/robot_config/data_files.h"
#include "scenarios/config/scenario.h"
#include "scenarios/session/session.h"

namespace {

using forcesim::scenarios::config::DefaultScenario;
using forcesim::scenarios::config::Scenario;
using forcesim::scenarios::session::Session;

void StepToTheEnd(benchmark::State& state, Session& session) {
  long ticks = 0;
  for (auto _ : state) {
    if (session.finished()) session.Reset();  // stay within the scripted motion
    session.Step();
    benchmark::DoNotOptimize(session.truth().joint_torque.data());
    ++ticks;
  }
  state.counters["sim_seconds"] = benchmark::Counter(ticks * session.timestep(), benchmark::Counter::kIsRate);
}

// Physics + sensor frame + truth frame + the joint PD, estimator off.
// Args: 0 ideal / 1 realistic sensors; 0 ideal joint torques / 1 motors and transmissions.
void BM_DefaultScenarioTick(benchmark::State& state) {
  auto scenario = DefaultScenario();
  scenario.estimator.enabled = false;
  if (state.range(0)) scenario.noise = forcesim::sim::SensorNoiseSettings::Realistic();
  scenario.actuation = state.range(1) ? Scenario::Actuation::kMotors : Scenario::Actuation::kIdealJointTorque;
  Session session(scenario);
  StepToTheEnd(state, session);
  state.SetLabel(std::string(state.range(0) ? "realistic noise" : "ideal sensors") +
                 (state.range(1) ? ", motors" : ", ideal joint torques"));
}
BENCHMARK(BM_DefaultScenarioTick)->Args({0, 0})->Args({1, 0})->Args({1, 1})->Unit(benchmark::kMicrosecond);

// The whole closed loop: realistic sensors, motors, the joint PD and the estimator at its period
// (Arg, ms: 1, or 10 as the real robot's observer).
void BM_ClosedLoopWithMotorsAndEstimator(benchmark::State& state) {
  auto scenario = DefaultScenario();
  scenario.noise = forcesim::sim::SensorNoiseSettings::Realistic();
  scenario.actuation = Scenario::Actuation::kMotors;
  scenario.estimator.period = 1e-3 * state.range(0);
  Session session(scenario);
  StepToTheEnd(state, session);
  state.SetLabel("estimator every " + std::to_string(state.range(0)) + " ms");
}
BENCHMARK(BM_ClosedLoopWithMotorsAndEstimator)->Arg(1)->Arg(10)->Unit(benchmark::kMicrosecond);

// The thesis' controllers closing the loop: scenarios/impedance_right_arm.yaml (thesis-era
// sensors, motors with friction, impedance on the right arm's four joints with gravity
// compensation every 10 ms, the position law with its integral on the other 28 joints) with the
// estimator every Arg ms (10 as the shipped scenario, 1 for the fastest feedback).
void BM_ImpedanceWithGravityCompensation(benchmark::State& state) {
  auto scenario = forcesim::scenarios::config::LoadScenarioFile(forcesim::robot::ShippedScenariosDirectory() +
                                                                "/impedance_right_arm.yaml");
  scenario.estimator.period = 1e-3 * state.range(0);
  Session session(scenario);
  StepToTheEnd(state, session);
  state.SetLabel("impedance + gravity compensation, estimator every " + std::to_string(state.range(0)) + " ms");
}
BENCHMARK(BM_ImpedanceWithGravityCompensation)->Arg(1)->Arg(10)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
