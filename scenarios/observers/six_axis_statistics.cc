#include "scenarios/observers/six_axis_statistics.h"

#include <limits>

namespace forcesim::scenarios::observer {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;

}  // namespace

void SixAxisStatistics::Add(const Vector6d& x) {
  ++n_;
  const Vector6d delta = x - mean_;
  mean_ += delta / static_cast<double>(n_);
  m2_ += delta.cwiseProduct(x - mean_);
  sum_sq_ += x.cwiseProduct(x);
  max_abs_ = max_abs_.cwiseMax(x.cwiseAbs());
}

Vector6d SixAxisStatistics::sigma() const {
  // the sample standard deviation of fewer than two samples is not defined: NaN, not a perfect 0
  return n_ > 1 ? Vector6d((m2_ / static_cast<double>(n_ - 1)).cwiseSqrt())
                : Vector6d::Constant(std::numeric_limits<double>::quiet_NaN());
}

Vector6d SixAxisStatistics::rms() const {
  return n_ > 0 ? Vector6d((sum_sq_ / static_cast<double>(n_)).cwiseSqrt())
                : Vector6d::Constant(std::numeric_limits<double>::quiet_NaN());
}

}  // namespace forcesim::scenarios::observer