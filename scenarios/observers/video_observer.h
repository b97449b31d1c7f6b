// Renders the run off-screen (OSMesa) into an MP4: one frame per 1/fps of simulated time, with
// the true contact forces and pushes (green), the estimated external forces (orange) and the
// contact points (red) drawn over the robot.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "scenarios/run_observer.h"
#include "sim/offscreen_renderer.h"
#include "sim/video_writer.h"

namespace forcesim::scenarios {

class VideoObserver : public RunObserver {
 public:
  VideoObserver(const Session& session, const std::string& output_dir);
  void OnTick(const Session& session) override;
  void Finish(const Session& session, RunSummary& summary) override;

 private:
  VideoSettings settings_;
  std::string path_;
  std::unique_ptr<sim::OffscreenRenderer> renderer_;
  std::unique_ptr<sim::VideoWriter> writer_;
  double next_frame_time_ = 0;
  std::chrono::steady_clock::duration render_wall_{};
  std::vector<sim::ArrowOverlay> arrows_;
  std::vector<sim::PointOverlay> points_;
};

}  // namespace forcesim::scenarios
