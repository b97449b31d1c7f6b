// Today's robots against the thesis iCub, in one run: the closed loop's real-time factor (each
// robot's push scenario: thesis-era sensors, joint PD, the estimator every 1 ms, no rendering or
// files; ideal joint torques, and the motors where the robot has them) and the estimator tick (Algorithms 4.1 and 4.2
// with the torques) against MuJoCo's inverse dynamics (mj_kinematics + mj_comPos + mj_comVel + mj_rne) on the same
// model and state. Prints `rtf <robot> <x>` and `ratio <robot> <estimator / mj_rne>` last.
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "estimator/eog_data.h"
#include "estimator/eog_model.h"
#include "estimator/kinematic_pass.h"
#include "estimator/wrench_pass.h"
#include "models/robot_config/data_files.h"
#include "models/robot_config/robot_config.h"
#include "scenarios/config/scenario.h"
#include "scenarios/session/estimator_bridge.h"
#include "scenarios/session/session.h"
#include "tests/support/random_state.h"

namespace {

namespace est = forcesim::estimator;
using forcesim::scenarios::session::Session;

struct Robot {
  const char* name;      // models/<name>/robot.yaml, models/<name>_mjcf/<name>_floating.xml
  const char* scenario;  // scenarios/<scenario>.yaml
};
const Robot kRobots[] = {
    {"icub", "stand_push"}, {"icub_genova02", "icub_genova02_push"}, {"ergocub_sn001", "ergocub_sn001_push"}};

void BM_ClosedLoop(benchmark::State& state) {
  const Robot& robot = kRobots[state.range(0)];
  auto scenario = forcesim::scenarios::config::LoadScenarioFile(forcesim::robot::ShippedScenariosDirectory() + "/" +
                                                                robot.scenario + ".yaml");
  scenario.estimator.period = 1e-3;
  scenario.estimator.enabled = state.range(1) != 0;
  if (state.range(2) == 0) scenario.actuation = forcesim::scenarios::config::Scenario::Actuation::kIdealJointTorque;
  Session session(scenario);
  long ticks = 0;
  for (auto _ : state) {
    if (session.finished()) session.Reset();
    session.Step();
    benchmark::DoNotOptimize(session.truth().joint_torque.data());
    ++ticks;
  }
  state.counters["sim_seconds"] = benchmark::Counter(ticks * session.timestep(), benchmark::Counter::kIsRate);
  state.SetLabel(std::string(robot.name) + (state.range(1) ? "" : ", estimator off") +
                 (state.range(2) ? ", motors" : ", ideal joint torques"));
}

// One robot's estimator and MuJoCo on the same random floating-base state (contacts off; the
// joints' random torques and one push per sub-graph give every term work).
struct Testbed {
  explicit Testbed(const Robot& r)
      : config(forcesim::robot::LoadRobotConfig(forcesim::robot::ModelsDirectory() + "/" + r.name + "/robot.yaml")),
        sim(forcesim::robot::ModelsDirectory() + "/" + r.name + "_mjcf/" + r.name + "_floating.xml"),
        model(est::LoadRobotDescription(config.estimator_urdf), forcesim::robot::EstimatorOptions(config, false)),
        maps(model, sim.layout()),
        measurements(model),
        data(model) {
    sim.mutable_model()->opt.disableflags |= mjDSBL_CONTACT;
    std::mt19937_64 rng(7);
    forcesim::test_support::SetRandomState(sim, rng);
    forcesim::test_support::CommandRandomTorques(sim, rng);
    sim.Tick();
    forcesim::scenarios::session::CopySensorFrame(sim.sensors(), maps, measurements);
    forcesim::scenarios::session::CopyExactDerivatives(sim.truth(), maps, measurements);
    mj.reset(mj_makeData(sim.model()));
    mj_copyData(mj.get(), sim.model(), sim.data());
    rne.resize(sim.model()->nv);
  }
  forcesim::robot::RobotConfig config;
  forcesim::sim::Simulator sim;
  est::EogModel model;
  forcesim::scenarios::session::SimEstimatorMap maps;
  est::EogMeasurements measurements;
  est::EogData data;
  forcesim::sim::MjDataPtr mj;
  std::vector<mjtNum> rne;
};
std::vector<std::unique_ptr<Testbed>> beds;

void BM_EstimatorTick(benchmark::State& state) {
  Testbed& bed = *beds[state.range(0)];
  for (auto _ : state) {
    est::ComputeKinematics(bed.model, bed.measurements, bed.data);
    est::ComputeWrenches(bed.model, bed.measurements, bed.data);
    benchmark::DoNotOptimize(bed.data.joint_torques.data());
    benchmark::ClobberMemory();
  }
  state.SetLabel(kRobots[state.range(0)].name);
}

void BM_MujocoRne(benchmark::State& state) {
  Testbed& bed = *beds[state.range(0)];
  const mjModel* m = bed.sim.model();
  for (auto _ : state) {
    mj_kinematics(m, bed.mj.get());
    mj_comPos(m, bed.mj.get());
    mj_comVel(m, bed.mj.get());
    mj_rne(m, bed.mj.get(), 1, bed.rne.data());
    benchmark::DoNotOptimize(bed.rne.data());
    benchmark::ClobberMemory();
  }
  state.SetLabel(kRobots[state.range(0)].name);
}

// Seconds per iteration by benchmark name (the median with repetitions).
class RecordingReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.error_occurred || run.iterations == 0) continue;
      const std::string name = run.run_name.function_name + "/" + run.run_name.args;
      if (run.run_type == Run::RT_Aggregate && run.aggregate_name != "median") continue;
      seconds_[name] = run.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(run.time_unit);
    }
    ConsoleReporter::ReportRuns(runs);
  }
  double Seconds(const std::string& name) const {
    const auto it = seconds_.find(name);
    return it == seconds_.end() ? std::nan("") : it->second;
  }

 private:
  std::map<std::string, double> seconds_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  for (const Robot& r : kRobots) beds.push_back(std::make_unique<Testbed>(r));
  for (int r = 0; r < 3; ++r) {
    // (robot, estimator on, motors): ideal joint torques with and without the estimator; the motors
    // where the robot configuration has them
    auto* loop = benchmark::RegisterBenchmark("BM_ClosedLoop", BM_ClosedLoop)->Args({r, 1, 0})->Args({r, 0, 0});
    if (beds[r]->config.has_motors()) loop->Args({r, 1, 1});
    loop->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark("BM_EstimatorTick", BM_EstimatorTick)->Arg(r)->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark("BM_MujocoRne", BM_MujocoRne)->Arg(r)->Unit(benchmark::kMicrosecond);
  }
  RecordingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  for (int r = 0; r < 3; ++r) {
    const std::string arg = "/" + std::to_string(r), loop = "BM_ClosedLoop" + arg + "/1/0";
    std::printf("rtf %s %.1f (ideal joint torques, estimator every 1 ms: %.1f us per 1 ms tick; %.1f us without it)\n",
                kRobots[r].name, 1e-3 / reporter.Seconds(loop), 1e6 * reporter.Seconds(loop),
                1e6 * reporter.Seconds("BM_ClosedLoop" + arg + "/0/0"));
    if (beds[r]->config.has_motors())
      std::printf("rtf_motors %s %.1f (motors and transmissions in the loop, estimator every 1 ms)\n", kRobots[r].name,
                  1e-3 / reporter.Seconds("BM_ClosedLoop" + arg + "/1/1"));
    std::printf("ratio %s %.3f (estimator %.2f us / mj_rne %.2f us)\n", kRobots[r].name,
                reporter.Seconds("BM_EstimatorTick" + arg) / reporter.Seconds("BM_MujocoRne" + arg),
                1e6 * reporter.Seconds("BM_EstimatorTick" + arg), 1e6 * reporter.Seconds("BM_MujocoRne" + arg));
  }
  return 0;
}
