// Ordinary least-squares fit of a straight line y = intercept + slope x, with the slope's
// standard error and its two-sided confidence interval from Student's t with n - 2 degrees of
// freedom (Boost.Math), as the thesis fits measured stiffness (Fig. 5.7: "the result of linear
// fitting the measured data points", 95 % confidence interval).
#pragma once

#include <vector>

namespace forcesim::scenarios::experiments {

struct LineFit {
  long n = 0;
  double slope = 0, intercept = 0;
  double slope_standard_error = 0;  // sqrt(s^2 / Sxx), s^2 = residual sum of squares / (n - 2)
  double slope_half_interval = 0;   // t_{(1+confidence)/2, n-2} x standard error
  double r_squared = 0;
  bool valid = false;  // n >= 3 and x not constant
};

LineFit FitLine(const std::vector<double>& x, const std::vector<double>& y, double confidence = 0.95);

}  // namespace forcesim::scenarios::experiments