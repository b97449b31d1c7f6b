// The EOG estimator tick against two inverse-dynamics peers on the same iCub, same state:
// MuJoCo (mj_rne with accelerations, and mj_inverse) on the floating-base MJCF, and Orocos
// KDL's TreeIdSolver_RNE on the URDF, fixed at root_link (KDL has no floating base).
// Prints the time per call of each and the ratios estimator / peer of this run, last.
//
// One state for everything: seeded random joint positions and velocities, random motor
// torques, one push per sub-graph, one Simulator::Tick() for consistent sensor and truth
// frames at t. Only the solver calls are timed.
#include <benchmark/benchmark.h>
#include <unistd.h>  // isatty
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <kdl/jntarray.hpp>
#include <kdl/tree.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "estimator/eog_data.h"
#include "estimator/eog_model.h"
#include "estimator/kinematic_pass.h"
#include "estimator/robot_description.h"
#include "estimator/whole_body_estimator.h"
#include "estimator/wrench_pass.h"
#include "models/robot_config/data_files.h"
#include "sim/mujoco_eigen.h"
#include "sim/simulator.h"
#include "tests/support/icub.h"
#include "tests/support/random_state.h"

namespace {

using forcesim::estimator::EogData;
using forcesim::estimator::EogMeasurements;
using forcesim::estimator::EogModel;
using forcesim::estimator::EogOptions;
using forcesim::sim::Simulator;
using forcesim::spatial::Wrench;

const std::string kModels = forcesim::robot::ModelsDirectory();  // found beside the program (data_files.h)
const std::string kUrdf = kModels + "/icub_urdf/icub.urdf";
// One push per sub-graph: left arm, right arm, left leg, right leg, central.
const std::vector<std::string> kPushedLinks = {"l_forearm", "r_hand", "l_lower_leg", "r_upper_leg", "chest"};
constexpr int kNumJoints = 32;

[[noreturn]] void Fail(const std::string& what) {
  std::fprintf(stderr, "estimator_benchmark: %s\n", what.c_str());
  std::exit(1);
}

Eigen::Vector3d GravityInBody(const mjModel* m, const mjData* d, int body) {
  return forcesim::sim::BodyRotation(d, body).transpose() * Eigen::Map<const Eigen::Vector3d>(m->opt.gravity);
}

// The estimator options of the project iCub (models/icub/robot.yaml), kinematics from the IMU.
EogOptions Options() { return forcesim::test_support::IcubEstimatorOptions(); }

// Everything the benchmarks share, built once in main() before any timing.
struct Testbed {
  Simulator sim{kModels + "/icub_mjcf/icub_floating.xml"};
  EogModel model{forcesim::estimator::LoadRobotDescription(kUrdf), Options()};
  EogMeasurements measurements{model};
  EogData data{model};
  std::vector<int> sim_joint_of;  // estimator joint -> sim joint
  // The whole per-tick pipeline as on the robot: differentiated encoders and gyro, both passes,
  // torques, F/T prediction.
  forcesim::estimator::WholeBodyEstimator pipeline{
      model, forcesim::estimator::EstimatorSettings::ForSensors(200000, 0, false, 0.0055)};
  // The same with iCub's window search (+-1 sample per tick), the scenarios' default.
  forcesim::estimator::WholeBodyEstimator pipeline_icub{
      model, [] {
        auto s = forcesim::estimator::EstimatorSettings::ForSensors(200000, 0, false, 0.0055);
        s.SetWindowSearch(forcesim::estimator::AdaptiveWindowSettings::Search::kIcub);
        return s;
      }()};

  // MuJoCo: own mjData at the state of time t (qpos, qvel, qacc).
  forcesim::sim::MjDataPtr mj;
  std::vector<mjtNum> rne_result;

  // KDL: tree from the same URDF, fixed at root_link, gravity in root_link at t.
  KDL::Tree tree;
  std::unique_ptr<KDL::TreeIdSolver_RNE> kdl;
  KDL::JntArray q{kNumJoints}, qd{kNumJoints}, qdd{kNumJoints}, kdl_tau{kNumJoints};
  KDL::WrenchMap f_ext;
  std::vector<int> kdl_qnr_of;  // sim joint -> KDL q index
  Eigen::Vector3d gravity_in_root = Eigen::Vector3d::Zero();

  Testbed();

