// The adaptive-window differentiator on known signals: exact on ramps and parabolas, quiet and
// boundedly late on quantised noisy sines, quick to shrink its window at a kink, channels
// independent, bad arguments rejected.
#include "estimator/adaptive_window_differentiator.h"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace forcesim::estimator {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDt = 1e-3;                           // 1 kHz [s]
constexpr double kQuantum = 2 * kPi / 4096;            // 4096 ticks/rev [rad]
constexpr double kSigma = 2e-4;                        // additive encoder noise [rad]
constexpr double kNoiseBound = kQuantum + 3 * kSigma;  // the threshold D [rad]
constexpr double kAmplitude = 0.5;                     // [rad]
constexpr uint64_t kSeed = 20240607;

AdaptiveWindowSettings Settings(int max_window, double threshold) {
  AdaptiveWindowSettings s;
  s.max_window = max_window;
  s.threshold = threshold;
  s.sample_time = kDt;
  return s;
}

Eigen::VectorXd One(double x) { return Eigen::VectorXd::Constant(1, x); }

// A sampled estimate and the analytic derivative it estimates.
struct Trace {
  std::vector<double> time;
  std::vector<double> estimate;
  std::function<double(double)> truth;

  // RMS of estimate(t) - truth(t - shift).
  double RmsError(double shift) const {
    double sum = 0;
    for (size_t k = 0; k < time.size(); ++k) {
      const double e = estimate[k] - truth(time[k] - shift);
      sum += e * e;
    }
    return std::sqrt(sum / time.size());
  }
  // The delay in 0..30 ms (0.1 ms steps) that minimises the RMS error.
  double Lag() const {
    double best_shift = 0;
    double best_rms = std::numeric_limits<double>::infinity();
    for (int step = 0; step <= 300; ++step) {
      const double rms = RmsError(step * 1e-4);
      if (rms < best_rms) {
        best_rms = rms;
        best_shift = step * 1e-4;
      }
    }
    return best_shift;
  }
};

struct SineFigures {
  Trace velocity, backward_difference, acceleration, second_difference;
  double mean_velocity_window = 0;
  int min_velocity_window = 0;
  double mean_acceleration_window = 0;
};

// 0.5 sin(2 pi f t) plus Gaussian noise, rounded to the encoder quantum, 3 s at 1 kHz. As in iCub's
// wholeBodyDynamics, the velocity comes from a 16-sample linear estimator and the acceleration
// from a 25-sample quadratic one (AWLinEstimator(16, D), AWQuadEstimator(25, D)). The first 100 ms
// are left out of the statistics.
SineFigures RunSine(double frequency) {
  constexpr int kSamples = 3000;
  constexpr int kSkip = 100;
  const double w = 2 * kPi * frequency;
  AdaptiveWindowDifferentiator velocity_estimator(1, Settings(16, kNoiseBound));
  AdaptiveWindowDifferentiator acceleration_estimator(1, Settings(25, kNoiseBound));
  std::mt19937_64 rng(kSeed);
  std::normal_distribution<double> noise(0, kSigma);
  SineFigures f;
  f.velocity.truth = f.backward_difference.truth = [=](double t) { return kAmplitude * w * std::cos(w * t); };
  f.acceleration.truth = f.second_difference.truth = [=](double t) { return -kAmplitude * w * w * std::sin(w * t); };
  f.min_velocity_window = 16;
  double previous = 0, before_previous = 0;
  for (int k = 0; k < kSamples; ++k) {
    const double t = k * kDt;
    const double y = kQuantum * std::round((kAmplitude * std::sin(w * t) + noise(rng)) / kQuantum);
    velocity_estimator.Update(One(y));
    acceleration_estimator.Update(One(y));
    if (k >= kSkip) {
      for (Trace* trace : {&f.velocity, &f.backward_difference, &f.acceleration, &f.second_difference}) {
        trace->time.push_back(t);
      }
      f.velocity.estimate.push_back(velocity_estimator.velocity()(0));
      f.backward_difference.estimate.push_back((y - previous) / kDt);
      f.acceleration.estimate.push_back(acceleration_estimator.acceleration()(0));
      f.second_difference.estimate.push_back((y - 2 * previous + before_previous) / (kDt * kDt));
      f.mean_velocity_window += velocity_estimator.velocity_window()(0);
      f.min_velocity_window = std::min(f.min_velocity_window, velocity_estimator.velocity_window()(0));
      f.mean_acceleration_window += acceleration_estimator.acceleration_window()(0);
    }
    before_previous = previous;
    previous = y;
  }
  f.mean_velocity_window /= kSamples - kSkip;
  f.mean_acceleration_window /= kSamples - kSkip;
  return f;
}

