// Statistics of a stream of 6-vectors (wrenches, wrench errors) in the layout the thesis' tables
// use: [force; torque], per component.
#pragma once

#include <Eigen/Core>

#include "estimator/spatial.h"

namespace forcesim::scenarios::observer {

// A wrench as one 6-vector [force; torque], the layout of the statistics below.
inline Eigen::Matrix<double, 6, 1> Stack(const spatial::Wrench& w) {
  return (Eigen::Matrix<double, 6, 1>() << w.force, w.torque).finished();
}

// Mean, standard deviation, RMS and largest magnitude per component of a 6-vector stream (Welford).
class SixAxisStatistics {
 public:
  void Add(const Eigen::Matrix<double, 6, 1>& x);
  long count() const { return n_; }
  Eigen::Matrix<double, 6, 1> mean() const { return mean_; }
  Eigen::Matrix<double, 6, 1> sigma() const;  // sample standard deviation; NaN below two samples
  Eigen::Matrix<double, 6, 1> rms() const;    // NaN without a sample
  Eigen::Matrix<double, 6, 1> max_abs() const { return max_abs_; }

 private:
  long n_ = 0;
  Eigen::Matrix<double, 6, 1> max_abs_ = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> mean_ = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> m2_ = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> sum_sq_ = Eigen::Matrix<double, 6, 1>::Zero();
};

}  // namespace forcesim::scenarios::observer