// The summary's overview of what the sensors and the truth saw: mean and largest force per F/T
// sensor, the ticks with contacts and the largest contact point force, the number of pushes.
#pragma once

#include <vector>

#include "scenarios/observers/run_observer.h"

namespace forcesim::scenarios::grading {

class SensorStatisticsObserver : public observer::RunObserver {
 public:
  explicit SensorStatisticsObserver(const session::Session& session) : ft_force_norm_(session.layout().ft.size()) {}
  void OnTick(const session::Session& session) override;
  void Finish(const session::Session& session, observer::RunSummary& summary) override;

 private:
  struct Running {
    double sum = 0, max_abs = 0;
    long n = 0;
    void Add(double x);
    double mean() const { return n ? sum / n : 0; }
  };
  std::vector<Running> ft_force_norm_;
  Running contact_force_;
  long contact_ticks_ = 0;
};

}  // namespace forcesim::scenarios::grading