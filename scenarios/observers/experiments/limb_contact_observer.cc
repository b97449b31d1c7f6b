#include "scenarios/observers/experiments/limb_contact_observer.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "scenarios/observers/grading/grading_observer.h"
#include "scenarios/observers/plots/run_plots.h"

namespace forcesim::scenarios::experiments {

namespace {
double RmsOrNan(double sum_sq, long n) { return n > 0 ? std::sqrt(sum_sq / static_cast<double>(n)) : std::nan(""); }
}  // namespace

double LimbContactObserver::SubgraphGrade::TrueForceRms() const {
  return RmsOrNan(true_force_sum_sq, graded_one + graded_several);
}
double LimbContactObserver::SubgraphGrade::OneContactErrorRms() const {
  return RmsOrNan(one_contact_error_sum_sq, graded_one);
}
double LimbContactObserver::SubgraphGrade::SettledErrorRms() const {
  return RmsOrNan(settled_error_sum_sq, settled_count);
}
double LimbContactObserver::SubgraphGrade::ResultantErrorRms() const {
  return RmsOrNan(resultant_error_sum_sq, graded_several);
}
double LimbContactObserver::SubgraphGrade::PerContactErrorRms() const {
  return RmsOrNan(per_contact_error_sum_sq, per_contact_count);
}

LimbContactObserver::LimbContactObserver(const session::Session& session, const std::string& output_dir, bool plots,
                                         plots::GnuplotJobs* jobs, recording::RunLog* log)
    : output_dir_(output_dir), plots_(plots && !output_dir.empty()), jobs_(jobs) {
  const estimator::EogModel& model = session.estimator_model();
  const size_t n = model.subgraphs().size();
  true_touched_.assign(n, 0);
  previous_contacts_.assign(n, -1);
  last_change_time_.assign(n, 0.0);
  true_force_.assign(n, Eigen::Vector3d::Zero());
  estimated_force_.assign(n, Eigen::Vector3d::Zero());
  grades_.assign(n, SubgraphGrade{});
  if (!output_dir_.empty()) {
    std::vector<std::string> columns{"time [s]"};
    for (const auto& g : model.subgraphs()) {
      const std::string& name = g.default_link;
      columns.push_back("contacts." + name);
      columns.push_back("true_contacts." + name);
      for (const char* axis : {"x", "y", "z"}) columns.push_back("force_true." + name + "." + axis + " [N] {world}");
      for (const char* axis : {"x", "y", "z"}) columns.push_back("force_hat." + name + "." + axis + " [N] {world}");
    }
    csv_ = log ? log->Table("limb_contacts", columns, plots_)
               : std::make_unique<recording::CsvWriter>(output_dir_ + "/limb_contacts.csv", columns);
    csv_file_ = !log || log->csv() || plots_;
  }
}

void LimbContactObserver::OnTick(const session::Session& session) {
  const sim::TruthFrame& truth = session.truth();
  if (!session.estimated_this_tick() || truth.time < grading::GradingStart(session)) return;
  const estimator::EogData& estimate = session.estimator().data();
  const session::SimEstimatorMap& map = session.estimator_map();
  const std::vector<Eigen::Matrix3d>& R_world_link = truth.link_rotation_world;  // for grading only

  // The truth: the force on each sub-graph from outside, summed over its touched links.
  std::fill(true_touched_.begin(), true_touched_.end(), 0);
  for (auto& f : true_force_) f.setZero();
  for (size_t l = 0; l < truth.external.size(); ++l) {
    if (!truth.external[l].active) continue;
    ++true_touched_[map.subgraph_of_sim_link[l]];
    true_force_[map.subgraph_of_sim_link[l]] += truth.external[l].wrench_at_point_in_world.force;
  }

  for (size_t g = 0; g < grades_.size(); ++g) {
    const estimator::SubgraphEstimate& e = estimate.subgraphs[g];
    SubgraphGrade& grade = grades_[g];
    const int contacts = e.contact ? e.num_contacts : 0;
    estimated_force_[g].setConstant(std::nan(""));
    if (previous_contacts_[g] == 0 && contacts > 0) ++grade.onsets;
    if (previous_contacts_[g] != contacts) last_change_time_[g] = truth.time;
    previous_contacts_[g] = contacts;
    ++grade.updates_by_contacts[std::min(contacts, 2)];
    if (contacts == 0) continue;
    if (true_touched_[g] != contacts) {
      ++grade.skin_truth_mismatch;
      continue;
    }
    Eigen::Vector3d f_hat;
    if (!session::EstimatedExternalForceInWorld(e, map, R_world_link, f_hat))
      continue;  // a contact link without a body
    grade.true_force_sum_sq += true_force_[g].squaredNorm();
    estimated_force_[g] = f_hat;
    if (contacts == 1) {
      ++grade.graded_one;
      const double error_sq = (estimated_force_[g] - true_force_[g]).squaredNorm();
      grade.one_contact_error_sum_sq += error_sq;
      if (truth.time - last_change_time_[g] >= kSettleTime - 1e-9) {
        grade.settled_error_sum_sq += error_sq;
        ++grade.settled_count;
      }
      continue;
    }
    // Several contacts: the resultant is what the six equations determine; each force is not.
    for (const estimator::ContactForceEstimate& f : e.forces) {
      const int sim_link = map.sim_link_of_estimator_link[f.link];
      grade.per_contact_error_sum_sq +=
          (R_world_link[sim_link] * f.force_in_link - truth.external[sim_link].wrench_at_point_in_world.force)
              .squaredNorm();
      ++grade.per_contact_count;
    }
    ++grade.graded_several;
    grade.resultant_error_sum_sq += (f_hat - true_force_[g]).squaredNorm();
    grade.rank_sum += e.rank;
    grade.residual_sum += e.residual_norm;
  }

  if (csv_) {
    csv_->Add(truth.time);
    for (size_t g = 0; g < grades_.size(); ++g) {
      const estimator::SubgraphEstimate& e = estimate.subgraphs[g];
      csv_->Add(static_cast<double>(e.contact ? e.num_contacts : 0)).Add(static_cast<double>(true_touched_[g]));
      for (int k = 0; k < 3; ++k) csv_->Add(true_touched_[g] > 0 ? true_force_[g](k) : std::nan(""));
      for (int k = 0; k < 3; ++k) csv_->Add(estimated_force_[g](k));
    }
    csv_->EndRow();
  }
}

void LimbContactObserver::Finish(const session::Session& session, observer::RunSummary& summary) {
  const estimator::EogModel& model = session.estimator_model();
  std::ostringstream out;
  out << "\nexternal force per sub-graph by the skin's contact count, estimate against the truth, world frame [N]\n"
         "(several contacts: the resultant, which the sub-graph's equations fix, and each contact's force, which they "
         "do not)\n";
  char line[320];
  std::snprintf(line, sizeof(line), "%-18s %8s %8s %8s %7s %9s %11s %11s %11s %11s %6s %10s %9s\n", "sub-graph",
                "0 [upd]", "1 [upd]", "2+ [upd]", "onsets", "|f| RMS", "1: err RMS", "1: settled", "2+: result",
                "2+: each", "rank", "residual", "mismatch");
  out << line;
  for (size_t g = 0; g < grades_.size(); ++g) {
    const SubgraphGrade& s = grades_[g];
    const long multi = s.updates_by_contacts[2], graded_multi = s.graded_several;
    std::snprintf(
        line, sizeof(line), "%-18s %8ld %8ld %8ld %7ld %9.3f %11.3f %11.3f %11.3f %11.3f %6.2f %10.3f %9ld\n",
        model.subgraphs()[g].default_link.c_str(), s.updates_by_contacts[0], s.updates_by_contacts[1], multi, s.onsets,
        s.TrueForceRms(), s.OneContactErrorRms(), s.SettledErrorRms(), s.ResultantErrorRms(), s.PerContactErrorRms(),
        graded_multi > 0 ? s.rank_sum / static_cast<double>(graded_multi) : std::nan(""),
        graded_multi > 0 ? s.residual_sum / static_cast<double>(graded_multi) : std::nan(""), s.skin_truth_mismatch);
    out << line;
    const std::string prefix = "limb_contacts." + model.subgraphs()[g].default_link + ".";
    summary.metrics.emplace_back(prefix + "onsets", static_cast<double>(s.onsets));
    summary.metrics.emplace_back(prefix + "updates_one_contact", static_cast<double>(s.updates_by_contacts[1]));
    summary.metrics.emplace_back(prefix + "updates_several_contacts", static_cast<double>(multi));
    summary.metrics.emplace_back(prefix + "true_force_rms", s.TrueForceRms());
    summary.metrics.emplace_back(prefix + "one_contact_error_rms", s.OneContactErrorRms());
    summary.metrics.emplace_back(prefix + "settled_error_rms", s.SettledErrorRms());
    summary.metrics.emplace_back(prefix + "resultant_error_rms", s.ResultantErrorRms());
    summary.metrics.emplace_back(prefix + "per_contact_error_rms", s.PerContactErrorRms());
  }
  out << "(updates: estimator updates graded; onsets: contacts made after none; settled: one-contact updates\n"
         " 50 ms or more after the contact count changed; mismatch: updates where the skin and the truth count\n"
         " different touched links, not graded)\n";
  summary.sections += out.str();
  if (csv_) {
    csv_->Close();
    csv_.reset();
    if (csv_file_) summary.files.push_back(output_dir_ + "/limb_contacts.csv");
    if (plots_) {
      std::vector<std::string> names;
      std::vector<int> touched;
      for (size_t g = 0; g < grades_.size(); ++g) {
        names.push_back(model.subgraphs()[g].default_link);
        if (grades_[g].updates_by_contacts[1] + grades_[g].updates_by_contacts[2] > 0)
          touched.push_back(static_cast<int>(g));
      }
      plots::WriteAndDraw(jobs_, "limb plots      ", summary,
                          [&] { return plots::WriteLimbContactPlots(output_dir_, names, touched); });
    }
  }
}

}  // namespace forcesim::scenarios::experiments