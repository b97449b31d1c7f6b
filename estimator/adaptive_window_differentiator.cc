#include "estimator/adaptive_window_differentiator.h"
#include "estimator/tick_clones.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace forcesim::estimator {
namespace {

constexpr int kMinWindow = 3;

// True when every sample of the window's newest m lies within +-threshold of the polynomial
// c0 + c1 i + c2 i^2, i being the sample's age in samples (the acceptance test of the paper).
// Branch-free, so that the compiler tests 2 or 4 samples per instruction (AVX2 clone).
// kQuadratic false: the straight line c0 + c1 i (c2 ignored), one multiply-add less per sample.
template <bool kQuadratic>
inline bool FitsWithin(const Eigen::VectorXd& window, int m, double c0, double c1, double c2, double threshold) {
  const double* z = window.data();
  // A 64-bit integer, as wide as a double: GCC does not vectorise a bool reduction, and an int
  // one costs a shuffle per vector to narrow the comparison's 64-bit lanes.
  std::int64_t outside = 0;
  for (int i = 0; i < m; ++i) {
    const double age = i;
    const double residual = z[i] - (kQuadratic ? c0 + (c1 + c2 * age) * age : c0 + c1 * age);
    outside |= std::abs(residual) > threshold ? 1 : 0;
  }
  return outside == 0;
}

// Running sums y_p = sum i^p z_i (p = 0..2) over a window of ages i = 0..m-1, so that each
// longer window's normal equations cost O(1) (the ages' sums are in the precomputed inverses).
struct DataSums {
  double y0 = 0, y1 = 0, y2 = 0;
  void Add(double i, double z) {
    y0 += z;
    y1 += i * z;
    y2 += i * i * z;
  }
};

}  // namespace

AdaptiveWindowDifferentiator::AdaptiveWindowDifferentiator(int num_channels, const AdaptiveWindowSettings& settings)
    : num_channels_(num_channels), settings_(settings) {
  if (num_channels < 1) {
    throw std::invalid_argument("AdaptiveWindowDifferentiator: num_channels must be >= 1, got " +
                                std::to_string(num_channels));
  }
  if (settings.max_window < kMinWindow) {
    throw std::invalid_argument("AdaptiveWindowDifferentiator: max_window must be >= 3 (the quadratic fit needs 3 "
                                "samples), got " +
                                std::to_string(settings.max_window));
  }
  if (!std::isfinite(settings.threshold) || settings.threshold <= 0) {
    throw std::invalid_argument("AdaptiveWindowDifferentiator: threshold must be finite and > 0, got " +
                                std::to_string(settings.threshold));
  }
  if (!std::isfinite(settings.sample_time) || settings.sample_time <= 0) {
    throw std::invalid_argument("AdaptiveWindowDifferentiator: sample_time must be finite and > 0 [s], got " +
                                std::to_string(settings.sample_time));
  }
  const int n = settings.max_window;
  history_ = Eigen::MatrixXd::Zero(2 * n, num_channels);
  window_ = Eigen::VectorXd::Zero(n);
  data_sums_ = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, n + 1);
  age_ = Eigen::VectorXd::LinSpaced(n, 0, n - 1);
  age_squared_ = age_.cwiseProduct(age_);
  // Normal matrix of the quadratic fit over ages i = 0..m-1: entry (r, c) = sum of i^(r + c), integers
  // that double holds exactly up to m of about 2000 (sum i^4 < 2^53).
  quadratic_inverse_.assign(n + 1, Eigen::Matrix3d::Zero());
  linear_inverse_.assign(n + 1, Eigen::Matrix2d::Zero());
  double s[5] = {0, 0, 0, 0, 0};
  for (int m = 1; m <= n; ++m) {
    const double i = m - 1;
    double power = 1;
    for (double& sum : s) {
      sum += power;
      power *= i;
    }
    if (m >= 2) linear_inverse_[m] = (Eigen::Matrix2d() << s[0], s[1], s[1], s[2]).finished().inverse();
    if (m < kMinWindow) continue;
    Eigen::Matrix3d normal;
    normal << s[0], s[1], s[2], s[1], s[2], s[3], s[2], s[3], s[4];
    quadratic_inverse_[m] = normal.inverse();
  }
  velocity_ = Eigen::VectorXd::Zero(num_channels);
  acceleration_ = Eigen::VectorXd::Zero(num_channels);
  velocity_window_ = Eigen::VectorXi::Zero(num_channels);
  acceleration_window_ = Eigen::VectorXi::Zero(num_channels);
}

