// Sine and cosine of every joint angle at once, for the joint transforms of the kinematic pass.
#pragma once

#include <Eigen/Core>

namespace forcesim::estimator {

// sin_q(j) = sin(q(j)), cos_q(j) = cos(q(j)); the outputs are sized like q beforehand.
// GCC on x86-64 Linux builds this with glibc's vector math library (libmvec: 4 angles per call
// with AVX2, 2 with SSE2), which the glibc manual ("Errors in Math Functions") bounds to 4 ulp;
// measured against scalar sin and cos: at most 3.3e-16 over 3.2 million angles in [-4, 4] rad.
// Elsewhere the scalar functions. Allocation-free.
void SinCosOfJointAngles(const Eigen::VectorXd& q, Eigen::VectorXd& sin_q, Eigen::VectorXd& cos_q);

}  // namespace forcesim::estimator
