// forcesim_render_picture: renders a scene at a keyframe to a PNG (the model's picture).
#include <CLI/CLI.hpp>
#include <iostream>

#include "sim/render/offscreen_renderer.h"
#include "sim/render/png_writer.h"
#include "sim/robot_layout.h"

int main(int argc, char** argv) {
  CLI::App app{"Render an MJCF scene at a keyframe off-screen (OSMesa) and write a PNG."};
  std::string scene, output, keyframe = "home";
  int width = 800, height = 600;
  forcesim::render::CameraSettings camera;
  app.add_option("scene", scene, "MJCF scene")->required()->check(CLI::ExistingFile);
  app.add_option("output", output, "PNG to write")->required();
  app.add_option("--keyframe", keyframe, "keyframe name (default: home)");
  app.add_option("--width", width, "pixels (even)");
  app.add_option("--height", height, "pixels (even)");
  app.add_option("--azimuth", camera.azimuth, "camera azimuth [deg]");
  app.add_option("--elevation", camera.elevation, "camera elevation [deg]");
  app.add_option("--distance", camera.distance, "camera distance [m]");
  CLI11_PARSE(app, argc, argv);
  try {
    const auto model = forcesim::sim::LoadMujocoModel(scene);
    forcesim::sim::MjDataPtr data(mj_makeData(model.get()));
    const int key = mj_name2id(model.get(), mjOBJ_KEY, keyframe.c_str());
    if (key < 0) throw forcesim::sim::SimError(scene + ": <keyframe>: unknown key '" + keyframe + "'");
    mj_resetDataKeyframe(model.get(), data.get(), key);
    mj_forward(model.get(), data.get());
    forcesim::render::OffscreenRenderer renderer(model.get(), width, height, camera);
    forcesim::render::WritePng(output, width, height, renderer.Render(data.get()).data());
    std::cout << "wrote " << output << "\n";
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
