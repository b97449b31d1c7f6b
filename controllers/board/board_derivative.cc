#include "controllers/board/board_derivative.h"

#include <algorithm>
#include <stdexcept>

namespace forcesim::board {

BoardDerivative::BoardDerivative(const Eigen::VectorXi& samples, double period) : samples_(samples), period_(period) {
  if (samples.size() == 0 || samples.minCoeff() < 1)
    throw std::invalid_argument("BoardDerivative: expected N >= 1 samples per joint");
  if (!(period > 0)) throw std::invalid_argument("BoardDerivative: expected a positive period");
  past_ = Eigen::MatrixXd::Zero(samples.maxCoeff() + 1, samples.size());
  velocity_ = selected_ = Eigen::VectorXd::Zero(samples.size());
}

void BoardDerivative::Reset() {
  newest_ = -1;
  filled_ = 0;
  velocity_.setZero();
}

const Eigen::VectorXd& BoardDerivative::Update(const Eigen::VectorXd& q) {
  const int rows = static_cast<int>(past_.rows());
  newest_ = (newest_ + 1) % rows;
  ++filled_;
  for (Eigen::Index k = 0; k < q.size(); ++k) {
    past_(newest_, k) = q(k);
    const int N = std::min(samples_(k), filled_ - 1);
    velocity_(k) = N > 0 ? (q(k) - past_((newest_ - N + rows) % rows, k)) / (N * period_) : 0.0;
  }
  return velocity_;
}

const Eigen::VectorXd& BoardDerivative::Update(const Eigen::VectorXd& q, const std::vector<int>& joints) {
  for (size_t k = 0; k < joints.size(); ++k) selected_(static_cast<Eigen::Index>(k)) = q(joints[k]);
  return Update(selected_);
}

}  // namespace forcesim::board