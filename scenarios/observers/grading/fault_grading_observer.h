// Each of the scenario's sensor faults (sim/sensor_faults.h) graded against the truth, at the
// estimator's published updates from the grading start on:
//  - detection: the first update in the fault's window at which the input checks flag its channel
//    (estimator/input_checks.h), and the delay from the fault's start (truth); offsets, drifts,
//    bias walks and spikes inside the full scale are not detectable there and say so;
//  - the estimates it can affect: an F/T sensor's two sub-graphs (their joint torques and external
//    wrench), every one for an encoder or for the IMU as the kinematic source, none for a motor
//    encoder the estimator does not read; their error against the truth before the fault and
//    during it (rms over joints and updates, N m; external force magnitude, N, where one contact
//    is reported; before: while no fault is active), and at how many of its updates the channel was
//    flagged (its estimates NaN);
//  - recovery: the first update from the fault's end on with the channel no longer flagged and
//    the affected torques' error back under 3 x its rms before the fault;
//  - each control law's fallback: seconds of any of its joints among the affected ones holding
//    position from the fault's start to its recovery (or the end of the run).
// A table in the summary and metrics "faults.<k>.<quantity>" (k from 1, the scenario's order).
#pragma once

#include <string>
#include <vector>

#include "scenarios/observers/grading/grading_observer.h"
#include "scenarios/observers/run_observer.h"

namespace forcesim::scenarios::grading {

class FaultGradingObserver : public observer::RunObserver {
 public:
  // `grading` gives the truth of the external wrenches; it sees each tick before this observer.
  FaultGradingObserver(const session::Session& session, const GradingObserver& grading);
  void OnTick(const session::Session& session) override;
  void Finish(const session::Session& session, observer::RunSummary& summary) override;

  struct RmsSum {
    double sum_squares = 0;
    long count = 0;
    void Add(double e) { sum_squares += e * e, ++count; }
    double Rms() const;  // NaN without samples
  };
  struct FaultGrade {
    std::string channel, kind;
    double start = 0, end = 0;  // [s], the truth; end infinite for a fault lasting the run
    sim::SensorFaults::Target::Unit unit = sim::SensorFaults::Target::Unit::kForceTorque;
    int index = 0;                        // estimator F/T sensor or joint
    std::vector<int> joints;              // estimator joints whose torques it can affect
    std::vector<bool> affects_sim_joint;  // the same, per simulator joint
    std::vector<int> subgraphs;           // sub-graphs whose external wrench it can affect
    double detected = -1;                 // [s], the first flagged update in its window; -1: none
    const char* flag = "";                // the reason then
    long updates = 0, flagged = 0;        // during the fault
    RmsSum torque_before, torque_during, force_before, force_during;
    double recovered = -1;                 // [s]; -1: not (yet)
    std::vector<double> fallback_seconds;  // per controller entry of the scenario
  };
  const std::vector<FaultGrade>& grades() const { return grades_; }

 private:
  FaultGrade MakeGrade(const session::Session& session, const sim::SensorFaults& faults, size_t f) const;
  estimator::InputFlag FlagOf(const FaultGrade& g, const estimator::InputFlags& flags) const;
  double TorqueError(const session::Session& session, const FaultGrade& g, RmsSum* sum) const;
  void ForceError(const session::Session& session, const FaultGrade& g, RmsSum& sum) const;
  bool AnyFaultActive(double t) const;
  void GradeUpdate(const session::Session& session, FaultGrade& g, double t);
  void CountFallback(const session::Session& session, FaultGrade& g, double t);

  const GradingObserver& grading_;
  std::vector<FaultGrade> grades_;
  std::vector<std::vector<int>> controller_joints_;  // per controller entry, its joints (simulator order)
  std::vector<std::string> controller_laws_;
};

}  // namespace forcesim::scenarios::grading
