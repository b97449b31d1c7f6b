// The generated MJCF against two readers of the URDF that share no code with the project:
// MuJoCo's own URDF importer (mj_loadXML on the URDF, fixed-joint links kept as bodies) and
// Orocos KDL's tree (kdl_parser on urdfdom). The project's URDF reader (estimator/
// robot_description) feeds both the MJCF generator and the estimator, so a mistake in it would
// agree with itself everywhere else; here it meets independent readings of the same file.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <fstream>
#include <kdl/tree.hpp>
#include <kdl/treefksolverpos_recursive.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <map>
#include <memory>
#include <random>
#include <string>

#include "tests/support/files.h"

namespace forcesim {
namespace {

const std::string kModels = FORCESIM_MODELS_DIR;
const std::string kUrdf = kModels + "/icub_urdf/icub.urdf";
const std::string kMjcf = kModels + "/icub_mjcf/icub.xml";  // fixed base, as the URDF

// Both sides are double-precision sums and rotations of the same numbers: poses, axes and COMs
// agree to round-off (1e-15). Full inertias less so: MuJoCo's importer diagonalises the URDF's
// iteratively (mju_eig3), while the MJCF carries the generator's Eigen decomposition (equal to the
// URDF's to 1e-9, model_consistency_test); they differ by up to 4.8e-7 of the inertia's size
// (r_forearm, measured 2026-12-17).
constexpr double kFrameTol = 1e-9;
constexpr double kInertiaRelTol = 1e-6;

struct MjDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, MjDeleter>;
using DataPtr = std::unique_ptr<mjData, MjDeleter>;

ModelPtr Load(const std::string& file) {
  char error[1000] = "";
  ModelPtr m(mj_loadXML(file.c_str(), nullptr, error, sizeof(error)));
  EXPECT_NE(m, nullptr) << file << ": " << error;
  return m;
}

// The URDF as MuJoCo imports it, told to keep fixed-joint links (MuJoCo's URDF default fuses
// them) and to ignore visual geometry. The only edit to the text is that one <mujoco> element.
ModelPtr ImportUrdfWithMujoco() {
  std::string text = test_support::ReadFile(kUrdf);
  const size_t robot = text.find("<robot");
  const size_t open_end = robot == std::string::npos ? robot : text.find('>', robot);
  EXPECT_NE(open_end, std::string::npos) << kUrdf << " has no <robot> element";
  if (open_end == std::string::npos) return nullptr;
  text.insert(open_end + 1, "\n  <mujoco><compiler fusestatic=\"false\" discardvisual=\"true\"/></mujoco>");
  const std::string copy = test_support::TestTempDir() + "icub_for_mujoco_importer.urdf";
  std::ofstream(copy) << text;
  return Load(copy);
}

Eigen::Isometry3d BodyPose(const mjData* d, int b) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * b);
  X.linear() = Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * b);
  return X;
}
Eigen::Isometry3d SitePose(const mjData* d, int s) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * s);
  X.linear() = Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * s);
  return X;
}
// A body's inertia about its COM in the world frame.
Eigen::Matrix3d WorldInertia(const mjModel* m, const mjData* d, int b) {
  const Eigen::Matrix3d R = Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(d->ximat + 9 * b);
  return R * Eigen::Map<const Eigen::Vector3d>(m->body_inertia + 3 * b).asDiagonal() * R.transpose();
}

// Both models at the same random joint angles (matched by joint name), poses relative to
// root_link so that the generated model's placement of the robot in its world drops out.
class IndependentImporters : public ::testing::Test {
 protected:
  void SetUp() override {
    generated_ = Load(kMjcf);
    imported_ = ImportUrdfWithMujoco();
    ASSERT_TRUE(generated_ && imported_);
    gd_.reset(mj_makeData(generated_.get()));
    id_.reset(mj_makeData(imported_.get()));
  }
  // Sets a random posture in both; returns the number of hinges matched.
  int SetRandomPosture(std::mt19937_64& rng) {
    int matched = 0;
    for (int j = 0; j < generated_->njnt; ++j) {
      if (generated_->jnt_type[j] != mjJNT_HINGE) continue;
      const char* name = mj_id2name(generated_.get(), mjOBJ_JOINT, j);
      const int i = mj_name2id(imported_.get(), mjOBJ_JOINT, name);
      EXPECT_GE(i, 0) << "joint " << name << " of the MJCF is not in MuJoCo's import of the URDF";
      if (i < 0) continue;
      const double lo = generated_->jnt_range[2 * j], hi = generated_->jnt_range[2 * j + 1];
      const double q = std::uniform_real_distribution<double>(lo, hi)(rng);
      gd_->qpos[generated_->jnt_qposadr[j]] = q;
      id_->qpos[imported_->jnt_qposadr[i]] = q;
      ++matched;
    }
    mj_kinematics(generated_.get(), gd_.get());
    mj_kinematics(imported_.get(), id_.get());
    return matched;
  }
  Eigen::Isometry3d RootOf(const mjModel* m, const mjData* d) const {
    return BodyPose(d, mj_name2id(m, mjOBJ_BODY, "root_link"));
  }

