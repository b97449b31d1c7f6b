// Real-time factor of the closed loop on the default scenario's scene and motion, through the
// same Session the runner uses (controllers -> actuation -> physics -> sensor and truth frames
// -> estimator), without rendering or file output. One iteration = one 1 ms tick; the counter
// sim_seconds is a rate: simulated seconds per wall second = real-time factor.
#include <benchmark/benchmark.h>

#include "scenarios/scenario.h"
#include "scenarios/session.h"

namespace {

using forcesim::scenarios::DefaultScenario;
using forcesim::scenarios::Session;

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

// Physics + sensor frame + truth frame + the joint PD; Arg: 0 ideal sensors, 1 realistic noise.
void BM_DefaultScenarioTick(benchmark::State& state) {
  auto scenario = DefaultScenario();
  scenario.estimator.enabled = false;
  if (state.range(0)) scenario.noise = forcesim::sim::SensorNoiseSettings::Realistic();
  Session session(scenario);
  StepToTheEnd(state, session);
  state.SetLabel(state.range(0) ? "realistic noise" : "ideal sensors");
}
BENCHMARK(BM_DefaultScenarioTick)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// The whole closed loop as the default run has it: the estimator too, at its 1 ms period.
void BM_DefaultScenarioClosedLoopWithEstimator(benchmark::State& state) {
  auto scenario = DefaultScenario();
  if (state.range(0)) scenario.noise = forcesim::sim::SensorNoiseSettings::Realistic();
  Session session(scenario);
  StepToTheEnd(state, session);
  state.SetLabel(state.range(0) ? "realistic noise" : "ideal sensors");
}
BENCHMARK(BM_DefaultScenarioClosedLoopWithEstimator)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
