// Renders the run off-screen (OSMesa) into an MP4: one frame per 1/fps of simulated time, with
// the true contact forces and pushes (green), the estimated external forces (orange, beside the
// true ones), the contact points (red), a scale arrow and a legend drawn over the robot; with
// output.video.inset, a small plot (top right) of one sub-graph's external force, estimate and truth, over
// the last InsetPlot::kMaxPoints frames.
//
// Rendering runs on a thread of its own: at each frame time the simulation thread copies the
// scene (MuJoCo's mjv_updateScene, no OpenGL) into a free snapshot, queues it and goes on, while
// the render thread draws the queued ones in order with OpenGL and encodes them. The queue holds
// up to kMaxQueuedFrames (about a second of drawing): the simulation runs that far ahead of the
// video, so that its plots and CSV files are finished while the last frames are drawn, instead of
// after them. The renderer and the encoder live on the render thread; the frames come out in
// order, the same as drawn inline.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "scenarios/observers/run_observer.h"
#include "sim/render/offscreen_renderer.h"
#include "sim/render/video_writer.h"

namespace forcesim::scenarios::video {

class VideoObserver : public observer::RunObserver {
 public:
  // Snapshots made at most (about 1 MB each: MuJoCo's scene with room for 4000 geoms).
  static constexpr int kMaxQueuedFrames = 64;

  // Throws sim::SimError when the renderer or the encoder cannot be made (as they would inline).
  VideoObserver(const session::Session& session, const std::string& output_dir);
  ~VideoObserver() override;
  void OnTick(const session::Session& session) override;
  void Finish(const session::Session& session, observer::RunSummary& summary) override;

 private:
  std::unique_ptr<render::SceneSnapshot> MakeSnapshot(const session::Session& session) const;
  void RenderThread(const sim::Simulator* simulator);  // reads only the model
  void StopRenderThread();

  config::VideoSettings settings_;
  std::string path_;
  Eigen::Vector3d view_direction_;
  double next_frame_time_ = 0;
  std::vector<render::ArrowOverlay> arrows_;
  std::vector<render::PointOverlay> points_;
  char scale_label_[16] = {};
  // The inset's sub-graph (-1: no inset) and its history, one entry per frame, oldest first.
  int inset_subgraph_ = -1;
  int inset_points_ = 0;
  float inset_time_[render::InsetPlot::kMaxPoints] = {}, inset_estimate_[render::InsetPlot::kMaxPoints] = {},
        inset_truth_[render::InsetPlot::kMaxPoints] = {};

  // Every snapshot made, up to kMaxQueuedFrames: the simulation thread's (the render thread
  // sees only the pointers in free_ and queued_).
  std::vector<std::unique_ptr<render::SceneSnapshot>> snapshots_;

  // Shared with the render thread, under mutex_.
  std::mutex mutex_;
  std::condition_variable changed_;
  render::OffscreenRenderer* renderer_ = nullptr;  // owned by the render thread
  std::vector<render::SceneSnapshot*> free_;       // neither queued nor being filled or drawn
  std::deque<render::SceneSnapshot*> queued_;      // filled, oldest first
  bool started_ = false, stopping_ = false;
  std::exception_ptr failure_;  // the render thread's
  int frames_written_ = 0;
  double render_seconds_ = 0;  // the render thread's drawing and encoding time
  std::thread thread_;
};

}  // namespace forcesim::scenarios::video