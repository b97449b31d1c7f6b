// Adaptive-window least-squares differentiator (Janabi-Sharifi, Hayward, Chen, "Discrete-time
// adaptive windowing for velocity estimation", IEEE Trans. Control Systems Technology 8(6), 2000),
// the method iCub's ctrlLib uses for joint velocities (AWLinEstimator) and accelerations
// (AWQuadEstimator) from encoder readings.
//
// For every channel and every sample, windows of the newest m = 2, 3, ... samples are tried in
// growing order: a polynomial (degree 1 for the velocity, degree 2 for the acceleration) is fitted
// by least squares, and the window is accepted when every sample in it lies within +-threshold of
// the fit. Growth stops at the first rejected window; the estimate is the derivative of the fit on
// the longest accepted window. Slowly varying signals thus get long, quiet windows; fast changes
// (a kink, a high curvature) get short ones that follow them.
//
// Lag: the least-squares line over a window of m samples has the slope of the signal at the
// window's centre whenever the signal is at most quadratic there, so the velocity lags by about
// (m - 1) / 2 * sample_time for curved signals and not at all for a ramp; the acceleration of the
// quadratic fit likewise lags by about (m - 1) / 2 * sample_time for signals with a non-zero third
// derivative and not at all for a parabola. The derivative of a degree-1 fit (and the second
// derivative of a degree-2 fit) is the same at every point of the window; it is reported for the
// newest sample, as iCub does, with no extrapolation. The threshold bounds the lag: a signal that
// bends away from the fit by more than the threshold forces the window to shrink.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace forcesim::estimator {

struct AdaptiveWindowSettings {
  // N: longest window, in samples, for both fits; >= 3 (the quadratic fit needs 3 samples).
  int max_window = 16;
  // D: largest |residual| of an accepted fit, in the unit of the signal (e.g. [rad]); > 0. Choose
  // the noise bound: encoder quantum plus about 3 sigma of any additive noise.
  double threshold = 1e-3;
  double sample_time = 1e-3;  // [s], > 0
  // Which fits to compute (each costs the same): both, or only the one a caller reads.
  enum class Fits { kBoth, kVelocityOnly, kAccelerationOnly };
  Fits fits = Fits::kBoth;
  // How the window is found each sample:
  //  - kFull: every window from the shortest up, growth stopping at the first rejected one (the
  //    paper's search, O(N^2) per channel);
  //  - kIcub: as iCub's ctrlLib AWPolyEstimator (icub-main src/libraries/ctrlLib/src/
  //    adaptWinPolyEstimator.cpp) once N samples are in: from the last window w only the lengths
  //    w-1, w, w+1 (within the fit's minimum and N) are tried in growing order; the first rejected
  //    one becomes the new window and the estimate is its fit's, as in iCub; with none rejected,
  //    the window stays and the estimate is the longest tried fit's. O(N) per channel. Before
  //    N samples, the full search.
  enum class Search { kFull, kIcub };
  Search search = Search::kFull;
  // Search::kIcub on SSE2's two lanes even where the processor runs AVX2's four (for tests of the
  // baseline code; results then differ from the AVX2 ones in their last bits, fused multiply-adds
  // rounding once).
  bool two_lanes_only = false;
};

// Estimates the first and second time derivative of num_channels channels from uniformly sampled
// values. Channels are independent: each has its own windows (Search::kIcub updates four at once,
// one per vector lane, each with its own windows; the sums of the fits run in the same order as
// the full search's, so a fit over the same window gives the same bits). Update costs O(N) for the fits (the
// normal equations come from running sums) plus O(m) per tried window for the acceptance test, so
// at most O(N^2) per channel; it allocates nothing.
class AdaptiveWindowDifferentiator {
 public:
  // Throws std::invalid_argument when num_channels < 1, max_window < 3, or threshold or
  // sample_time is not finite and positive.
  AdaptiveWindowDifferentiator(int num_channels, const AdaptiveWindowSettings& settings);

  // Forgets every sample: estimates and windows are back to 0.
  void Reset();

  // Pushes one sample per channel (size num_channels, in the unit of the signal) and updates the
  // estimates. Throws std::invalid_argument, leaving the state unchanged, when the size is wrong
  // ("expected N, got M") or a value is not finite. Allocation-free for a contiguous vector of doubles
  // (a strided or other-typed argument makes Eigen::Ref copy it into a temporary first).
  void Update(const Eigen::Ref<const Eigen::VectorXd>& sample);

  // First derivative from the linear fit [unit/s], size num_channels; 0 before 2 samples.
  const Eigen::VectorXd& velocity() const { return velocity_; }
  // Second derivative from the quadratic fit [unit/s^2], size num_channels; 0 before 3 samples.
  const Eigen::VectorXd& acceleration() const { return acceleration_; }
  // Accepted window of the linear fit, in samples (2..N; 0 before 2 samples), size num_channels.
  const Eigen::VectorXi& velocity_window() const { return velocity_window_; }
  // Accepted window of the quadratic fit, in samples (3..N; 0 before 3 samples), size num_channels.
  const Eigen::VectorXi& acceleration_window() const { return acceleration_window_; }

  int num_channels() const { return num_channels_; }
  const AdaptiveWindowSettings& settings() const { return settings_; }

  // Search::kIcub updates several channels at once, one per lane of a vector of doubles: kLanes
  // (an AVX2 register) on a processor with x86-64-v3, 2 (an SSE2 register) otherwise. The
  // channels are padded to a whole number of kLanes.
  static constexpr int kLanes = 4;

 private:
  void UpdateChannel(int channel);
  // Search::kIcub for every channel, kWidth (2 or kLanes) channels at a time.
  void UpdateIcubBaseline();
  void UpdateIcubX86_64V3();
  template <int kWidth>
  void UpdateLanesIcub(int first_channel);  // channels first_channel .. + kWidth - 1, padding past the last
  // window_(i) = channel's sample of age i minus the newest, for the newest n samples.
  void LoadWindow(int channel, int n);

  int num_channels_;
  AdaptiveWindowSettings settings_;
  // Ring buffer of 2 N columns, one sample of every channel per column (the channels rounded up
  // to whole lanes, the padding zero): columns newest_column_ .. newest_column_ + N - 1 hold the
  // newest N samples, newest first (each sample is written twice, N columns apart).
  int padded_channels_ = 0;
  Eigen::MatrixXd history_;
  int newest_column_ = 0;
  int num_samples_ = 0;                // samples in history_, saturates at max_window
  bool icub_windows_started_ = false;  // Search::kIcub: the windows have been set to N
  bool x86_64_v3_ = false;             // the processor runs UpdateIcubX86_64V3
  // One channel's window, newest first, relative to the newest sample (conditioning).
  Eigen::VectorXd window_;
  // UpdateLanesIcub's scratch: the lanes' window (N rows of kLanes) and the data's sums
  // y_p = sum i^p z_i of the normal equations for every length m (at (3 m + p) kLanes).
  std::vector<double> lane_window_, lane_sums_;
  // Inverse of the linear fit's normal matrix for a window of m samples, at index m (m >= 2).
  std::vector<Eigen::Matrix2d> linear_inverse_;
  // Inverse of the quadratic fit's normal matrix for a window of m samples, at index m.
  std::vector<Eigen::Matrix3d> quadratic_inverse_;
  Eigen::VectorXd velocity_;
  Eigen::VectorXd acceleration_;
  Eigen::VectorXi velocity_window_;
  Eigen::VectorXi acceleration_window_;
};

}  // namespace forcesim::estimator