  ModelPtr generated_, imported_;
  DataPtr gd_, id_;
};

TEST_F(IndependentImporters, MujocosUrdfImportMatchesTheGeneratedMjcfBodyByBody) {
  const mjModel* g = generated_.get();
  const mjModel* u = imported_.get();
  std::mt19937_64 rng(2026);
  for (int trial = 0; trial < 5; ++trial) {
    ASSERT_EQ(SetRandomPosture(rng), 32);
    const Eigen::Isometry3d Xg = RootOf(g, gd_.get()).inverse(), Xu = RootOf(u, id_.get()).inverse();
    int bodies = 0, frames = 0;
    for (int bu = 1; bu < u->nbody; ++bu) {
      const char* name = mj_id2name(u, mjOBJ_BODY, bu);
      const int bg = mj_name2id(g, mjOBJ_BODY, name);
      if (bg < 0) {
        // a massless frame link (sensor, DH and sole frames, the IMU): a site in the MJCF
        const int s = mj_name2id(g, mjOBJ_SITE, name);
        ASSERT_GE(s, 0) << "URDF link " << name << " is neither a body nor a site of the MJCF";
        EXPECT_EQ(u->body_mass[bu], 0.0) << name;
        const Eigen::Isometry3d a = Xg * SitePose(gd_.get(), s), b = Xu * BodyPose(id_.get(), bu);
        EXPECT_LT((a.translation() - b.translation()).norm(), kFrameTol) << name;
        EXPECT_LT((a.linear() - b.linear()).norm(), kFrameTol) << name;
        ++frames;
        continue;
      }
      ++bodies;
      const Eigen::Isometry3d a = Xg * BodyPose(gd_.get(), bg), b = Xu * BodyPose(id_.get(), bu);
      EXPECT_LT((a.translation() - b.translation()).norm(), kFrameTol) << name;
      EXPECT_LT((a.linear() - b.linear()).norm(), kFrameTol) << name;
      EXPECT_NEAR(g->body_mass[bg], u->body_mass[bu], 1e-12) << name;
      if (u->body_mass[bu] == 0) continue;
      const Eigen::Vector3d com_g = Xg * Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(gd_->xipos + 3 * bg));
      const Eigen::Vector3d com_u = Xu * Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(id_->xipos + 3 * bu));
      EXPECT_LT((com_g - com_u).norm(), kFrameTol) << name;
      const Eigen::Matrix3d Ig = Xg.linear() * WorldInertia(g, gd_.get(), bg) * Xg.linear().transpose();
      const Eigen::Matrix3d Iu = Xu.linear() * WorldInertia(u, id_.get(), bu) * Xu.linear().transpose();
      EXPECT_LT((Ig - Iu).norm(), kInertiaRelTol * Iu.norm()) << name;
    }
    EXPECT_EQ(bodies, 37);  // 46 URDF links: 37 bodies (35 with mass, 2 massless moving links) and 9 fixed frames
    EXPECT_EQ(frames, 9);
  }
}

TEST_F(IndependentImporters, MujocosUrdfImportHasTheSameJointAxesAnchorsAndLimits) {
  const mjModel* g = generated_.get();
  const mjModel* u = imported_.get();
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 5; ++trial) {
    ASSERT_EQ(SetRandomPosture(rng), 32);
    const Eigen::Isometry3d Xg = RootOf(g, gd_.get()).inverse(), Xu = RootOf(u, id_.get()).inverse();
    for (int j = 0; j < g->njnt; ++j) {
      const char* name = mj_id2name(g, mjOBJ_JOINT, j);
      const int i = mj_name2id(u, mjOBJ_JOINT, name);
      ASSERT_GE(i, 0) << name;
      EXPECT_EQ(u->jnt_type[i], mjJNT_HINGE) << name;
      EXPECT_STREQ(mj_id2name(u, mjOBJ_BODY, u->jnt_bodyid[i]), mj_id2name(g, mjOBJ_BODY, g->jnt_bodyid[j])) << name;
      const Eigen::Vector3d axis_g =
          Xg.linear() * Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(gd_->xaxis + 3 * j));
      const Eigen::Vector3d axis_u =
          Xu.linear() * Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(id_->xaxis + 3 * i));
      EXPECT_LT((axis_g - axis_u).norm(), kFrameTol) << name;
      const Eigen::Vector3d anchor_g = Xg * Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(gd_->xanchor + 3 * j));
      const Eigen::Vector3d anchor_u = Xu * Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(id_->xanchor + 3 * i));
      EXPECT_LT((anchor_g - anchor_u).norm(), kFrameTol) << name;
      EXPECT_NEAR(g->jnt_range[2 * j], u->jnt_range[2 * i], kFrameTol) << name;
      EXPECT_NEAR(g->jnt_range[2 * j + 1], u->jnt_range[2 * i + 1], kFrameTol) << name;
    }
  }
  EXPECT_EQ(g->njnt, 32);
  EXPECT_EQ(u->njnt, 32);
  EXPECT_NEAR(mj_getTotalmass(g), mj_getTotalmass(u), 1e-12);
}

