#include "estimator/contact_least_squares.h"

#include <Eigen/QR>
#include <Eigen/SVD>

namespace forcesim::estimator {

void SolveContactForces(const EogModel& model, const EogMeasurements& m, int subgraph, int node,
                        const Eigen::Vector3d& point_in_node, const spatial::Wrench& resultant, const EogData& data,
                        SubgraphEstimate& out) {
  using Matrix6d = Eigen::Matrix<double, 6, 6>;
  using Vector6d = Eigen::Matrix<double, 6, 1>;
  using Matrix63d = Eigen::Matrix<double, 6, 3>;
  const auto& contacts = data.contacts_of_subgraph[subgraph];
  const int k = static_cast<int>(contacts.size());
  const Eigen::Matrix3d& R_root_u = data.R_root_node[node];
  const Eigen::Vector3d& p_root_u = data.p_root_node[node];

  // A f = b with A = [A_1 ... A_k], A_i = [I; [r_i]x / L] (sum f_i = F, sum r_i x f_i = mu_P,
  // moment rows divided by kMomentScale so that both kinds of row are in newtons), all in the
  // unknown node's frame, r_i from the resultant's point P to contact i.
  auto block = [&](int i) {
    const ContactLocation& c = m.contacts[contacts[i]];
    const EogLinkFrame& f = model.link_frames()[c.link];
    const Eigen::Vector3d p_in_root =
        data.p_root_node[f.node] + data.R_root_node[f.node] * (f.X_node_link * c.point_in_link);
    const Eigen::Vector3d r = (R_root_u.transpose() * (p_in_root - p_root_u) - point_in_node) / kMomentScale;
    Matrix63d A_i;
    A_i.topRows<3>().setIdentity();
    A_i.bottomRows<3>() << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
    return A_i;
  };
  // The triangular factor of A^T = Q R, 3 rows at a time (a 9 x 6 Householder QR per contact):
  // A's singular values are R's, without the squared condition number of A A^T = R^T R.
  Matrix6d R = Matrix6d::Zero();
  Eigen::Matrix<double, 9, 6> stacked;
  for (int i = 0; i < k; ++i) {
    stacked.topRows<6>() = R;
    stacked.bottomRows<3>() = block(i).transpose();
    const Eigen::HouseholderQR<Eigen::Matrix<double, 9, 6>> qr(stacked);
    R = qr.matrixQR().topRows<6>().triangularView<Eigen::Upper>();
  }
  Vector6d b;
  b << resultant.force, resultant.torque / kMomentScale;

  // Minimum-norm least squares: f = A^T z with z = (A A^T)^+ b = V S^-2 V^T b from the SVD
  // R = U S V^T; rank = the singular values above 1e-9 max(1, the largest) (with the moment rows
  // scaled, the largest is at least 1).
  const Eigen::JacobiSVD<Matrix6d> svd(R, Eigen::ComputeFullV);
  const Vector6d& sigma = svd.singularValues();
  const double threshold = 1e-9 * std::max(1.0, sigma(0));
  Vector6d y = Vector6d::Zero();
  int rank = 0;
  for (int c = 0; c < 6; ++c) {
    if (sigma(c) <= threshold) continue;
    ++rank;
    y += svd.matrixV().col(c) * (svd.matrixV().col(c).dot(b) / (sigma(c) * sigma(c)));
  }
  out.rank = rank;
  out.determined = rank == 3 * k;  // only a single contact can be (then A has full column rank)
  out.forces.clear();
  Vector6d reproduced = Vector6d::Zero();
  for (int i = 0; i < k; ++i) {
    const Matrix63d A_i = block(i);
    const Eigen::Vector3d f_in_u = A_i.transpose() * y;
    reproduced += A_i * f_in_u;
    const ContactLocation& c = m.contacts[contacts[i]];
    const EogLinkFrame& lf = model.link_frames()[c.link];
    const Eigen::Matrix3d R_u_link = R_root_u.transpose() * data.R_root_node[lf.node] * lf.X_node_link.linear();
    out.forces.push_back({c.link, c.point_in_link, R_u_link.transpose() * f_in_u});
  }
  out.residual_norm = (reproduced - b).norm();
}

}  // namespace forcesim::estimator
