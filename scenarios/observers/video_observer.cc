#include "scenarios/observers/video_observer.h"

#include <iomanip>
#include <sstream>

extern "C" {
#include <libavutil/log.h>
}

#include "scenarios/video_overlays.h"

namespace forcesim::scenarios {

VideoObserver::VideoObserver(const Session& session, const std::string& output_dir)
    : settings_(session.scenario().output.video), path_(output_dir + "/video.mp4") {
  sim::CameraSettings camera;
  camera.azimuth = settings_.camera_azimuth;
  camera.elevation = settings_.camera_elevation;
  camera.distance = settings_.camera_distance;
  camera.lookat = settings_.camera_lookat;
  av_log_set_level(AV_LOG_ERROR);  // keep the encoder's statistics off the console
  renderer_ = std::make_unique<sim::OffscreenRenderer>(session.simulator(), settings_.width, settings_.height, camera);
  renderer_->SetTransparentBodies(settings_.transparent_robot);
  writer_ = std::make_unique<sim::VideoWriter>(path_, settings_.width, settings_.height, settings_.fps);
}

void VideoObserver::OnTick(const Session& session) {
  const sim::TruthFrame& truth = session.truth();
  if (truth.time + 1e-9 < next_frame_time_) return;
  next_frame_time_ += 1.0 / settings_.fps;
  const auto start = std::chrono::steady_clock::now();
  const bool estimates = session.has_estimator();
  BuildForceOverlays(truth, session.layout(), estimates ? &session.estimator().data() : nullptr,
                     estimates ? &session.estimator_map() : nullptr, settings_.newtons_per_meter, arrows_, points_);
  std::ostringstream label;
  label << session.scenario().name << "  t = " << std::fixed << std::setprecision(2) << truth.time
        << " s  green: true force" << (estimates ? "  orange: estimated" : "");
  writer_->AddFrame(renderer_->Render(session.simulator(), arrows_, points_, label.str()).data());
  render_wall_ += std::chrono::steady_clock::now() - start;
}

void VideoObserver::Finish(const Session&, RunSummary& summary) {
  writer_->Close();
  summary.video_frames = writer_->frames_written();
  summary.render_wall_seconds = std::chrono::duration<double>(render_wall_).count();
  summary.files.push_back(path_);
  std::ostringstream line;
  line << std::fixed << std::setprecision(1) << "video           " << summary.video_frames << " frames, "
       << settings_.width << "x" << settings_.height << " at " << settings_.fps << " fps, rendered at "
       << summary.video_frames / std::max(summary.render_wall_seconds, 1e-9) << " frames/s\n";
  summary.header_lines += line.str();
}

}  // namespace forcesim::scenarios
