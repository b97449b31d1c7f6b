// Cost of the video path at 640x480 on the default scene at the home keyframe: frames/s of
// OffscreenRenderer::Render() (OSMesa, software) and of VideoWriter::AddFrame() (encode).
// items_per_second is frames/s.
#include <benchmark/benchmark.h>

extern "C" {
#include <libavutil/log.h>
}

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "models/robot_config/data_files.h"
#include "sim/render/offscreen_renderer.h"
#include "sim/render/video_writer.h"
#include "sim/robot_layout.h"

namespace {

using forcesim::render::ArrowOverlay;
using forcesim::render::OffscreenRenderer;
using forcesim::render::PointOverlay;
using forcesim::render::VideoWriter;
using forcesim::sim::MjDataPtr;
using forcesim::sim::MjModelPtr;

constexpr int kWidth = 640;
constexpr int kHeight = 480;

struct Scene {
  MjModelPtr model;
  MjDataPtr data;
};

Scene HomeScene() {
  Scene scene;
  scene.model = forcesim::sim::LoadMujocoModel(forcesim::robot::ModelsDirectory() + "/icub_mjcf/scene.xml");
  scene.data.reset(mj_makeData(scene.model.get()));
  const int home = mj_name2id(scene.model.get(), mjOBJ_KEY, "home");
  mj_resetDataKeyframe(scene.model.get(), scene.data.get(), home < 0 ? 0 : home);
  mj_forward(scene.model.get(), scene.data.get());
  return scene;
}

// range(0) = 0: the scene alone; 1: plus what a scenario video shows (4 arrows, 4 points, a label).
// range(1) = 1: with shadows (off in the scenarios' videos by default).
void BM_Render640x480(benchmark::State& state) {
  const Scene scene = HomeScene();
  OffscreenRenderer renderer(scene.model.get(), kWidth, kHeight);
  renderer.SetShadows(state.range(1) != 0);
  std::vector<ArrowOverlay> arrows;
  std::vector<PointOverlay> points;
  std::string label;
  if (state.range(0)) {
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector3d from(0.2, -0.3 + 0.2 * i, 0.75);
      arrows.push_back(ArrowOverlay{from, Eigen::Vector3d(0, 0, 0.2), {1, 0, 0, 1}});
      points.push_back(PointOverlay{from, {1, 1, 0, 1}});
    }
    label = "t = 1.234 s";
  }
  renderer.Render(scene.data.get(), arrows, points, label);  // first-call setup out of the timing
  for (auto _ : state) benchmark::DoNotOptimize(renderer.Render(scene.data.get(), arrows, points, label).data());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Render640x480)
    ->ArgNames({"overlays", "shadows"})
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({0, 1})
    ->Args({1, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Encoding only: 25 pre-rendered frames of a moving arm, cycled, so that the encoder sees
// motion rather than a still image.
void BM_VideoWriterAddFrame640x480(benchmark::State& state) {
  av_log_set_level(AV_LOG_ERROR);  // x264's statistics are not benchmark output
  Scene scene = HomeScene();
  std::vector<std::vector<uint8_t>> frames;
  {
    OffscreenRenderer renderer(scene.model.get(), kWidth, kHeight);
    const int joint = mj_name2id(scene.model.get(), mjOBJ_JOINT, "l_shoulder_pitch");
    const int adr = joint < 0 ? 0 : scene.model->jnt_qposadr[joint];
    const double home = scene.data->qpos[adr];
    for (int i = 0; i < 25; ++i) {
      scene.data->qpos[adr] = home - 0.5 * std::sin(2 * M_PI * i / 25.0);  // [rad]
      mj_forward(scene.model.get(), scene.data.get());
      frames.push_back(renderer.Render(scene.data.get()));
    }
  }
  const std::string path = (std::filesystem::temp_directory_path() / "forcesim_render_benchmark.mp4").string();
  VideoWriter writer(path, kWidth, kHeight, 25);
  state.SetLabel(writer.encoder_name());
  size_t i = 0;
  for (auto _ : state) writer.AddFrame(frames[i++ % frames.size()].data());
  // The encoder's look-ahead is flushed outside the timing; it is a few frames out of many.
  writer.Close();
  std::remove(path.c_str());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_VideoWriterAddFrame640x480)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
