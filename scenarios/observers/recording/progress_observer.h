// Progress lines on long runs (2 s simulated or more): every 10 % of the ticks, the simulated
// time and the real-time factor so far.
#pragma once

#include <chrono>
#include <ostream>

#include "scenarios/observers/run_observer.h"

namespace forcesim::scenarios {

class ProgressObserver : public RunObserver {
 public:
  explicit ProgressObserver(std::ostream& out) : out_(out), start_(std::chrono::steady_clock::now()) {}
  void OnTick(const Session& session) override;
  void Finish(const Session&, RunSummary&) override {}

 private:
  std::ostream& out_;
  std::chrono::steady_clock::time_point start_;
  double next_fraction_ = 0.1;
};

}  // namespace forcesim::scenarios
