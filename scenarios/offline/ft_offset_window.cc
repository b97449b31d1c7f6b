#include "scenarios/offline/ft_offset_window.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "models/robot_config/input_error.h"
#include "models/robot_config/yaml_fields.h"

namespace forcesim::scenarios::offline {

std::vector<int> WindowContactSubgraphs(const estimator::EogModel& model, const std::vector<std::string>& links,
                                        const std::string& urdf) {
  std::vector<int> subgraphs;
  for (const std::string& link : links) {
    const int l = model.FindLink(link);
    if (l < 0) throw robot::InputError("--window-contacts: unknown link '" + link + "' in " + urdf);
    subgraphs.push_back(model.nodes()[model.link_frames()[l].node].subgraph);
  }
  return subgraphs;
}

int WindowSamples(double from, double to, double period, double duration) {
  if (!(from >= 0 && to >= from && to <= duration + 1e-9))
    throw robot::InputError("--ft-offsets-window: " + robot::NumberText(from) + " " + robot::NumberText(to) +
                            ": expected T0 <= T1 inside the log, which spans 0 to " + robot::NumberText(duration) +
                            " s (time from its first row)");
  return static_cast<int>(std::floor((to - from) / period + 1e-9)) + 1;
}

namespace {

std::string Triple(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s << std::setprecision(17) << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return s.str();
}

}  // namespace

std::string WriteWindowOffsets(const OfflineOptions& o, const estimator::EogModel& model,
                               const estimator::EstimationLoop& window_pass, const std::string& file) {
  using Side = estimator::EstimationLoop::CalibrationSide;
  const estimator::FtOffsetCalibration& c = *window_pass.ft_offset_calibration();
  std::string contacts;
  for (const std::string& link : o.window_contacts) contacts += (contacts.empty() ? "" : ", ") + link;
  if (contacts.empty()) contacts = "nothing";
  std::ofstream out(file);
  out << "# F/T offsets [N, N m], sensor frame, measured minus true, from the log's window "
      << robot::NumberText(o.ft_offset_window->first) << " to " << robot::NumberText(o.ft_offset_window->second)
      << " s (" << c.samples() << " estimator updates), touching the world at: " << contacts
      << ".\n# Written by offline --ft-offsets-window; give it to --ft-offsets to reuse it.\n";
  std::string not_calibrated;
  for (size_t i = 0; i < model.ft_sensors().size(); ++i) {
    const std::string& name = model.ft_sensors()[i].name;
    const Side side = window_pass.calibration_sides()[i];
    const int used = c.samples_used(static_cast<int>(i));
    if (side == Side::kNeither || used == 0) {
      const std::string why =
          side == Side::kNeither ? "declared contacts on both sides" : "its side touched throughout";
      out << "# " << name << ": not calibrated (" << why << ")\n";
      not_calibrated += "; " + name + " not calibrated (" + why + ")";
      continue;
    }
    out << name << ": {force: " << Triple(c.offsets()[i].force) << ", torque: " << Triple(c.offsets()[i].torque)
        << "}  # " << used << " samples, predicted from its "
        << (side == Side::kDistal ? "distal side (no contact there)" : "proximal side (its distal side touched)")
        << "\n";
  }
  return "F/T offsets from the window " + robot::NumberText(o.ft_offset_window->first) + " to " +
         robot::NumberText(o.ft_offset_window->second) + " s, touching the world at " + contacts + ": " + file +
         not_calibrated;
}

}  // namespace forcesim::scenarios::offline
