#include "estimator/adaptive_window_differentiator.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "estimator/tick_clones.h"

namespace forcesim::estimator {
namespace {

constexpr int kMinWindow = 3;
// kWidth doubles, and as many 64-bit integers, in one vector (GCC's vector extensions).
template <int kWidth>
struct LaneTypes {
  typedef double Lanes __attribute__((vector_size(kWidth * sizeof(double))));
  typedef std::int64_t Mask __attribute__((vector_size(kWidth * sizeof(double))));
};

// Out-parameters, not return values: a 32-byte vector returned by value changes the baseline ABI.
template <typename V>
inline void LoadLanes(const void* p, V& v) {
  std::memcpy(&v, p, sizeof v);
}
template <typename V>
inline void StoreLanes(void* p, const V& v) {
  std::memcpy(p, &v, sizeof v);
}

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
    throw std::invalid_argument(
        "AdaptiveWindowDifferentiator: max_window must be >= 3 (the quadratic fit needs 3 "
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
  padded_channels_ = (num_channels + kLanes - 1) / kLanes * kLanes;
  history_ = Eigen::MatrixXd::Zero(padded_channels_, 2 * n);
  window_ = Eigen::VectorXd::Zero(n);
  lane_window_.assign(static_cast<size_t>(n) * kLanes, 0.0);
  lane_sums_.assign(static_cast<size_t>(n + 1) * 3 * kLanes, 0.0);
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
  x86_64_v3_ = TickRunsX86_64V3() && !settings.two_lanes_only;
  velocity_ = Eigen::VectorXd::Zero(num_channels);
  acceleration_ = Eigen::VectorXd::Zero(num_channels);
  velocity_window_ = Eigen::VectorXi::Zero(num_channels);
  acceleration_window_ = Eigen::VectorXi::Zero(num_channels);
}

void AdaptiveWindowDifferentiator::Reset() {
  history_.setZero();
  newest_column_ = 0;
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
  // The ring runs toward lower columns and is mirrored N columns on, so that the newest N samples,
  // newest first, are always the N consecutive columns from newest_column_.
  const int n = settings_.max_window;
  newest_column_ = newest_column_ == 0 ? n - 1 : newest_column_ - 1;
  history_.col(newest_column_).head(num_channels_) = sample;
  history_.col(newest_column_ + n).head(num_channels_) = sample;
  if (num_samples_ < settings_.max_window) ++num_samples_;
  if (settings_.search == AdaptiveWindowSettings::Search::kIcub && num_samples_ == settings_.max_window) {
    if (!icub_windows_started_) {  // iCub's windows start at N when its buffer first fills
      velocity_window_.setConstant(settings_.max_window);
      acceleration_window_.setConstant(settings_.max_window);
      icub_windows_started_ = true;
    }
    if (x86_64_v3_)
      UpdateIcubX86_64V3();
    else
      UpdateIcubBaseline();
  } else {
    for (int channel = 0; channel < num_channels_; ++channel) UpdateChannel(channel);
  }
}

void AdaptiveWindowDifferentiator::LoadWindow(int channel, int n) {
  const double* newest_first = history_.data() + static_cast<size_t>(newest_column_) * padded_channels_ + channel;
  const double newest = newest_first[0];
  double* z = window_.data();
  for (int i = 0; i < n; ++i) z[i] = newest_first[static_cast<size_t>(i) * padded_channels_] - newest;
}

namespace {

// Search::kIcub's candidate windows in kWidth lanes: per lane the lengths w - 1, w, w + 1 (within
// the fit's minimum and N) as candidates k = 0..2, each fitted and tested against the samples.
template <int kWidth>
struct LaneCandidates {
  int first[kWidth], count[kWidth], candidates = 0;
  double c[3][3][kWidth];             // [candidate][coefficient][lane]; 0 where a lane has no such candidate
  std::int64_t tested[3][kWidth];     // the candidate's length; 0: never rejected (or no candidate)
  std::int64_t outside[3][kWidth]{};  // -1 where some sample lies outside the candidate's band
};

// The steps of UpdateLanesIcub, each always inlined into the clone that calls it (so compiled for
// its instruction set). Lane vectors live only inside a step: a 32-byte argument or result would
// change the baseline ABI, so steps pass arrays of doubles.

// The window relative to the newest sample, z_i (kWidth per row), and the data's sums
// y_p = sum i^p z_i for every length m <= longest (at (3 m + p) kWidth; DataSums' order and
// arithmetic, as the full search's).
template <int kWidth>
FORCESIM_TICK_STEP void LaneDataSums(const double* newest_first, size_t stride, int longest, bool quadratic, double* z,
                                     double* sums) {
  using Lanes = typename LaneTypes<kWidth>::Lanes;
  Lanes newest;
  LoadLanes(newest_first, newest);
  Lanes y0 = {}, y1 = {}, y2 = {};
  for (int i = 0; i < longest; ++i) {
    Lanes zi;
    LoadLanes(newest_first + static_cast<size_t>(i) * stride, zi);
    zi -= newest;
    StoreLanes(z + i * kWidth, zi);
    const double age = i;
    y0 += zi;
    y1 += age * zi;
    if (quadratic) y2 += age * age * zi;
    StoreLanes(sums + (3 * (i + 1) + 0) * kWidth, y0);
    StoreLanes(sums + (3 * (i + 1) + 1) * kWidth, y1);
    StoreLanes(sums + (3 * (i + 1) + 2) * kWidth, y2);
  }
}

// Every lane's candidates and their fits, fit(m, lane) giving a length's coefficients.
template <int kWidth, class Fit>
FORCESIM_TICK_STEP void FitCandidates(const int* window, int minimum, int max_window, const Fit& fit,
                                      LaneCandidates<kWidth>& cand) {
  for (int l = 0; l < kWidth; ++l) {
    cand.first[l] = std::max(window[l] - 1, minimum);
    cand.count[l] = std::min(window[l] + 1, max_window) - cand.first[l] + 1;
    cand.candidates = std::max(cand.candidates, cand.count[l]);
    for (int k = 0; k < 3; ++k) {
      const int m = cand.first[l] + k;
      const Eigen::Vector3d coefficients = k < cand.count[l] ? fit(m, l) : Eigen::Vector3d::Zero();
      for (int p = 0; p < 3; ++p) cand.c[k][p][l] = coefficients(p);
      cand.tested[k][l] = k < cand.count[l] && m > minimum ? m : 0;  // the interpolating window is always accepted
    }
  }
}

// Candidate k's residuals tested in all lanes at once (FitsWithin's, to the bit). Comparisons by
// sign bits, in arithmetic the baseline's SSE2 does in whole vectors (it has no 32-byte compare,
// and GCC would split one into scalar ones): a lane's sample lies outside when threshold - |r| < 0,
// and in the lane's window when age - length < 0 (the sign of a difference survives its rounding;
// equal values give +0, "not outside"). `out` collects the sign bits; the other bits mean nothing.
template <int kWidth, int kDegree>
FORCESIM_TICK_STEP void TestCandidate(const double* z, double threshold, int k, LaneCandidates<kWidth>& cand) {
  using Lanes = typename LaneTypes<kWidth>::Lanes;
  using LaneMask = typename LaneTypes<kWidth>::Mask;
  Lanes c0, c1, c2;
  LoadLanes(cand.c[k][0], c0);
  LoadLanes(cand.c[k][1], c1);
  LoadLanes(cand.c[k][2], c2);
  Lanes length;  // as doubles, exact
  for (int l = 0; l < kWidth; ++l) length[l] = static_cast<double>(cand.tested[k][l]);
  std::int64_t every = cand.tested[k][0], any = cand.tested[k][0];  // samples every lane tests, and some lane
  for (int l = 1; l < kWidth; ++l) every = std::min(every, cand.tested[k][l]), any = std::max(any, cand.tested[k][l]);
  LaneMask out = {};
  auto test_sample = [&](int i, bool some_lanes) __attribute__((always_inline)) {
    const double age = i;
    Lanes zi;
    LoadLanes(z + i * kWidth, zi);
    const Lanes residual = zi - (kDegree == 2 ? c0 + (c1 + c2 * age) * age : c0 + c1 * age);
    const Lanes magnitude = (Lanes)((LaneMask)residual & std::numeric_limits<std::int64_t>::max());  // |r|
    const LaneMask beyond = (LaneMask)(threshold - magnitude);
    out |= some_lanes ? beyond & (LaneMask)((Lanes{} + age) - length) : beyond;
  };
  int i = 0;
  for (; i < every; ++i) test_sample(i, false);
  for (; i < any; ++i) test_sample(i, true);  // the lanes whose candidate is longer
  const LaneMask outside = out < 0;           // -1 where the sign bit is set
  StoreLanes(cand.outside[k], outside);
}

// Per lane the first rejected candidate becomes the window, with its fit; with none rejected the
// window stays and the estimate is the longest's (iCub's AWPolyEstimator). estimate(lane, window,
// coefficient of degree kDegree) for the lanes 0 .. lanes - 1.
template <int kWidth, int kDegree, class Estimate>
FORCESIM_TICK_STEP void ChooseWindows(const LaneCandidates<kWidth>& cand, const int* window, int lanes,
                                      const Estimate& estimate) {
  for (int l = 0; l < lanes; ++l) {
    int chosen = cand.count[l] - 1;
    for (int k = 0; k < cand.count[l]; ++k)
      if (cand.outside[k][l]) {
        chosen = k;
        break;
      }
    const bool rejected = cand.outside[chosen][l] != 0;
    estimate(l, rejected ? cand.first[l] + chosen : window[l], cand.c[chosen][kDegree][l]);
  }
}

// One fit's search in kWidth lanes: the candidates, their tests, the windows chosen.
template <int kWidth, int kDegree, class Fit, class Estimate>
FORCESIM_TICK_STEP void SearchLanes(const int* window, int minimum, int max_window, const double* z, double threshold,
                                    int lanes, const Fit& fit, const Estimate& estimate) {
  LaneCandidates<kWidth> cand;
  FitCandidates<kWidth>(window, minimum, max_window, fit, cand);
  for (int k = 0; k < cand.candidates; ++k) TestCandidate<kWidth, kDegree>(z, threshold, k, cand);
  ChooseWindows<kWidth, kDegree>(cand, window, lanes, estimate);
}

}  // namespace

// Inlined into the two loops below, so that each compiles it for its own processor: a 32-byte
// vector on SSE2 alone would be split into 64-bit integer pieces. Its lambdas are always_inline
// too, so that they are compiled into each clone.
template <int kWidth>
FORCESIM_TICK_STEP void AdaptiveWindowDifferentiator::UpdateLanesIcub(int first_channel) {
  const int n = settings_.max_window;
  const bool linear = settings_.fits != AdaptiveWindowSettings::Fits::kAccelerationOnly;
  const bool quadratic = settings_.fits != AdaptiveWindowSettings::Fits::kVelocityOnly;
  const int lanes = std::min(kWidth, num_channels_ - first_channel);  // the lanes written back
  // Each lane's windows; a padding lane (past the last channel) has only zeros, which fit any
  // window: it takes the first lane's, so as to read no more samples, and is never written back.
  int velocity_window[kWidth], acceleration_window[kWidth];
  int longest = 0;  // the longest length any lane tries: the last window plus one
  for (int l = 0; l < kWidth; ++l) {
    const int channel = l < lanes ? first_channel + l : first_channel;
    velocity_window[l] = velocity_window_(channel);
    acceleration_window[l] = acceleration_window_(channel);
    if (linear) longest = std::max(longest, std::min(n, velocity_window[l] + 1));
    if (quadratic) longest = std::max(longest, std::min(n, acceleration_window[l] + 1));
  }
  const double* newest_first = history_.data() + static_cast<size_t>(newest_column_) * padded_channels_ + first_channel;
  double* z = lane_window_.data();
  const double* sums = lane_sums_.data();
  LaneDataSums<kWidth>(newest_first, padded_channels_, longest, quadratic, z, lane_sums_.data());
  auto sum = [&](int m, int p, int l) __attribute__((always_inline)) { return sums[(3 * m + p) * kWidth + l]; };
  if (linear) {
    SearchLanes<kWidth, 1>(
        velocity_window, 2, n, z, settings_.threshold, lanes,
        [&](int m, int l) __attribute__((always_inline)) {
          const Eigen::Vector2d c = linear_inverse_[m] * Eigen::Vector2d(sum(m, 0, l), sum(m, 1, l));
          return Eigen::Vector3d(c(0), c(1), 0);
        },
        [&](int l, int window, double slope) __attribute__((always_inline)) {
          velocity_window_(first_channel + l) = window;
          velocity_(first_channel + l) = -slope / settings_.sample_time;
        });
  }
  if (quadratic) {
    SearchLanes<kWidth, 2>(
        acceleration_window, kMinWindow, n, z, settings_.threshold, lanes,
        [&](int m, int l) __attribute__((always_inline)) {
          return Eigen::Vector3d(quadratic_inverse_[m] * Eigen::Vector3d(sum(m, 0, l), sum(m, 1, l), sum(m, 2, l)));
        },
        [&](int l, int window, double curvature) __attribute__((always_inline)) {
          acceleration_window_(first_channel + l) = window;
          acceleration_(first_channel + l) = 2 * curvature / (settings_.sample_time * settings_.sample_time);
        });
  }
}

FORCESIM_TICK_X86_64_V3 void AdaptiveWindowDifferentiator::UpdateIcubX86_64V3() {
  for (int first = 0; first < num_channels_; first += kLanes) UpdateLanesIcub<kLanes>(first);
}

void AdaptiveWindowDifferentiator::UpdateIcubBaseline() {
  for (int first = 0; first < num_channels_; first += 2) UpdateLanesIcub<2>(first);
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