void AdaptiveWindowDifferentiator::Reset() {
  history_.setZero();
  newest_row_ = 0;
  num_samples_ = 0;
  velocity_.setZero();
  acceleration_.setZero();
  velocity_window_.setZero();
  acceleration_window_.setZero();
  icub_windows_started_ = false;
}

void AdaptiveWindowDifferentiator::Update(const Eigen::Ref<const Eigen::VectorXd>& sample) {
  if (sample.size() != num_channels_) {
    throw std::invalid_argument("AdaptiveWindowDifferentiator::Update: sample size: expected " +
                                std::to_string(num_channels_) + ", got " + std::to_string(sample.size()));
  }
  if (!sample.allFinite()) {
    throw std::invalid_argument("AdaptiveWindowDifferentiator::Update: sample has a non-finite value");
  }
  // The ring runs toward lower rows and is mirrored N rows below, so that the newest N samples,
  // newest first, are always the N contiguous rows from newest_row_.
  const int n = settings_.max_window;
  newest_row_ = newest_row_ == 0 ? n - 1 : newest_row_ - 1;
  history_.row(newest_row_) = sample.transpose();
  history_.row(newest_row_ + n) = sample.transpose();
  if (num_samples_ < settings_.max_window) ++num_samples_;
  if (settings_.search == AdaptiveWindowSettings::Search::kIcub && num_samples_ == settings_.max_window) {
    if (!icub_windows_started_) {  // iCub's windows start at N when its buffer first fills
      velocity_window_.setConstant(settings_.max_window);
      acceleration_window_.setConstant(settings_.max_window);
      icub_windows_started_ = true;
    }
    for (int channel = 0; channel < num_channels_; ++channel) UpdateChannelIcub(channel);
  } else {
    for (int channel = 0; channel < num_channels_; ++channel) UpdateChannel(channel);
  }
}

void AdaptiveWindowDifferentiator::LoadWindow(int channel, int n) {
  const double* newest_first = history_.col(channel).data() + newest_row_;
  const double newest = newest_first[0];
  double* z = window_.data();
  for (int i = 0; i < n; ++i) z[i] = newest_first[i] - newest;
}