void Print(double frequency, const SineFigures& f) {
  const double v_lag = f.velocity.Lag(), bd_lag = f.backward_difference.Lag(), a_lag = f.acceleration.Lag();
  std::cout << frequency << " Hz: velocity RMS " << f.velocity.RmsError(0) << " rad/s, lag " << v_lag * 1e3
            << " ms, RMS at that lag " << f.velocity.RmsError(v_lag) << "; backward difference RMS "
            << f.backward_difference.RmsError(0) << ", lag " << bd_lag * 1e3 << " ms, RMS at that lag "
            << f.backward_difference.RmsError(bd_lag) << "; velocity window mean " << f.mean_velocity_window << ", min "
            << f.min_velocity_window << "\n"
            << frequency << " Hz: acceleration RMS " << f.acceleration.RmsError(0) << " rad/s^2, lag " << a_lag * 1e3
            << " ms, RMS at that lag " << f.acceleration.RmsError(a_lag) << "; second difference RMS "
            << f.second_difference.RmsError(0) << "; acceleration window mean " << f.mean_acceleration_window
            << std::endl;
}

// Expected figures. The noise of one sample has sigma_e = sqrt(quantum^2 / 12 + sigma^2) = 4.86e-4 rad.
// A least-squares slope over n samples has standard deviation sigma_e / dt * sqrt(12 / (n (n^2 - 1)))
// (about sigma_e / (n dt) * sqrt(12 / n)), 0.026 rad/s for n = 16; twice the quadratic coefficient has
// 2 sigma_e / dt^2 * sqrt(180 / (n (n^2 - 1) (n^2 - 4))), 4.2 rad/s^2 for n = 25. Both fits report the
// derivative at the window's centre, (n - 1) / 2 samples late, which adds (RMS of the next derivative)
// x (lag). The backward difference has sqrt(2) sigma_e / dt = 0.69 rad/s of noise and a 0.5 ms lag.
TEST(AdaptiveWindowDifferentiator, SineAt1HzIsQuietAndLateByHalfTheWindow) {
  const SineFigures f = RunSine(1.0);
  Print(1.0, f);
  // Curvature is low: the velocity window stays full, 16 samples, so the lag is 7.5 ms. The error is
  // then lag-dominated: 0.5 (2 pi)^2 / sqrt(2) * 7.5e-3 = 0.105 rad/s, with the 0.026 rad/s noise
  // 0.108 rad/s (measured 0.110); at the best shift only the noise is left (measured 0.028).
  EXPECT_GT(f.mean_velocity_window, 15.5);
  const double lag = f.velocity.Lag();
  EXPECT_GT(lag, 6.5e-3);
  EXPECT_LT(lag, 8.5e-3);
  EXPECT_LT(f.velocity.RmsError(0), 0.14);
  EXPECT_LT(f.velocity.RmsError(lag), 0.04);
  // Backward difference measured 0.665 rad/s, 6.0 times the adaptive window's error.
  EXPECT_GT(f.backward_difference.RmsError(0), 4.5 * f.velocity.RmsError(0));
  // Acceleration, window 25, lag 12 ms: sqrt(4.2^2 + (0.5 (2 pi)^3 / sqrt(2) * 0.012)^2) = 4.3 rad/s^2
  // (measured 4.6), against 1150 for a second difference; the signal's own RMS is 14 rad/s^2.
  EXPECT_LT(f.acceleration.RmsError(0), 6.0);
  EXPECT_LT(f.acceleration.Lag(), 14e-3);
  EXPECT_GT(f.second_difference.RmsError(0), 100 * f.acceleration.RmsError(0));
}

