#include "scenarios/observers/experiments/line_fit.h"

#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <stdexcept>

namespace forcesim::scenarios::experiments {

LineFit FitLine(const std::vector<double>& x, const std::vector<double>& y, double confidence) {
  if (x.size() != y.size()) throw std::invalid_argument("FitLine: x and y differ in length");
  if (!(confidence > 0 && confidence < 1)) throw std::invalid_argument("FitLine: expected a confidence in (0, 1)");
  LineFit fit;
  fit.n = static_cast<long>(x.size());
  if (fit.n < 3) return fit;
  double mean_x = 0, mean_y = 0;
  for (long i = 0; i < fit.n; ++i) {
    mean_x += x[i];
    mean_y += y[i];
  }
  mean_x /= fit.n;
  mean_y /= fit.n;
  double sxx = 0, sxy = 0, syy = 0;
  for (long i = 0; i < fit.n; ++i) {
    sxx += (x[i] - mean_x) * (x[i] - mean_x);
    sxy += (x[i] - mean_x) * (y[i] - mean_y);
    syy += (y[i] - mean_y) * (y[i] - mean_y);
  }
  if (!(sxx > 0)) return fit;
  fit.slope = sxy / sxx;
  fit.intercept = mean_y - fit.slope * mean_x;
  const double residual = std::max(0.0, syy - fit.slope * sxy);  // sum of squared residuals
  fit.slope_standard_error = std::sqrt(residual / (fit.n - 2) / sxx);
  const boost::math::students_t t(static_cast<double>(fit.n - 2));
  fit.slope_half_interval = boost::math::quantile(t, 0.5 + confidence / 2) * fit.slope_standard_error;
  fit.r_squared = syy > 0 ? 1 - residual / syy : 1;
  fit.valid = true;
  return fit;
}

}  // namespace forcesim::scenarios::experiments