// KDL's tree of the URDF (kdl_parser over urdfdom) against the generated MJCF: every segment's
// pose at random joint angles, and the fixed-base inverse dynamics at random q, dq, ddq.
// mj_rne leaves out armature (it lives in qM only) and kdl_parser sets no joint inertia, so both
// are plain rigid-body Newton-Euler on the links' masses, COMs and inertias.
TEST_F(IndependentImporters, KdlTreeOfTheUrdfMatchesTheGeneratedMjcf) {
  const urdf::ModelInterfaceSharedPtr urdf_model = urdf::parseURDFFile(kUrdf);
  ASSERT_TRUE(urdf_model) << kUrdf;
  KDL::Tree tree;
  ASSERT_TRUE(kdl_parser::treeFromUrdfModel(*urdf_model, tree));
  ASSERT_EQ(tree.getNrOfJoints(), 32u);
  ASSERT_EQ(tree.getRootSegment()->first, "root_link");
  const mjModel* g = generated_.get();
  mjData* d = gd_.get();
  // joint name -> KDL q index
  std::map<std::string, int> qnr;
  for (const auto& [name, element] : tree.getSegments()) {
    const KDL::Segment& s = GetTreeElementSegment(element);
    if (s.getJoint().getType() != KDL::Joint::Fixed) qnr[s.getJoint().getName()] = GetTreeElementQNr(element);
  }
  ASSERT_EQ(qnr.size(), 32u);
  const int root = mj_name2id(g, mjOBJ_BODY, "root_link");
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  KDL::TreeFkSolverPos_recursive fk(tree);
  double worst_torque = 0, largest_torque = 0;
  for (int trial = 0; trial < 5; ++trial) {
    KDL::JntArray q(32), dq(32), ddq(32), tau(32);
    for (int j = 0; j < g->njnt; ++j) {
      const int k = qnr.at(mj_id2name(g, mjOBJ_JOINT, j));
      q(k) = d->qpos[g->jnt_qposadr[j]] =
          g->jnt_range[2 * j] + (u(rng) + 1) / 2 * (g->jnt_range[2 * j + 1] - g->jnt_range[2 * j]);
      dq(k) = d->qvel[g->jnt_dofadr[j]] = 2 * u(rng);
      ddq(k) = d->qacc[g->jnt_dofadr[j]] = 20 * u(rng);
    }
    mj_kinematics(g, d);
    mj_comPos(g, d);
    mj_comVel(g, d);
    const Eigen::Isometry3d X_root_world = BodyPose(d, root).inverse();
    int segments = 0;
    for (const auto& [name, element] : tree.getSegments()) {
      KDL::Frame F;
      ASSERT_GE(fk.JntToCart(q, F, name), 0) << name;
      const int b = mj_name2id(g, mjOBJ_BODY, name.c_str()), s = mj_name2id(g, mjOBJ_SITE, name.c_str());
      ASSERT_TRUE(b >= 0 || s >= 0) << "KDL segment " << name << " is not in the MJCF";
      const Eigen::Isometry3d X = X_root_world * (b >= 0 ? BodyPose(d, b) : SitePose(d, s));
      for (int r = 0; r < 3; ++r) {
        EXPECT_NEAR(F.p(r), X.translation()(r), kFrameTol) << name;
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(F.M(r, c), X.linear()(r, c), kFrameTol) << name;
      }
      ++segments;
    }
    EXPECT_EQ(segments, 46);
    std::vector<mjtNum> rne(g->nv);
    mj_rne(g, d, 1, rne.data());
    const Eigen::Vector3d gravity =
        X_root_world.linear() * Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(g->opt.gravity));
    KDL::TreeIdSolver_RNE id(tree, KDL::Vector(gravity.x(), gravity.y(), gravity.z()));
    ASSERT_EQ(id.CartToJnt(q, dq, ddq, KDL::WrenchMap(), tau), 0);
    for (int j = 0; j < g->njnt; ++j) {
      const double kdl_tau = tau(qnr.at(mj_id2name(g, mjOBJ_JOINT, j)));
      worst_torque = std::max(worst_torque, std::abs(kdl_tau - rne[g->jnt_dofadr[j]]));
      largest_torque = std::max(largest_torque, std::abs(kdl_tau));
    }
  }
  EXPECT_LT(worst_torque, 1e-9) << "N m";
  EXPECT_GT(largest_torque, 1.0);  // the state is not trivial
}

}  // namespace
}  // namespace forcesim