TEST(AdaptiveWindowDifferentiator, SineAt5HzShrinksTheWindowToBoundTheLag) {
  const SineFigures f = RunSine(5.0);
  Print(5.0, f);
  // Where the acceleration peaks (493 rad/s^2) a line cannot follow the arc within D for long, so the
  // window shrinks (measured mean 10.3, min 6) and the lag drops to about 3.7 ms.
  EXPECT_LT(f.mean_velocity_window, 12.5);
  EXPECT_LT(f.min_velocity_window, 9);
  const double lag = f.velocity.Lag();
  EXPECT_GT(lag, 2e-3);
  EXPECT_LT(lag, 5e-3);
  // Lag-dominated error: 349 rad/s^2 RMS x 3.7 ms = 1.29 rad/s (measured 1.32). Note that at this speed
  // (15.7 rad/s peak) the backward difference's raw RMS (0.70) is lower: its noise is smaller than the
  // adaptive window's lag error. With the lag taken out the adaptive window is 2.7 times better
  // (measured 0.25 against 0.68), which is the noise it removes.
  EXPECT_LT(f.velocity.RmsError(0), 1.6);
  EXPECT_LT(f.velocity.RmsError(lag), 0.35);
  EXPECT_GT(f.backward_difference.RmsError(f.backward_difference.Lag()), 2.0 * f.velocity.RmsError(lag));
  // Acceleration: the window stays near 25 (a quadratic follows the arc), so the lag is near 12 ms and
  // dominates: 10963 rad/s^3 RMS x 12 ms = 130 rad/s^2 (measured 130), against 1160 for a second
  // difference; the signal's own RMS is 349 rad/s^2.
  EXPECT_LT(f.acceleration.RmsError(0), 160);
  EXPECT_LT(f.acceleration.Lag(), 14e-3);
  EXPECT_GT(f.second_difference.RmsError(0), 6 * f.acceleration.RmsError(0));
}

TEST(AdaptiveWindowDifferentiator, ExactOnRampAndParabolaOnceTheWindowIsFull) {
  constexpr int kWindow = 16;
  AdaptiveWindowDifferentiator ramp(1, Settings(kWindow, 1e-6));
  AdaptiveWindowDifferentiator parabola(1, Settings(kWindow, 1e-6));
  for (int k = 0; k < 200; ++k) {
    const double t = k * kDt;
    ramp.Update(One(0.3 - 1.7 * t));
    parabola.Update(One(-0.4 + 0.8 * t + 2.5 * t * t));
    if (k + 1 < kWindow) continue;
    EXPECT_EQ(ramp.velocity_window()(0), kWindow);
    EXPECT_NEAR(ramp.velocity()(0), -1.7, 1e-9);
    EXPECT_NEAR(ramp.acceleration()(0), 0.0, 1e-9);
    EXPECT_EQ(parabola.acceleration_window()(0), kWindow);
    EXPECT_NEAR(parabola.acceleration()(0), 5.0, 1e-9);
  }
}

TEST(AdaptiveWindowDifferentiator, UsesTheSamplesAvailableUntilTheWindowIsFull) {
  AdaptiveWindowDifferentiator d(1, Settings(8, 1e-6));
  EXPECT_EQ(d.velocity()(0), 0.0);
  EXPECT_EQ(d.velocity_window()(0), 0);
  for (int k = 0; k < 12; ++k) {
    const double t = k * kDt;
    d.Update(One(2.0 * t + 3.0 * t * t));
    const int samples = k + 1;
    // A 2-sample line and a 3-sample parabola always fit; the parabola's acceleration is then exact.
    EXPECT_EQ(d.velocity_window()(0), samples < 2 ? 0 : 2) << samples;
    EXPECT_EQ(d.acceleration_window()(0), samples < 3 ? 0 : std::min(samples, 8)) << samples;
    if (samples < 2) {
      EXPECT_EQ(d.velocity()(0), 0.0);
    }
    if (samples < 3) {
      EXPECT_EQ(d.acceleration()(0), 0.0);
    } else {
      EXPECT_NEAR(d.acceleration()(0), 6.0, 1e-8) << samples;
    }
  }
  // On a ramp the window grows with every sample up to max_window.
  d.Reset();
  for (int k = 0; k < 12; ++k) {
    d.Update(One(0.5 * k * kDt));
    EXPECT_EQ(d.velocity_window()(0), k == 0 ? 0 : std::min(k + 1, 8));
    if (k > 0) {
      EXPECT_NEAR(d.velocity()(0), 0.5, 1e-9);
    }
  }
}

