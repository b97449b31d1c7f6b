#include "scenarios/observers/grading/sensor_statistics_observer.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace forcesim::scenarios::grading {

void SensorStatisticsObserver::Running::Add(double x) {
  sum += x;
  max_abs = std::max(max_abs, std::abs(x));
  ++n;
}

void SensorStatisticsObserver::OnTick(const session::Session& session) {
  const sensors::SensorFrame& sensors = session.sensors();
  for (size_t i = 0; i < ft_force_norm_.size(); ++i) ft_force_norm_[i].Add(sensors.ft[i].force.norm());
  for (const sim::ContactTruth& c : session.truth().contacts) contact_force_.Add(c.force_on_link_world.norm());
  contact_ticks_ += !session.truth().contacts.empty();
}

void SensorStatisticsObserver::Finish(const session::Session& session, observer::RunSummary& summary) {
  const sim::RobotLayout& layout = session.layout();
  std::ostringstream out;
  out << std::fixed << "\n"
      << std::left << std::setw(18) << "F/T sensor" << std::right << std::setw(14) << "mean |F| [N]" << std::setw(14)
      << "max |F| [N]"
      << "\n";
  for (size_t i = 0; i < layout.ft.size(); ++i)
    out << std::left << std::setw(18) << layout.ft[i].name << std::right << std::setprecision(3) << std::setw(14)
        << ft_force_norm_[i].mean() << std::setw(14) << ft_force_norm_[i].max_abs << "\n";
  out << "\ncontacts        in " << contact_ticks_ << " of " << session.tick() << " ticks";
  if (contact_force_.n) out << ", max point force " << std::setprecision(2) << contact_force_.max_abs << " N";
  out << "\npushes          " << session.scenario().pushes.size();
  long after_the_end = 0;  // a run shortened with --duration keeps its scenario's later pushes
  for (const sim::Push& p : session.scenario().pushes) after_the_end += p.start_time >= session.scenario().duration;
  if (after_the_end > 0) out << " (" << after_the_end << " starting after the end of the run: not applied)";
  out << "\n";
  summary.sections += out.str();
}

}  // namespace forcesim::scenarios::grading