FORCESIM_TICK_CLONES void AdaptiveWindowDifferentiator::UpdateChannelIcub(int channel) {
  const int n = settings_.max_window;
  // Only the samples of the longest window tried (the last one plus one) are read: the search
  // moves the window by one sample at most.
  const bool linear = settings_.fits != AdaptiveWindowSettings::Fits::kAccelerationOnly;
  const bool quadratic = settings_.fits != AdaptiveWindowSettings::Fits::kVelocityOnly;
  const int longest = std::min(n, std::max(linear ? velocity_window_(channel) + 1 : 0,
                                           quadratic ? acceleration_window_(channel) + 1 : 0));
  LoadWindow(channel, longest);
  // The data's sums y_p = sum i^p z_i of the normal equations, for the lengths the search tries
  // (from the shortest first length on): the common head at once, then one sample at a time.
  const int shortest = std::min(linear ? std::max(velocity_window_(channel) - 1, 2) : n,
                                quadratic ? std::max(acceleration_window_(channel) - 1, kMinWindow) : n);
  const auto head = window_.head(shortest);
  // (y2 only for the quadratic fit: a velocity-only differentiator skips it.)
  double y0 = head.sum(), y1 = head.dot(age_.head(shortest));
  double y2 = quadratic ? head.dot(age_squared_.head(shortest)) : 0.0;
  for (int m = shortest;; ++m) {
    data_sums_(0, m) = y0;
    data_sums_(1, m) = y1;
    data_sums_(2, m) = y2;
    if (m == longest) break;
    const double z = window_(m);
    y0 += z;
    y1 += age_(m) * z;
    if (quadratic) y2 += age_squared_(m) * z;
  }
  if (linear) {
    int& w = velocity_window_(channel);
    const int first = std::max(w - 1, 2), last = std::min(w + 1, n);
    double c1 = 0;
    for (int m = first; m <= last; ++m) {
      const Eigen::Vector2d c = linear_inverse_[m] * Eigen::Vector2d(data_sums_(0, m), data_sums_(1, m));
      c1 = c(1);
      if (m > 2 && !FitsWithin<false>(window_, m, c(0), c(1), 0, settings_.threshold)) {
        w = m;
        break;
      }
    }
    velocity_(channel) = -c1 / settings_.sample_time;
  }
  if (quadratic) {
    int& w = acceleration_window_(channel);
    const int first = std::max(w - 1, kMinWindow), last = std::min(w + 1, n);
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int m = first; m <= last; ++m) {
      c = quadratic_inverse_[m] * Eigen::Vector3d(data_sums_(0, m), data_sums_(1, m), data_sums_(2, m));
      if (m > kMinWindow && !FitsWithin<true>(window_, m, c(0), c(1), c(2), settings_.threshold)) {
        w = m;
        break;
      }
    }
    acceleration_(channel) = 2 * c(2) / (settings_.sample_time * settings_.sample_time);
  }
}

FORCESIM_TICK_CLONES void AdaptiveWindowDifferentiator::UpdateChannel(int channel) {
  const int n = num_samples_;
  LoadWindow(channel, n);
  double velocity = 0;
  double acceleration = 0;
  int velocity_window = 0;
  int acceleration_window = 0;
  bool linear_growing = n >= 2 && settings_.fits != AdaptiveWindowSettings::Fits::kAccelerationOnly;
  bool quadratic_growing = n >= kMinWindow && settings_.fits != AdaptiveWindowSettings::Fits::kVelocityOnly;
  DataSums p;  // the window's running sums, one sample longer each m
  for (int m = 1; m <= n && (linear_growing || quadratic_growing); ++m) {
    p.Add(m - 1, window_(m - 1));
    // Linear fit z = c0 + c1 i; time runs against age (t = -i dt), so dz/dt = -c1 / dt. A window of
    // 2 samples is interpolated exactly and always accepted.
    if (linear_growing && m >= 2) {
      const Eigen::Vector2d c = linear_inverse_[m] * Eigen::Vector2d(p.y0, p.y1);
      if (m == 2 || FitsWithin<false>(window_, m, c(0), c(1), 0, settings_.threshold)) {
        velocity = -c(1) / settings_.sample_time;
        velocity_window = m;
      } else {
        linear_growing = false;
      }
    }
    // Quadratic fit z = c0 + c1 i + c2 i^2, so d2z/dt2 = 2 c2 / dt^2; 3 samples are always accepted.
    if (quadratic_growing && m >= kMinWindow) {
      const Eigen::Vector3d c = quadratic_inverse_[m] * Eigen::Vector3d(p.y0, p.y1, p.y2);
      if (m == kMinWindow || FitsWithin<true>(window_, m, c(0), c(1), c(2), settings_.threshold)) {
        acceleration = 2 * c(2) / (settings_.sample_time * settings_.sample_time);
        acceleration_window = m;
      } else {
        quadratic_growing = false;
      }
    }
  }
  velocity_(channel) = velocity;
  acceleration_(channel) = acceleration;
  velocity_window_(channel) = velocity_window;
  acceleration_window_(channel) = acceleration_window;
}

}  // namespace forcesim::estimator