TEST(AdaptiveWindowDifferentiator, ExactKinkShrinksTheWindowAtOnce) {
  constexpr int kWindow = 16;
  constexpr int kKink = 100;
  AdaptiveWindowDifferentiator d(1, Settings(kWindow, 1e-6));
  double y = 0;
  for (int k = 0; k <= kKink + 2 * kWindow; ++k) {
    if (k > 0) y += (k <= kKink ? 0.2 : -0.3) * kDt;
    d.Update(One(y));
    if (k == kKink) {
      EXPECT_EQ(d.velocity_window()(0), kWindow);
    }
    if (k <= kKink) continue;
    // Only the kink sample and the samples after it lie on the new line.
    const int after = k - kKink;
    EXPECT_EQ(d.velocity_window()(0), std::min(after + 1, kWindow)) << after;
    EXPECT_NEAR(d.velocity()(0), -0.3, 1e-9) << after;
  }
}

// Slope +1 rad/s turning to -1 rad/s on the quantised noisy encoder. After k samples the newest
// sample is 2e-3 k rad off the old line, about D from the first sample on, so the window drops within
// a few samples; a fixed 16-sample fit (the same class with a threshold nothing exceeds) needs most of
// its window to forget the old slope.
TEST(AdaptiveWindowDifferentiator, NoisyKinkShrinksTheWindowAndRecovers) {
  constexpr int kWindow = 16;
  constexpr int kKink = 200;
  constexpr int kEnd = kKink + 4 * kWindow;
  constexpr double kTolerance = 0.15;  // [rad/s], 6 sigma of the 16-sample fit's noise
  AdaptiveWindowDifferentiator adaptive(1, Settings(kWindow, kNoiseBound));
  AdaptiveWindowDifferentiator fixed(1, Settings(kWindow, 1e3));
  std::mt19937_64 rng(kSeed);
  std::normal_distribution<double> noise(0, kSigma);
  int smallest_window = kWindow;
  int adaptive_recovered = 0, fixed_recovered = 0;  // samples after which the error stays below tolerance
  for (int k = 0; k <= kEnd; ++k) {
    const double t = k * kDt, t_kink = kKink * kDt;
    const double truth = 0.1 + (k <= kKink ? t : t_kink - (t - t_kink));
    const double y = kQuantum * std::round((truth + noise(rng)) / kQuantum);
    adaptive.Update(One(y));
    fixed.Update(One(y));
    const int after = k - kKink;
    if (after == 0) {
      EXPECT_EQ(adaptive.velocity_window()(0), kWindow);
    }
    if (after <= 0) continue;
    if (after <= 3) smallest_window = std::min(smallest_window, adaptive.velocity_window()(0));
    if (std::abs(adaptive.velocity()(0) + 1) >= kTolerance) adaptive_recovered = after;
    if (std::abs(fixed.velocity()(0) + 1) >= kTolerance) fixed_recovered = after;
    EXPECT_EQ(fixed.velocity_window()(0), kWindow);
  }
  std::cout << "noisy kink: smallest window within 3 samples " << smallest_window << "; error below " << kTolerance
            << " rad/s after " << adaptive_recovered << " samples (fixed 16-sample window: " << fixed_recovered << ")"
            << std::endl;
  EXPECT_LE(smallest_window, 8);
  EXPECT_LE(adaptive_recovered, 6);
  EXPECT_GE(fixed_recovered, 10);
  EXPECT_EQ(adaptive.velocity_window()(0), kWindow);
}

