#include "scenarios/observers/video/video_observer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>

extern "C" {
#include <libavutil/log.h>
}

#include "scenarios/observers/video/video_overlays.h"

namespace forcesim::scenarios::video {
namespace {

render::CameraSettings Camera(const config::VideoSettings& v, const Eigen::Vector3d& base_position) {
  render::CameraSettings camera;
  camera.azimuth = v.camera_azimuth;
  camera.elevation = v.camera_elevation;
  camera.distance = v.camera_distance;
  camera.lookat = v.camera_follow_base ? Eigen::Vector3d(base_position + v.camera_lookat) : v.camera_lookat;
  return camera;
}

}  // namespace

VideoObserver::VideoObserver(const session::Session& session, const std::string& output_dir)
    : settings_(session.scenario().output.video),
      path_(output_dir + "/video.mp4"),
      view_direction_(CameraForward(settings_.camera_azimuth, settings_.camera_elevation)) {
  av_log_set_level(AV_LOG_ERROR);  // keep the encoder's statistics off the console
  if (!settings_.inset_link.empty() && session.has_estimator())
    inset_subgraph_ = session.estimator_map().subgraph_of_sim_link[session.layout().FindLink(settings_.inset_link)];
  for (int k = 0; k < 2; ++k) {
    snapshots_.push_back(MakeSnapshot(session));
    free_.push_back(snapshots_.back().get());
  }
  thread_ = std::thread(&VideoObserver::RenderThread, this, &session.simulator());
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return started_ || failure_; });
  if (failure_) {
    lock.unlock();
    thread_.join();
    std::rethrow_exception(failure_);
  }
}

VideoObserver::~VideoObserver() { StopRenderThread(); }

std::unique_ptr<render::SceneSnapshot> VideoObserver::MakeSnapshot(const session::Session& session) const {
  auto snapshot = std::make_unique<render::SceneSnapshot>(session.simulator());
  if (inset_subgraph_ >= 0) {
    render::InsetPlot& inset = snapshot->inset;
    inset.enabled = true;
    inset.title = "|f| at " + settings_.inset_link + " [N]";
    inset.line_names[0] = "estimated";
    inset.line_names[1] = "true";
    const float orange[3] = {1.0f, 0.5f, 0.0f}, green[3] = {0.1f, 0.85f, 0.2f};  // the arrows' colours
    std::copy(orange, orange + 3, inset.line_rgb[0]);
    std::copy(green, green + 3, inset.line_rgb[1]);
  }
  return snapshot;
}

void VideoObserver::StopRenderThread() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void VideoObserver::RenderThread(const sim::Simulator* simulator) {
  // The OpenGL context and the encoder are made, used and freed on this thread.
  std::unique_ptr<render::OffscreenRenderer> renderer;
  std::unique_ptr<render::VideoWriter> writer;
  try {
    renderer = std::make_unique<render::OffscreenRenderer>(*simulator, settings_.width, settings_.height);
    renderer->SetTransparentBodies(settings_.transparent_robot);
    renderer->SetShadows(settings_.shadows);
    writer = std::make_unique<render::VideoWriter>(path_, settings_.width, settings_.height, settings_.fps);
  } catch (...) {
    std::lock_guard<std::mutex> lock(mutex_);
    failure_ = std::current_exception();
    changed_.notify_all();
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    renderer_ = renderer.get();
    started_ = true;
  }
  changed_.notify_all();
  while (true) {
    render::SceneSnapshot* snapshot = nullptr;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [&] { return !queued_.empty() || stopping_; });
      if (queued_.empty()) break;  // stopping, nothing left to draw
      snapshot = queued_.front();
      queued_.pop_front();
    }
    const auto start = std::chrono::steady_clock::now();
    try {
      writer->AddFrame(renderer->DrawScene(*snapshot).data());
    } catch (...) {
      std::unique_lock<std::mutex> lock(mutex_);
      failure_ = std::current_exception();
      free_.push_back(snapshot);
      changed_.notify_all();
      // The simulation thread may be filling a snapshot with the renderer's camera right now:
      // the renderer lives until it has seen the failure and asked this thread to stop.
      changed_.wait(lock, [&] { return stopping_; });
      break;
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      free_.push_back(snapshot);
      ++frames_written_;
      render_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    changed_.notify_all();
  }
  // stopping_ is set: the simulation thread no longer touches the renderer
  try {
    if (!failure_) writer->Close();
  } catch (...) {
    std::lock_guard<std::mutex> lock(mutex_);
    failure_ = std::current_exception();
  }
  std::lock_guard<std::mutex> lock(mutex_);
  renderer_ = nullptr;
  renderer.reset();  // its OpenGL context is current on this thread
}