 private:
  void CheckTheModelsAgree();
  void SetRandomStateWithPushes();
  void FillEstimatorInput();
  void SetUpMujoco(const std::vector<mjtNum>& qpos_at_t, const std::vector<mjtNum>& qvel_at_t);
  void SetUpKdl();
};

// Joint name -> KDL q index, for the movable joints of `tree`.
std::map<std::string, int> KdlJointIndices(const KDL::Tree& tree) {
  std::map<std::string, int> index;
  for (const auto& [name, element] : tree.getSegments()) {
    const KDL::Segment& s = GetTreeElementSegment(element);
    if (s.getJoint().getType() != KDL::Joint::Fixed) index[s.getJoint().getName()] = GetTreeElementQNr(element);
  }
  return index;
}

Testbed::Testbed() {
  CheckTheModelsAgree();
  const mjModel* m = sim.model();
  const mjData* d = sim.data();
  SetRandomStateWithPushes();
  const std::vector<mjtNum> qpos_at_t(d->qpos, d->qpos + m->nq), qvel_at_t(d->qvel, d->qvel + m->nv);
  sim.Tick();  // the frames describe t; d now holds qpos, qvel of t + h and qacc of t
  if (sim.data()->ncon != 0) Fail("the random state has contacts");
  FillEstimatorInput();
  SetUpMujoco(qpos_at_t, qvel_at_t);
  SetUpKdl();
}

// The same robot in both models; the pushed links cover the five sub-graphs.
void Testbed::CheckTheModelsAgree() {
  const forcesim::sim::RobotLayout& layout = sim.layout();
  if (model.num_joints() != kNumJoints || layout.num_joints() != kNumJoints || model.subgraphs().size() != 5)
    Fail("expected 32 joints and 5 sub-graphs in both models");
  for (const auto& j : model.joint_names()) sim_joint_of.push_back(layout.FindJoint(j));
  std::vector<bool> covered(model.subgraphs().size(), false);
  for (const auto& name : kPushedLinks) {
    const int l = model.FindLink(name);
    if (l < 0 || layout.FindLink(name) < 0) Fail("unknown pushed link " + name);
    covered[model.nodes()[model.link_frames()[l].node].subgraph] = true;
  }
  if (std::count(covered.begin(), covered.end(), true) != 5) Fail("the pushed links do not cover the 5 sub-graphs");
}

// Random state without self-contact (as the exactness tests), one push per sub-graph.
void Testbed::SetRandomStateWithPushes() {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(-1, 1);
  forcesim::test_support::SetRandomState(sim, rng);
  forcesim::test_support::CommandRandomTorques(sim, rng);
  sim.ClearPushes();
  for (const auto& name : kPushedLinks) sim.AddPush(forcesim::test_support::RandomPush(name, rng, sim.time()));
}

// Estimator inputs, once (oracle dq, ddq from the truth).
void Testbed::FillEstimatorInput() {
  const forcesim::sim::RobotLayout& layout = sim.layout();
  std::vector<int> sim_ft_of, est_link_of;
  for (const auto& s : model.ft_sensors()) sim_ft_of.push_back(layout.FindForceTorqueSensor(s.name));
  for (const auto& l : layout.link_names) est_link_of.push_back(model.FindLink(l));
  const forcesim::sensors::SensorFrame& s = sim.sensors();
  const forcesim::sim::TruthFrame& t = sim.truth();
  for (int j = 0; j < kNumJoints; ++j) {
    measurements.q(j) = s.joint_positions(sim_joint_of[j]);
    measurements.dq(j) = t.dq(sim_joint_of[j]);
    measurements.ddq(j) = t.ddq(sim_joint_of[j]);
  }
  measurements.imu_angular_velocity = s.imu.angular_velocity;
  measurements.imu_angular_acceleration = s.imu.angular_acceleration;
  measurements.imu_linear_acceleration = s.imu.linear_acceleration;
  for (size_t i = 0; i < sim_ft_of.size(); ++i) measurements.ft[i] = s.ft[sim_ft_of[i]];
  measurements.contacts.clear();
  for (const auto& c : s.skin) measurements.contacts.push_back({est_link_of[c.link], c.centroid_in_link});
  if (measurements.contacts.size() != kPushedLinks.size()) Fail("the skin does not report the 5 pushes");
}

// MuJoCo state at t: a copy of the simulator's data with qpos, qvel of t (qacc is of t).
void Testbed::SetUpMujoco(const std::vector<mjtNum>& qpos_at_t, const std::vector<mjtNum>& qvel_at_t) {
  const mjModel* m = sim.model();
  mj.reset(mj_copyData(nullptr, m, sim.data()));
  std::copy(qpos_at_t.begin(), qpos_at_t.end(), mj->qpos);
  std::copy(qvel_at_t.begin(), qvel_at_t.end(), mj->qvel);
  mj_kinematics(m, mj.get());
  rne_result.assign(m->nv, 0);
}

// KDL tree from the same URDF through urdfdom and kdl_parser, at the state and pushes of t.
void Testbed::SetUpKdl() {
  const forcesim::sim::RobotLayout& layout = sim.layout();
  const mjModel* m = sim.model();
  const forcesim::sim::TruthFrame& t = sim.truth();
  const urdf::ModelInterfaceSharedPtr urdf_model = urdf::parseURDFFile(kUrdf);
  if (!urdf_model) Fail("urdfdom cannot parse " + kUrdf);
  if (!kdl_parser::treeFromUrdfModel(*urdf_model, tree)) Fail("kdl_parser cannot build a tree from " + kUrdf);
  if (static_cast<int>(tree.getNrOfJoints()) != kNumJoints)
    Fail("the KDL tree has " + std::to_string(tree.getNrOfJoints()) + " joints, expected 32");
  if (tree.getRootSegment()->first != "root_link") Fail("the KDL tree is not rooted at root_link");
  const std::map<std::string, int> qnr = KdlJointIndices(tree);
  for (int k = 0; k < kNumJoints; ++k) {
    const auto it = qnr.find(layout.joint_names[k]);
    if (it == qnr.end()) Fail("joint " + layout.joint_names[k] + " is not in the KDL tree");
    kdl_qnr_of.push_back(it->second);
  }
  for (int k = 0; k < kNumJoints; ++k) {
    q(kdl_qnr_of[k]) = t.q(k);
    qd(kdl_qnr_of[k]) = t.dq(k);
    qdd(kdl_qnr_of[k]) = t.ddq(k);
  }
  gravity_in_root = GravityInBody(m, mj.get(), layout.root_body);
  kdl = std::make_unique<KDL::TreeIdSolver_RNE>(
      tree, KDL::Vector(gravity_in_root.x(), gravity_in_root.y(), gravity_in_root.z()));
  // The pushes on their segments: segment frame = link frame, torque about its origin.
  for (const auto& name : kPushedLinks) {
    if (!tree.getSegments().count(name)) Fail("pushed link " + name + " is not a KDL segment");
    const int l = layout.FindLink(name), b = layout.link_body[l];
    const forcesim::sim::ExternalWrenchTruth& e = t.external[l];
    const Wrench w =
        forcesim::spatial::ExpressIn(forcesim::sim::BodyRotation(mj.get(), b),
                                     forcesim::spatial::ShiftWrench(e.wrench_at_point_in_world, e.point_world,
                                                                    forcesim::sim::BodyPosition(mj.get(), b)));
    f_ext[name] = KDL::Wrench(KDL::Vector(w.force.x(), w.force.y(), w.force.z()),
                              KDL::Vector(w.torque.x(), w.torque.y(), w.torque.z()));
  }
}

Testbed* bed = nullptr;

// Guard 1: the timed estimator input is consistent (its torques equal the simulator's truth).
void CheckEstimator() {
  forcesim::estimator::ComputeKinematics(bed->model, bed->measurements, bed->data);
  forcesim::estimator::ComputeWrenches(bed->model, bed->measurements, bed->data);
  double worst = 0;
  for (int j = 0; j < kNumJoints; ++j)
    worst = std::max(worst, std::abs(bed->data.joint_torques(j) - bed->sim.truth().joint_torque(bed->sim_joint_of[j])));
  std::printf("check estimator_vs_truth_max_abs_diff %.3e\n", worst);
  if (!(worst < 1e-8)) Fail("the estimator's torques differ from the simulator's truth: the setup is wrong");
}

// Guard 2: KDL solves the same model as MuJoCo. Fixed-base MJCF, same joint state, gravity in
// root_link, no external wrench. mj_rne leaves out armature (it lives in qM only) and damping,
// and kdl_parser sets no joint inertia, so both are plain rigid-body RNE.
void CheckKdlAgainstMujoco() {
  Simulator fixed(kModels + "/icub_mjcf/icub.xml");
  const mjModel* m = fixed.model();
  mjData* d = fixed.mutable_data();
  const forcesim::sim::RobotLayout& layout = fixed.layout();
  if (layout.floating_base || layout.num_joints() != kNumJoints) Fail("icub.xml is not the 32-joint fixed base");
  const forcesim::sim::TruthFrame& t = bed->sim.truth();
  std::vector<int> sim_of_fixed;  // fixed-model joint -> floating-model joint
  for (int k = 0; k < kNumJoints; ++k) {
    const int j = bed->sim.layout().FindJoint(layout.joint_names[k]);
    if (j < 0) Fail("joint " + layout.joint_names[k] + " of icub.xml is not in icub_floating.xml");
    sim_of_fixed.push_back(j);
    d->qpos[layout.joint_qpos_adr[k]] = t.q(j);
    d->qvel[layout.joint_dof_adr[k]] = t.dq(j);
    d->qacc[layout.joint_dof_adr[k]] = t.ddq(j);
  }
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_comVel(m, d);
  std::vector<mjtNum> rne(m->nv);
  mj_rne(m, d, 1, rne.data());

  const Eigen::Vector3d g = GravityInBody(m, d, layout.root_body);
  KDL::TreeIdSolver_RNE solver(bed->tree, KDL::Vector(g.x(), g.y(), g.z()));
  KDL::JntArray tau(kNumJoints);
  if (solver.CartToJnt(bed->q, bed->qd, bed->qdd, KDL::WrenchMap(), tau) != 0) Fail("KDL CartToJnt failed");
  double worst = 0;
  for (int k = 0; k < kNumJoints; ++k)
    worst = std::max(worst, std::abs(tau(bed->kdl_qnr_of[sim_of_fixed[k]]) - rne[layout.joint_dof_adr[k]]));
  std::printf("check kdl_vs_mujoco_rne_max_abs_diff %.3e\n", worst);
  if (!(worst < 1e-8)) Fail("KDL's fixed-base torques differ from MuJoCo's mj_rne: the KDL tree is not the same model");
}

void BM_EstimatorTick(benchmark::State& state) {
  for (auto _ : state) {
    forcesim::estimator::ComputeKinematics(bed->model, bed->measurements, bed->data);
    forcesim::estimator::ComputeWrenches(bed->model, bed->measurements, bed->data);
    benchmark::DoNotOptimize(bed->data.joint_torques.data());
    benchmark::ClobberMemory();
  }
}

// Every channel sampled at this update's instant: the staleness checks run and pass.
void StampFresh(forcesim::estimator::EogMeasurements& in) {
  in.time = 1.0;
  std::fill(in.ft_sampled_at.begin(), in.ft_sampled_at.end(), in.time);
  in.imu_sampled_at = in.time;
  in.q_sampled_at.setConstant(in.time);
}

// The full tick: WholeBodyEstimator::Update() on the same streams (q, IMU, F/T, skin). With the
// same q every iteration the adaptive windows stay at their longest: the costliest case.
// Arg 0: the full window search; 1: iCub's.
void BM_EstimatorFullUpdate(benchmark::State& state) {
  forcesim::estimator::WholeBodyEstimator& pipeline = state.range(0) ? bed->pipeline_icub : bed->pipeline;
  auto& input = pipeline.input();
  input.q = bed->measurements.q;
  input.imu_angular_velocity = bed->measurements.imu_angular_velocity;
  input.imu_linear_acceleration = bed->measurements.imu_linear_acceleration;
  input.ft = bed->measurements.ft;
  input.contacts = bed->measurements.contacts;
  StampFresh(input);
  for (auto _ : state) {
    pipeline.Update();
    benchmark::DoNotOptimize(pipeline.data().joint_torques.data());
    benchmark::ClobberMemory();
  }
}

// The input checks alone (estimator/input_checks.h) on the same valid streams, saturation and
// staleness checked on every channel: what they add to each update.
void BM_InputChecks(benchmark::State& state) {
  Wrench full_scale;
  full_scale.force << 1500, 1500, 2000;
  full_scale.torque << 35, 35, 25;
  forcesim::estimator::InputChecker checker(bed->model, std::vector<Wrench>(bed->model.ft_sensors().size(), full_scale),
                                            0.01);
  forcesim::estimator::InputFlags flags = bed->data.input_flags;  // sized once
  forcesim::estimator::EogMeasurements in = bed->measurements;
  StampFresh(in);
  for (auto _ : state) {
    checker.Check(in, true, flags);
    benchmark::DoNotOptimize(flags.ft.data());
    benchmark::ClobberMemory();
  }
}

// mj_rne reads cdof_dot and cvel, which mj_comVel computes; without it the RNE would use stale values.
void BM_MujocoRne(benchmark::State& state) {
  const mjModel* m = bed->sim.model();
  mjData* d = bed->mj.get();
  for (auto _ : state) {
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_comVel(m, d);
    mj_rne(m, d, 1, bed->rne_result.data());
    benchmark::DoNotOptimize(bed->rne_result.data());
    benchmark::ClobberMemory();
  }
}

void BM_MujocoInverse(benchmark::State& state) {
  const mjModel* m = bed->sim.model();
  mjData* d = bed->mj.get();
  for (auto _ : state) {
    mj_inverse(m, d);
    benchmark::DoNotOptimize(d->qfrc_inverse);
    benchmark::ClobberMemory();
  }
}

void BM_KdlTreeRne(benchmark::State& state) {
  for (auto _ : state) {
    if (bed->kdl->CartToJnt(bed->q, bed->qd, bed->qdd, bed->f_ext, bed->kdl_tau) != 0) {
      state.SkipWithError("KDL CartToJnt failed");
      break;
    }
    benchmark::DoNotOptimize(bed->kdl_tau.data.data());
    benchmark::ClobberMemory();
  }
}

// The console table (coloured on a terminal only), plus the real time per iteration [s] of each benchmark.
class RecordingReporter : public benchmark::ConsoleReporter {
 public:
  RecordingReporter() : ConsoleReporter(isatty(fileno(stdout)) ? OO_Defaults : OO_Tabular) {}
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.error_occurred || run.iterations == 0) continue;
      const std::string name = run.run_name.function_name + (run.run_name.args.empty() ? "" : "/" + run.run_name.args);
      const double seconds = run.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(run.time_unit);
      // With --benchmark_repetitions, the median; otherwise the single run.
      if (run.run_type == Run::RT_Aggregate) {
        if (run.aggregate_name == "median") median_[name] = seconds;
      } else {
        single_[name] = seconds;
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
  // Seconds per iteration, or NaN when the benchmark did not run.
  double Seconds(const std::string& name) const {
    if (const auto it = median_.find(name); it != median_.end()) return it->second;
    if (const auto it = single_.find(name); it != single_.end()) return it->second;
    return std::nan("");
  }

 private:
  std::map<std::string, double> single_, median_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  Testbed testbed;
  bed = &testbed;
  CheckEstimator();
  CheckKdlAgainstMujoco();
  std::fflush(stdout);

  benchmark::RegisterBenchmark("BM_EstimatorTick", BM_EstimatorTick)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("BM_EstimatorFullUpdate", BM_EstimatorFullUpdate)->Arg(0)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("BM_EstimatorFullUpdate", BM_EstimatorFullUpdate)->Arg(1)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("BM_InputChecks", BM_InputChecks)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("BM_MujocoRne", BM_MujocoRne)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("BM_MujocoInverse", BM_MujocoInverse)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("BM_KdlTreeRne", BM_KdlTreeRne)->Unit(benchmark::kMicrosecond);
  RecordingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();

  const double estimator = reporter.Seconds("BM_EstimatorTick");
  const std::pair<const char*, const char*> peers[] = {
      {"mujoco_rne", "BM_MujocoRne"}, {"mujoco_inverse", "BM_MujocoInverse"}, {"kdl", "BM_KdlTreeRne"}};
  std::printf("time estimator %.3f us\n", 1e6 * estimator);
  std::printf(
      "time estimator_full_update %.3f us (differentiators with the full window search + passes + torques + F/T "
      "prediction)\n",
      1e6 * reporter.Seconds("BM_EstimatorFullUpdate/0"));
  std::printf("time estimator_full_update_icub_search %.3f us (the same with iCub's window search)\n",
              1e6 * reporter.Seconds("BM_EstimatorFullUpdate/1"));
  for (const auto& [label, name] : peers) std::printf("time %s %.3f us\n", label, 1e6 * reporter.Seconds(name));
  for (const auto& [label, name] : peers) std::printf("ratio %s %.4f\n", label, estimator / reporter.Seconds(name));
  // The input checks against the whole update they are part of (issue 27's target: <= 0.05).
  std::printf("time input_checks %.3f us\n", 1e6 * reporter.Seconds("BM_InputChecks"));
  std::printf("ratio input_checks_over_full_update %.4f\n",
              reporter.Seconds("BM_InputChecks") / reporter.Seconds("BM_EstimatorFullUpdate/1"));
  // The whole per-tick pipeline against the passes alone (issue 11's target: <= 3).
  std::printf("ratio full_update_icub_search_over_passes %.3f\n",
              reporter.Seconds("BM_EstimatorFullUpdate/1") / estimator);
  return 0;
}