TEST(AdaptiveWindowDifferentiator, ChannelsAreIndependent) {
  AdaptiveWindowDifferentiator both(2, Settings(16, kNoiseBound));
  AdaptiveWindowDifferentiator ramp(1, Settings(16, kNoiseBound));
  AdaptiveWindowDifferentiator parabola(1, Settings(16, kNoiseBound));
  for (int k = 0; k < 100; ++k) {
    const double t = k * kDt;
    const Eigen::Vector2d sample(0.2 + 1.5 * t, 400.0 * t * t);
    both.Update(sample);
    ramp.Update(One(sample(0)));
    parabola.Update(One(sample(1)));
    EXPECT_EQ(both.velocity()(0), ramp.velocity()(0));
    EXPECT_EQ(both.velocity()(1), parabola.velocity()(0));
    EXPECT_EQ(both.acceleration()(0), ramp.acceleration()(0));
    EXPECT_EQ(both.acceleration()(1), parabola.acceleration()(0));
    EXPECT_EQ(both.velocity_window()(0), ramp.velocity_window()(0));
    EXPECT_EQ(both.velocity_window()(1), parabola.velocity_window()(0));
    if (k < 15) continue;
    EXPECT_NEAR(both.velocity()(0), 1.5, 1e-9);
    EXPECT_EQ(both.velocity_window()(0), 16);
    EXPECT_NEAR(both.acceleration()(1), 800.0, 1e-8);
  }
  // The parabola's curvature (800 rad/s^2) keeps its line window short while the ramp's stays full.
  EXPECT_LT(both.velocity_window()(1), 16);
}

// Both searches, both fits, and for iCub's search six channels (a vector with padding lanes).
TEST(AdaptiveWindowDifferentiator, ResetForgetsEverySample) {
  for (const auto search : {AdaptiveWindowSettings::Search::kFull, AdaptiveWindowSettings::Search::kIcub}) {
    const int channels = search == AdaptiveWindowSettings::Search::kFull ? 2 : 6;
    AdaptiveWindowSettings settings = Settings(8, 1e-4);
    settings.search = search;
    AdaptiveWindowDifferentiator d(channels, settings);
    AdaptiveWindowDifferentiator fresh(channels, settings);
    auto sample = [&](int k, bool first_run) {
      Eigen::VectorXd x(channels);
      for (int c = 0; c < channels; ++c)
        x(c) = first_run ? std::sin(0.1 * k + c) + 5.0 - k * 1e-3 * c
                         : std::cos(0.05 * k * (c + 1)) + 0.01 * k * k * kDt * c;
      return x;
    };
    for (int k = 0; k < 30; ++k) d.Update(sample(k, true));
    d.Reset();
    EXPECT_TRUE(d.velocity().isZero(0));
    EXPECT_TRUE(d.acceleration().isZero(0));
    EXPECT_TRUE(d.velocity_window().isZero(0));
    EXPECT_TRUE(d.acceleration_window().isZero(0));
    int moved = 0;
    for (int k = 0; k < 30; ++k) {
      d.Update(sample(k, false));
      fresh.Update(sample(k, false));
      EXPECT_EQ(d.velocity(), fresh.velocity()) << k;
      EXPECT_EQ(d.acceleration(), fresh.acceleration()) << k;
      EXPECT_EQ(d.velocity_window(), fresh.velocity_window()) << k;
      EXPECT_EQ(d.acceleration_window(), fresh.acceleration_window()) << k;
      moved += !fresh.velocity().isZero(0) && !fresh.acceleration().isZero(0);
    }
    EXPECT_GT(moved, 20);  // derivatives that say something
  }
}

