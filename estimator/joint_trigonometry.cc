// Compiled with -ffast-math on GCC / x86-64 Linux (estimator/CMakeLists.txt): that is what makes
// glibc's <math.h> declare the vector variants of sin and cos, so that the loop below calls them.
// The loop has nothing else that fast-math could reorder.
#include "estimator/joint_trigonometry.h"

#include <cmath>

#include "estimator/tick_clones.h"

namespace forcesim::estimator {

FORCESIM_TICK_CLONES void SinCosOfJointAngles(const Eigen::VectorXd& q, Eigen::VectorXd& sin_q,
                                              Eigen::VectorXd& cos_q) {
  eigen_assert(sin_q.size() == q.size() && cos_q.size() == q.size());
  const double* angle = q.data();
  double* s = sin_q.data();
  double* c = cos_q.data();
  const Eigen::Index n = q.size();
  for (Eigen::Index j = 0; j < n; ++j) {
    s[j] = std::sin(angle[j]);
    c[j] = std::cos(angle[j]);
  }
}

}  // namespace forcesim::estimator
