#include "scenarios/observers/grading/input_flags_observer.h"

#include <sstream>
#include <utility>

namespace forcesim::scenarios::grading {

InputFlagsObserver::InputFlagsObserver(const session::Session& session) {
  const estimator::EogModel& model = session.estimator_model();
  for (const auto& s : model.ft_sensors()) channels_.push_back({"ft." + s.name});
  for (const std::string& j : model.joint_names()) channels_.push_back({"encoder." + j});
  channels_.push_back({"imu"});
}

void InputFlagsObserver::Count(Channel& c, estimator::InputFlag flag, double t) {
  if (flag == estimator::InputFlag::kValid) return;
  ++(flag == estimator::InputFlag::kSaturated ? c.saturated
     : flag == estimator::InputFlag::kStale   ? c.stale
                                              : c.not_finite);
  if (c.first < 0) c.first = t;
  c.last = t;
}

void InputFlagsObserver::OnTick(const session::Session& session) {
  if (!session.estimated_this_tick()) return;
  const estimator::InputFlags& flags = session.estimator().data().input_flags;
  const double t = session.truth().time;
  size_t k = 0;
  for (estimator::InputFlag f : flags.ft) Count(channels_[k++], f, t);
  for (estimator::InputFlag f : flags.joints) Count(channels_[k++], f, t);
  Count(channels_[k], flags.imu, t);
  all_flagged_ += flags.all_flagged;
}

void InputFlagsObserver::Finish(const session::Session&, observer::RunSummary& summary) {
  std::ostringstream out;
  for (const Channel& c : channels_) {
    const long flagged = c.not_finite + c.saturated + c.stale;
    if (flagged == 0) continue;
    out << "input flags     " << c.name << ":";
    const char* separator = "";
    for (const auto& [count, reason] :
         {std::pair<long, const char*>{c.not_finite, "not finite"}, {c.saturated, "saturated"}, {c.stale, "stale"}}) {
      if (count == 0) continue;
      out << separator << " " << reason << " at " << count << " updates";
      separator = ",";
    }
    out << ", from t = " << c.first << " to " << c.last << " s\n";
    summary.metrics.emplace_back("estimator.input_flags." + c.name, static_cast<double>(flagged));
  }
  if (all_flagged_ > 0)
    out << "input flags     every estimate NaN at " << all_flagged_
        << " updates: the IMU, the kinematic source, was flagged\n";
  summary.header_lines += out.str();
}

}  // namespace forcesim::scenarios::grading
