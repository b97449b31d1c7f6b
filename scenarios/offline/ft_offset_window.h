// F/T offsets from a window of the log (offline --ft-offsets-window T0 T1, --window-contacts):
// a stretch in which the robot touches the world only at the declared links (a sole on the
// floor), nothing else, since a standing robot cannot calibrate as if nothing touched it. Each
// sensor is calibrated against the prediction from its side without declared contacts
// (estimator/estimation_loop.h); a first pass over the window finds the offsets, written as an
// --ft-offsets file, and the whole log is then estimated with them.
#pragma once

#include <string>
#include <vector>

#include "estimator/estimation_loop.h"
#include "scenarios/offline/offline_estimation.h"

namespace forcesim::scenarios::offline {

// The sub-graphs of the declared links; throws robot::InputError "--window-contacts: ..." for an
// unknown link.
std::vector<int> WindowContactSubgraphs(const estimator::EogModel& model, const std::vector<std::string>& links,
                                        const std::string& urdf);

// The estimator updates the window holds [from, to] s (log time from the first row) at `period`
// [s], checked against the log's span [0, duration]: throws robot::InputError
// "--ft-offsets-window: ..." for a window that is empty, reversed or outside the log.
int WindowSamples(double from, double to, double period, double duration);

// Writes the window's offsets as an --ft-offsets file (sensors not calibrated left out, with a
// comment saying why) and returns the summary's line about them.
std::string WriteWindowOffsets(const OfflineOptions& o, const estimator::EogModel& model,
                               const estimator::EstimationLoop& window_pass, const std::string& file);

}  // namespace forcesim::scenarios::offline
