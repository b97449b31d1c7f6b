#include "scenarios/offline/reference_comparison.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace forcesim::scenarios::offline {

void ReferenceComparison::Add(const std::vector<double>& estimate, const std::vector<double>& reference) {
  if (estimate.size() != joints_.size() || reference.size() != joints_.size())
    throw std::invalid_argument("ReferenceComparison::Add: one value per joint expected");
  for (size_t j = 0; j < joints_.size(); ++j) {
    series_[j].first.push_back(estimate[j]);
    series_[j].second.push_back(reference[j]);
  }
}

double LaggedCorrelation(const std::vector<double>& a, const std::vector<double>& b, long lag) {
  const long n = static_cast<long>(std::min(a.size(), b.size()));
  const long first = std::max(0L, -lag), last = std::min(n, n - lag);  // a[k], b[k + lag] both inside
  if (last - first < 2) return 0;
  double ma = 0, mb = 0;
  for (long k = first; k < last; ++k) ma += a[k], mb += b[k + lag];
  ma /= last - first;
  mb /= last - first;
  double sab = 0, saa = 0, sbb = 0;
  for (long k = first; k < last; ++k) {
    const double x = a[k] - ma, y = b[k + lag] - mb;
    sab += x * y, saa += x * x, sbb += y * y;
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0;
}

std::vector<ReferenceAgreement> ReferenceComparison::Agreements(long max_lag) const {
  std::vector<ReferenceAgreement> out;
  for (size_t j = 0; j < joints_.size(); ++j) {
    const auto& [est, ref] = series_[j];
    ReferenceAgreement r;
    r.joint = joints_[j];
    r.samples = static_cast<long>(est.size());
    if (r.samples == 0) {
      out.push_back(r);
      continue;
    }
    double me = 0, mr = 0, sum2 = 0;
    for (long k = 0; k < r.samples; ++k) me += est[k], mr += ref[k], sum2 += (est[k] - ref[k]) * (est[k] - ref[k]);
    me /= r.samples;
    mr /= r.samples;
    double centred2 = 0;
    for (long k = 0; k < r.samples; ++k) centred2 += std::pow((est[k] - me) - (ref[k] - mr), 2);
    r.rms = std::sqrt(sum2 / r.samples);
    r.rms_centred = std::sqrt(centred2 / r.samples);
    r.correlation = LaggedCorrelation(est, ref, 0);
    r.best_correlation = r.correlation;
    for (long lag = -max_lag; lag <= max_lag; ++lag) {
      const double c = LaggedCorrelation(est, ref, lag);
      if (c > r.best_correlation + 1e-12) r.best_correlation = c, r.best_lag = lag;
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace forcesim::scenarios::offline
