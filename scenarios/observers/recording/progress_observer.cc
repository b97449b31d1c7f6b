#include "scenarios/observers/recording/progress_observer.h"

#include <algorithm>
#include <cmath>
#include <iomanip>

namespace forcesim::scenarios::recording {

void ProgressObserver::OnTick(const session::Session& session) {
  if (session.scenario().duration < 2.0 || session.tick() < next_fraction_ * session.num_ticks()) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double t = session.simulator().time();
  out_ << "[" << std::setw(3) << static_cast<int>(std::round(100.0 * session.tick() / session.num_ticks()))
       << "%] t = " << std::fixed << std::setprecision(2) << t << " / " << session.scenario().duration << " s, "
       << std::setprecision(1) << t / std::max(elapsed, 1e-9) << "x real time so far" << std::endl;
  next_fraction_ += 0.1;
}

}  // namespace forcesim::scenarios::recording