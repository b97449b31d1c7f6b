// Offline estimates against a column of the log itself (the robot's own joint-torque estimates,
// say): per joint, the RMS of the difference, the correlation, the RMS once each series' mean is
// removed (an offset the two disagree on), and the lag that best aligns them.
#pragma once

#include <string>
#include <vector>

namespace forcesim::scenarios::offline {

struct ReferenceAgreement {
  std::string joint;
  long samples = 0;
  double rms = 0;          // of estimate - reference
  double correlation = 0;  // Pearson, at lag 0
  double rms_centred = 0;  // of the difference after removing each series' mean
  long best_lag = 0;       // samples: the estimate at k matches the reference at k + best_lag
  double best_correlation = 0;
};

class ReferenceComparison {
 public:
  explicit ReferenceComparison(std::vector<std::string> joints) : joints_(std::move(joints)), series_(joints_.size()) {}
  // One sample per joint, in the joints' order.
  void Add(const std::vector<double>& estimate, const std::vector<double>& reference);
  // The lags searched are -max_lag..max_lag samples.
  std::vector<ReferenceAgreement> Agreements(long max_lag) const;

 private:
  std::vector<std::string> joints_;
  std::vector<std::pair<std::vector<double>, std::vector<double>>> series_;  // estimate, reference
};

// Pearson correlation of a[k] with b[k + lag] over the overlap (0 when either is constant).
double LaggedCorrelation(const std::vector<double>& a, const std::vector<double>& b, long lag);

}  // namespace forcesim::scenarios::offline