TEST(AdaptiveWindowDifferentiator, RejectsBadSettings) {
  const auto make = [](int channels, int max_window, double threshold, double sample_time) {
    AdaptiveWindowSettings s;
    s.max_window = max_window;
    s.threshold = threshold;
    s.sample_time = sample_time;
    AdaptiveWindowDifferentiator d(channels, s);
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_NO_THROW(make(1, 3, 1e-3, 1e-3));
  EXPECT_THROW(make(0, 16, 1e-3, 1e-3), std::invalid_argument);
  EXPECT_THROW(make(-2, 16, 1e-3, 1e-3), std::invalid_argument);
  EXPECT_THROW(make(1, 2, 1e-3, 1e-3), std::invalid_argument);
  EXPECT_THROW(make(1, 0, 1e-3, 1e-3), std::invalid_argument);
  EXPECT_THROW(make(1, 16, 0, 1e-3), std::invalid_argument);
  EXPECT_THROW(make(1, 16, -1e-3, 1e-3), std::invalid_argument);
  EXPECT_THROW(make(1, 16, nan, 1e-3), std::invalid_argument);
  EXPECT_THROW(make(1, 16, inf, 1e-3), std::invalid_argument);
  EXPECT_THROW(make(1, 16, 1e-3, 0), std::invalid_argument);
  EXPECT_THROW(make(1, 16, 1e-3, -1e-3), std::invalid_argument);
  EXPECT_THROW(make(1, 16, 1e-3, nan), std::invalid_argument);
  try {
    make(1, 2, 1e-3, 1e-3);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_window"), std::string::npos) << e.what();
  }
}

TEST(AdaptiveWindowDifferentiator, RejectsWrongSizesAndNonFiniteSamplesWithoutChangingState) {
  AdaptiveWindowDifferentiator d(2, Settings(8, 1e-6));
  for (int k = 0; k < 10; ++k) d.Update(Eigen::Vector2d(0.1 * k * kDt, -0.2 * k * kDt));
  const Eigen::VectorXd velocity = d.velocity();
  try {
    d.Update(Eigen::Vector3d(1, 2, 3));
    ADD_FAILURE() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("expected 2, got 3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(d.Update(Eigen::VectorXd(1)), std::invalid_argument);
  EXPECT_THROW(d.Update(Eigen::Vector2d(std::numeric_limits<double>::quiet_NaN(), 0)), std::invalid_argument);
  EXPECT_THROW(d.Update(Eigen::Vector2d(0, std::numeric_limits<double>::infinity())), std::invalid_argument);
  EXPECT_EQ(d.velocity(), velocity);
  d.Update(Eigen::Vector2d(0.1 * 10 * kDt, -0.2 * 10 * kDt));
  EXPECT_NEAR(d.velocity()(0), 0.1, 1e-9);
  EXPECT_NEAR(d.velocity()(1), -0.2, 1e-9);
  EXPECT_EQ(d.velocity_window()(0), 8);
}

// iCub's AWPolyEstimator written out again from its description, independently of the
// differentiator's running sums: per channel a window length w (N once the buffer is full); each
// sample fits the lengths w-1, w, w+1 (within [order + 1, N]) by QR least squares on times from
// the oldest buffered sample, tests every sample of the window, and the first length that fails
// becomes w with its fit's derivative as the estimate; with none failing, the longest fit's.
struct IcubReference {
  int order, N;
  double D, dt;
  int w;
  std::vector<double> buffer;
  double Update(double x) {
    buffer.push_back(x);
    if (static_cast<int>(buffer.size()) > N) buffer.erase(buffer.begin());
    const int n1 = w > order + 1 ? w - 1 : order + 1, n2 = w < N ? w + 1 : N;
    Eigen::VectorXd coeff;
    for (int n = n1; n <= n2; ++n) {
      Eigen::MatrixXd R(n, order + 1);
      Eigen::VectorXd y(n), t(n);
      for (int k = 0; k < n; ++k) {
        t(k) = (N - n + k) * dt;
        y(k) = buffer[N - n + k];
        for (int p = 0; p <= order; ++p) R(k, p) = std::pow(t(k), p);
      }
      coeff = R.householderQr().solve(y);
      bool stop = false;
      for (int k = 0; k < n && !stop; ++k) stop = std::abs(y(k) - R.row(k).dot(coeff)) > D;
      if (stop) {
        w = n;
        break;
      }
    }
    return order == 1 ? coeff(1) : 2 * coeff(2);
  }
};

// Six channels with signals of their own: the search runs kLanes channels per vector, so the
// channels' windows differ within a vector, and the second vector has two padding lanes.
TEST(AdaptiveWindowDifferentiator, IcubSearchIsIcubsAwPolyEstimator) {
  constexpr int kChannels = 6;
  static_assert(kChannels % AdaptiveWindowDifferentiator::kLanes != 0, "a vector with padding lanes");
  for (const bool two_lanes : {false, true})  // the processor's widest vectors, then SSE2's
    for (const int order : {1, 2}) {
      SCOPED_TRACE(two_lanes ? "two lanes" : "widest lanes");
      AdaptiveWindowSettings settings;
      settings.max_window = order == 1 ? 16 : 25;
      settings.threshold = 2.2937e-3;  // no simple fraction of the quantum: no residual sits exactly on it
      settings.fits =
          order == 1 ? AdaptiveWindowSettings::Fits::kVelocityOnly : AdaptiveWindowSettings::Fits::kAccelerationOnly;
      settings.search = AdaptiveWindowSettings::Search::kIcub;
      settings.two_lanes_only = two_lanes;
      AdaptiveWindowDifferentiator awd(kChannels, settings);
      std::vector<IcubReference> reference(
          kChannels,
          IcubReference{order, settings.max_window, settings.threshold, settings.sample_time, settings.max_window, {}});
      // quantised signals whose curvature changes, each channel at its own frequencies: the
      // windows shrink and regrow, at different times in different channels
      std::mt19937_64 rng(11);
      std::normal_distribution<double> noise(0, 2e-4);
      int compared = 0, window_changes = 0, lanes_apart = 0;
      std::vector<int> previous_window(kChannels, settings.max_window);
      Eigen::VectorXd x(kChannels);
      for (int k = 0; k < 3000; ++k) {
        const double t = k * 1e-3;
        for (int c = 0; c < kChannels; ++c)
          x(c) = std::round((0.4 * std::sin(2 * M_PI * (3.0 + 0.7 * c) * t) +
                             0.2 * std::sin(2 * M_PI * (7.3 - 0.9 * c) * t + c) + noise(rng)) /
                            1e-3) *
                 1e-3;
        awd.Update(x);
        const Eigen::VectorXd& estimate = order == 1 ? awd.velocity() : awd.acceleration();
        const Eigen::VectorXi& windows = order == 1 ? awd.velocity_window() : awd.acceleration_window();
        for (int c = 0; c < kChannels; ++c) {
          const double expected =
              k + 1 >= settings.max_window ? reference[c].Update(x(c)) : (reference[c].buffer.push_back(x(c)), 0.0);
          if (k + 1 <= settings.max_window) {  // before the buffer is full the full search runs
            previous_window[c] = windows(c);
            continue;
          }
          EXPECT_NEAR(estimate(c), expected, 1e-6 * (1 + std::abs(expected)))
              << "order " << order << " sample " << k << " channel " << c;
          EXPECT_EQ(windows(c), reference[c].w) << "order " << order << " sample " << k << " channel " << c;
          EXPECT_LE(std::abs(windows(c) - previous_window[c]), 1);  // +-1 sample per tick
          window_changes += windows(c) != previous_window[c];
          previous_window[c] = windows(c);
          ++compared;
        }
        // (measured: 780 of 2985 ticks for the accelerations, more for the velocities)
        constexpr int kFirstVector = AdaptiveWindowDifferentiator::kLanes;
        if (k + 1 > settings.max_window)
          lanes_apart += windows.head(kFirstVector).minCoeff() != windows.head(kFirstVector).maxCoeff();
      }
      EXPECT_GT(compared, 2900 * kChannels);
      EXPECT_GT(window_changes, 20 * kChannels)
          << "order " << order << ": the windows must move for the comparison to mean much";
      EXPECT_GT(lanes_apart, 500) << "order " << order
                                  << ": the first vector's lanes must often have different windows";
    }
}

TEST(AdaptiveWindowDifferentiator, IcubSearchIsExactOnRampAndParabola) {
  AdaptiveWindowSettings settings;
  settings.max_window = 16;
  settings.search = AdaptiveWindowSettings::Search::kIcub;
  AdaptiveWindowDifferentiator awd(2, settings);
  for (int k = 0; k < 100; ++k) {
    const double t = k * 1e-3;
    awd.Update(Eigen::Vector2d(0.3 + 2.0 * t, -1.5 * t * t));
  }
  EXPECT_NEAR(awd.velocity()(0), 2.0, 1e-9);
  EXPECT_NEAR(awd.acceleration()(1), -3.0, 1e-6);
  EXPECT_EQ(awd.velocity_window()(0), 16);
}

}  // namespace
}  // namespace forcesim::estimator