void VideoObserver::OnTick(const session::Session& session) {
  const sim::TruthFrame& truth = session.truth();
  if (truth.time + 1e-9 < next_frame_time_) return;
  next_frame_time_ += 1.0 / settings_.fps;
  const bool estimates = session.has_estimator();
  BuildForceOverlays(truth, session.layout(), estimates ? &session.estimator().data() : nullptr,
                     estimates ? &session.estimator_map() : nullptr, settings_.newtons_per_meter, view_direction_,
                     arrows_, points_);
  const render::CameraSettings camera = Camera(settings_, truth.base_position_world);
  if (inset_subgraph_ >= 0) {
    // the sub-graph's external force: the truth summed over its touched links; the estimate where
    // the skin reported a contact (its contacts' resultant, turned with the truth's poses: display)
    Eigen::Vector3d f_true = Eigen::Vector3d::Zero();
    bool touched = false;
    for (size_t l = 0; l < truth.external.size(); ++l)
      if (truth.external[l].active && session.estimator_map().subgraph_of_sim_link[l] == inset_subgraph_) {
        f_true += truth.external[l].wrench_at_point_in_world.force;
        touched = true;
      }
    Eigen::Vector3d f_hat;
    const bool estimated =
        session::EstimatedExternalForceInWorld(session.estimator().data().subgraphs[inset_subgraph_],
                                               session.estimator_map(), truth.link_rotation_world, f_hat);
    if (inset_points_ == render::InsetPlot::kMaxPoints) {  // drop the oldest
      std::copy(inset_time_ + 1, inset_time_ + inset_points_, inset_time_);
      std::copy(inset_estimate_ + 1, inset_estimate_ + inset_points_, inset_estimate_);
      std::copy(inset_truth_ + 1, inset_truth_ + inset_points_, inset_truth_);
      --inset_points_;
    }
    inset_time_[inset_points_] = static_cast<float>(truth.time);
    inset_estimate_[inset_points_] = estimated ? static_cast<float>(f_hat.norm()) : std::nanf("");
    inset_truth_[inset_points_] = static_cast<float>(touched ? f_true.norm() : 0.0);
    ++inset_points_;
  }
  if (settings_.scale_bar) {
    // low and to the left of the camera's target, a quarter of a metre long at most
    const Eigen::Vector3d right = view_direction_.cross(Eigen::Vector3d::UnitZ()).normalized();
    const Eigen::Vector3d tail = camera.lookat + Eigen::Vector3d(0, 0, -0.45) - 0.5 * right;
    arrows_.push_back(ScaleArrow(settings_.newtons_per_meter, 0.25, tail, view_direction_, scale_label_));
  }

  std::unique_lock<std::mutex> lock(mutex_);
  if (free_.empty() && static_cast<int>(snapshots_.size()) < kMaxQueuedFrames) {
    lock.unlock();  // the render thread reads the snapshots it was given, never the vector
    snapshots_.push_back(MakeSnapshot(session));
    lock.lock();
    free_.push_back(snapshots_.back().get());
  }
  changed_.wait(lock, [&] { return !free_.empty() || failure_; });
  if (failure_) std::rethrow_exception(failure_);
  render::SceneSnapshot& snapshot = *free_.back();
  free_.pop_back();
  lock.unlock();                 // the snapshot is this thread's until it is queued
  renderer_->SetCamera(camera);  // the camera and options are read by UpdateScene only
  renderer_->UpdateScene(session.simulator(), arrows_, points_, snapshot);
  std::ostringstream label;
  label << session.scenario().name << "  t = " << std::fixed << std::setprecision(2) << truth.time << " s";
  snapshot.top_left = label.str();
  snapshot.bottom_left = std::string("green: true force   red: contact") + (estimates ? "   orange: estimated" : "") +
                         (settings_.scale_bar ? std::string("   grey: ") + scale_label_ : std::string());
  if (inset_subgraph_ >= 0) {
    render::InsetPlot& inset = snapshot.inset;
    inset.num_points = inset_points_;
    std::copy(inset_time_, inset_time_ + inset_points_, inset.x);
    std::copy(inset_estimate_, inset_estimate_ + inset_points_, inset.y[0]);
    std::copy(inset_truth_, inset_truth_ + inset_points_, inset.y[1]);
  }
  lock.lock();
  queued_.push_back(&snapshot);
  lock.unlock();
  changed_.notify_all();
}

void VideoObserver::Finish(const session::Session&, observer::RunSummary& summary) {
  StopRenderThread();  // draws what is filled, then closes the file
  if (failure_) std::rethrow_exception(failure_);
  summary.video_frames = frames_written_;
  summary.render_wall_seconds = render_seconds_;
  summary.files.push_back(path_);
  std::ostringstream line;
  line << std::fixed << std::setprecision(1) << "video           " << summary.video_frames << " frames, "
       << settings_.width << "x" << settings_.height << " at " << settings_.fps << " fps, drawn and encoded at "
       << summary.video_frames / std::max(summary.render_wall_seconds, 1e-9) << " frames/s on a render thread\n";
  summary.header_lines += line.str();
}

}  // namespace forcesim::scenarios::video