// Progress lines on long runs (2 s simulated or more): every 10 % of the ticks, the simulated
// time and the real-time factor so far.
#pragma once

#include <chrono>
#include <ostream>

#include "scenarios/observers/run_observer.h"

namespace forcesim::scenarios::recording {

class ProgressObserver : public observer::RunObserver {
 public:
  explicit ProgressObserver(std::ostream& out) : out_(out), start_(std::chrono::steady_clock::now()) {}
  void OnTick(const session::Session& session) override;
  void Finish(const session::Session&, observer::RunSummary&) override {}

 private:
  std::ostream& out_;
  std::chrono::steady_clock::time_point start_;
  double next_fraction_ = 0.1;
};

}  // namespace forcesim::scenarios::recording