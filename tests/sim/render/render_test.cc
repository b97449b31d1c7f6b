// Off-screen rendering, MP4 and PNG output: the robot and the overlays appear where the camera
// projects them, rows come out top-down, and the files read back with FFmpeg and libpng.
#include <gtest/gtest.h>
#include <png.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "sim/render/offscreen_renderer.h"
#include "sim/render/png_writer.h"
#include "sim/render/video_writer.h"
#include "sim/robot_layout.h"
#include "tests/support/files.h"
#include "tests/support/video.h"

namespace forcesim::render {
namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 480;
// A pixel "differs" when one channel changes by more than this [0..255]; rendering is
// deterministic, so unchanged pixels differ by 0.
constexpr int kPixelThreshold = 30;

using Image = std::vector<uint8_t>;
using test_support::DecodedVideo;
using test_support::ReadVideo;

using test_support::Pixel;

double FocalLength(const mjModel* m) { return test_support::FocalLength(m, kHeight); }

Pixel Project(const mjModel* m, const CameraSettings& camera, const Eigen::Vector3d& p) {
  return test_support::Project(m, camera, kWidth, kHeight, p);
}

bool Differs(const Image& a, const Image& b, int x, int y) {
  const size_t i = (static_cast<size_t>(y) * kWidth + x) * 3;
  for (int c = 0; c < 3; ++c)
    if (std::abs(a[i + c] - b[i + c]) > kPixelThreshold) return true;
  return false;
}

struct Difference {
  int count = 0;
  double mean_x = 0, mean_y = 0;  // centroid of the differing pixels [pixels]
  int count_within = 0;           // of those, inside the region passed to Compare()
};

// `inside(x, y)` tells whether a pixel belongs to the expected region.
template <typename Region>
Difference Compare(const Image& a, const Image& b, Region inside) {
  Difference diff;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      if (!Differs(a, b, x, y)) continue;
      ++diff.count;
      diff.mean_x += x;
      diff.mean_y += y;
      if (inside(x, y)) ++diff.count_within;
    }
  }
  if (diff.count > 0) {
    diff.mean_x /= diff.count;
    diff.mean_y /= diff.count;
  }
  return diff;
}

// Distance [pixels] from (x, y) to the segment a-b.
double DistanceToSegment(double x, double y, const Pixel& a, const Pixel& b) {
  const Eigen::Vector2d p(x, y), pa(a.x, a.y), pb(b.x, b.y);
  const double t = std::clamp((p - pa).dot(pb - pa) / (pb - pa).squaredNorm(), 0.0, 1.0);
  return (p - (pa + t * (pb - pa))).norm();
}

// Number of bytes that differ; 0 for identical images of the same size.
size_t CountDifferentBytes(const Image& a, const Image& b) {
  if (a.size() != b.size()) return std::max(a.size(), b.size());
  size_t n = 0;
  for (size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
  return n;
}

// One scene and one 640x480 renderer for the whole suite: making an OSMesa context with the
// scene's 4096^2 shadow map and 1920x1080 multisampled buffer takes about a second.
class RenderTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    av_log_set_level(AV_LOG_ERROR);  // x264's statistics are not test output
    model_ = sim::LoadMujocoModel(std::string(FORCESIM_MODELS_DIR) + "/icub_mjcf/scene.xml").release();
    data_ = mj_makeData(model_);
    mj_resetDataKeyframe(model_, data_, 0);
    mj_forward(model_, data_);
    renderer_ = new OffscreenRenderer(model_, kWidth, kHeight);
    // Shadows fall on the floor far from what casts them; the projections below look for the
    // overlays near their own image (shadows have a test of their own).
    renderer_->SetShadows(false);
  }
  static void TearDownTestSuite() {
    delete renderer_;
    mj_deleteData(data_);
    mj_deleteModel(model_);
  }

  const mjModel* m() const { return model_; }
  const mjData* d() const { return data_; }
  OffscreenRenderer& renderer() { return *renderer_; }
  Eigen::Vector3d BodyPosition(const char* name) const {
    const int body = mj_name2id(model_, mjOBJ_BODY, name);
    EXPECT_GE(body, 0) << name;
    return Eigen::Map<const Eigen::Vector3d>(data_->xpos + 3 * body);
  }

  static mjModel* model_;
  static mjData* data_;
  static OffscreenRenderer* renderer_;
};

mjModel* RenderTest::model_ = nullptr;
mjData* RenderTest::data_ = nullptr;
OffscreenRenderer* RenderTest::renderer_ = nullptr;

TEST_F(RenderTest, ImageIsTopDownRgbWithTheRobotWhereTheCameraProjectsIt) {
  ASSERT_EQ(renderer().width(), kWidth);
  ASSERT_EQ(renderer().height(), kHeight);
  const Image scene = renderer().Render(d());
  ASSERT_EQ(scene.size(), static_cast<size_t>(kWidth) * kHeight * 3);

  // Not a blank buffer: the luminance spreads over the image.
  double sum = 0, sum2 = 0;
  for (size_t i = 0; i < scene.size(); i += 3) {
    const double lum = (scene[i] + scene[i + 1] + scene[i + 2]) / 3.0;
    sum += lum;
    sum2 += lum * lum;
  }
  const double n = kWidth * kHeight;
  EXPECT_GT(std::sqrt(sum2 / n - (sum / n) * (sum / n)), 15.0);

  // Hide the robot (its geoms to group 5, which is not shown) and render again.
  const int root = mj_name2id(m(), mjOBJ_BODY, "root_link");
  ASSERT_GE(root, 0);
  std::vector<int> robot_geoms;
  for (int g = 0; g < m()->ngeom; ++g)
    if (m()->body_rootid[m()->geom_bodyid[g]] == m()->body_rootid[root] && m()->geom_group[g] == 2)
      robot_geoms.push_back(g);
  ASSERT_GT(robot_geoms.size(), 20u);
  // The robot painted magenta, so that no part is as dark as the floor's checkers or the sky
  // behind it, with and without the robot: every part changes the image near its projection, and
  // nothing far from the robot changes.
  std::vector<int> materials;
  std::vector<float> colours;
  for (int g : robot_geoms) {
    materials.push_back(m()->geom_matid[g]);
    colours.insert(colours.end(), m()->geom_rgba + 4 * g, m()->geom_rgba + 4 * g + 4);
    model_->geom_matid[g] = -1;
    const float magenta[4] = {1, 0, 1, 1};
    std::copy(magenta, magenta + 4, model_->geom_rgba + 4 * g);
  }
  const Image with_robot = renderer().Render(d());
  for (size_t k = 0; k < robot_geoms.size(); ++k) {
    model_->geom_matid[robot_geoms[k]] = materials[k];
    std::copy(colours.begin() + 4 * k, colours.begin() + 4 * k + 4, model_->geom_rgba + 4 * robot_geoms[k]);
  }
  for (int g : robot_geoms) model_->geom_group[g] = 5;
  const Image without_robot = renderer().Render(d());
  for (int g : robot_geoms) model_->geom_group[g] = 2;
  EXPECT_EQ(Compare(renderer().Render(d()), scene, [](int, int) { return true; }).count, 0);  // restored
  double min_x = kWidth, max_x = 0, min_y = kHeight, max_y = 0;
  int geoms_checked = 0, geoms_seen = 0;
  for (int g : robot_geoms) {
    const Eigen::Vector3d center = Eigen::Map<const Eigen::Vector3d>(data_->geom_xpos + 3 * g);
    const Pixel p = Project(m(), {}, center);
    min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
    ++geoms_checked;
    const int x = static_cast<int>(std::lround(p.x)), y = static_cast<int>(std::lround(p.y));
    ASSERT_TRUE(x >= 2 && x < kWidth - 2 && y >= 2 && y < kHeight - 2) << mj_id2name(m(), mjOBJ_GEOM, g);
    bool seen = false;
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) seen = seen || Differs(with_robot, without_robot, x + dx, y + dy);
    geoms_seen += seen;
    if (!seen) ADD_FAILURE() << "not seen: " << mj_id2name(m(), mjOBJ_GEOM, g) << " at " << x << ", " << y;
  }
  ASSERT_GT(geoms_checked, 20);
  EXPECT_EQ(geoms_seen, geoms_checked);

  // 60 pixels of margin cover the geoms' extent around their centres.
  constexpr double kMargin = 60;
  const Difference diff = Compare(with_robot, without_robot, [&](int x, int y) {
    return x >= min_x - kMargin && x <= max_x + kMargin && y >= min_y - kMargin && y <= max_y + kMargin;
  });
  EXPECT_GT(diff.count, 10000);
  EXPECT_EQ(diff.count_within, diff.count);
}

TEST_F(RenderTest, ArrowAndPointOverlaysAppearAtTheirProjection) {
  const Image plain = renderer().Render(d());

  // 0.28 m up and outwards from the left hand, in front of the floor.
  ArrowOverlay arrow{BodyPosition("l_hand"), Eigen::Vector3d(0, 0.2, 0.2), {1, 0, 0, 1}};
  const Image with_arrow = renderer().Render(d(), {arrow});
  const Pixel tail = Project(m(), {}, arrow.from_world), tip = Project(m(), {}, arrow.from_world + arrow.vector_world);
  const double length = std::hypot(tip.x - tail.x, tip.y - tail.y);  // [pixels]
  ASSERT_GT(length, 80);
  constexpr double kCorridor = 12;  // [pixels] around the projected shaft: its radius plus the head's
  const Difference arrow_diff =
      Compare(plain, with_arrow, [&](int x, int y) { return DistanceToSegment(x, y, tail, tip) < kCorridor; });
  EXPECT_GT(arrow_diff.count, 500);
  // Most of the change is the arrow itself; the rest is its shadow.
  EXPECT_GT(arrow_diff.count_within, 0.95 * arrow_diff.count);
  EXPECT_NEAR(arrow_diff.mean_x, 0.5 * (tail.x + tip.x), 5);
  EXPECT_NEAR(arrow_diff.mean_y, 0.5 * (tail.y + tip.y), 5);
  // The drawn arrow ends at from + vector, not short of it nor beyond.
  double reach = 0;  // [pixels] along tail -> tip
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      if (!Differs(plain, with_arrow, x, y) || DistanceToSegment(x, y, tail, tip) >= kCorridor) continue;
      reach = std::max(reach, ((x - tail.x) * (tip.x - tail.x) + (y - tail.y) * (tip.y - tail.y)) / length);
    }
  }
  EXPECT_NEAR(reach, length, 4);
  // The arrow is red halfway.
  const int mid_x = static_cast<int>(std::lround(0.5 * (tail.x + tip.x)));
  const int mid_y = static_cast<int>(std::lround(0.5 * (tail.y + tip.y)));
  const uint8_t* mid = &with_arrow[(static_cast<size_t>(mid_y) * kWidth + mid_x) * 3];
  EXPECT_GT(mid[0], 100);
  EXPECT_GT(mid[0], 2 * mid[1]);
  EXPECT_GT(mid[0], 2 * mid[2]);

  // A 4 cm green sphere beside the head.
  PointOverlay point{BodyPosition("head") + Eigen::Vector3d(0, 0.25, 0), {0, 1, 0, 1}, 0.04};
  const Image with_point = renderer().Render(d(), {}, {point});
  const Pixel centre = Project(m(), {}, point.position_world);
  const double radius = FocalLength(m()) * point.radius / centre.depth;  // [pixels]
  const Difference point_diff =
      Compare(plain, with_point, [&](int x, int y) { return std::hypot(x - centre.x, y - centre.y) < radius + 3; });
  EXPECT_NEAR(point_diff.count, M_PI * radius * radius, 0.15 * M_PI * radius * radius);
  EXPECT_EQ(point_diff.count_within, point_diff.count);
  EXPECT_NEAR(point_diff.mean_x, centre.x, 2);
  EXPECT_NEAR(point_diff.mean_y, centre.y, 2);

  // Degenerate overlays are skipped rather than drawn as garbage.
  ArrowOverlay zero{BodyPosition("r_hand"), Eigen::Vector3d::Zero(), {1, 0, 0, 1}};
  ArrowOverlay nan{Eigen::Vector3d::Constant(NAN), Eigen::Vector3d(0, 0, 1), {1, 0, 0, 1}};
  EXPECT_EQ(CountDifferentBytes(renderer().Render(d(), {zero, nan}), plain), 0u);
}

TEST_F(RenderTest, ShadowsDarkenTheFloorBelowTheRobot) {
  const Image flat = renderer().Render(d());
  renderer().SetShadows(true);
  const Image shadowed = renderer().Render(d());
  renderer().SetShadows(false);
  // Shadows only darken (on the floor and on the robot itself).
  long darker = 0, lighter = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const size_t i = (static_cast<size_t>(y) * kWidth + x) * 3;
      const int before = flat[i] + flat[i + 1] + flat[i + 2], after = shadowed[i] + shadowed[i + 1] + shadowed[i + 2];
      if (after < before - 3 * kPixelThreshold) ++darker;
      if (after > before + 3 * kPixelThreshold) ++lighter;
    }
  EXPECT_GT(darker, 500);
  EXPECT_LT(lighter, darker / 20);
  EXPECT_EQ(Compare(renderer().Render(d()), flat, [](int, int) { return true; }).count, 0);  // off again
}

TEST_F(RenderTest, LabelIsDrawnInTheTopLeftCorner) {
  const Image plain = renderer().Render(d());
  const Image labelled = renderer().Render(d(), {}, {}, "t = 1.234 s");
  const Difference diff = Compare(plain, labelled, [](int x, int y) { return x < 320 && y < 80; });
  EXPECT_GT(diff.count, 100);
  EXPECT_EQ(diff.count_within, diff.count);
}

TEST_F(RenderTest, RenderersCanBeRecreatedAndCoexist) {
  constexpr int kSmallWidth = 160, kSmallHeight = 120;
  const CameraSettings side{30, -10, 2.0, {0, 0, 0.6}};
  Image first, first_side;
  {
    OffscreenRenderer renderer(m(), kSmallWidth, kSmallHeight);
    first = renderer.Render(d());
    ASSERT_EQ(first.size(), static_cast<size_t>(kSmallWidth) * kSmallHeight * 3);
    renderer.SetCamera(side);
    first_side = renderer.Render(d());
    EXPECT_GT(CountDifferentBytes(first_side, first), 10000u);
    // The same state and camera give the same image, whatever the previous camera was.
    renderer.SetCamera({});
    EXPECT_EQ(CountDifferentBytes(renderer.Render(d()), first), 0u);
  }
  // Created after the first one is gone, and three alive at once rendering in turn: each
  // makes its own context current.
  const Image large = renderer().Render(d());
  OffscreenRenderer a(m(), kSmallWidth, kSmallHeight), b(m(), kSmallWidth, kSmallHeight, side);
  EXPECT_EQ(CountDifferentBytes(a.Render(d()), first), 0u);
  EXPECT_EQ(CountDifferentBytes(b.Render(d()), first_side), 0u);
  EXPECT_EQ(CountDifferentBytes(renderer().Render(d()), large), 0u);
  EXPECT_EQ(CountDifferentBytes(a.Render(d()), first), 0u);
}

TEST_F(RenderTest, SizeBeyondTheOffscreenBufferThrowsNamingOffwidth) {
  ASSERT_EQ(m()->vis.global.offwidth, 1920);
  ASSERT_EQ(m()->vis.global.offheight, 1080);
  try {
    OffscreenRenderer renderer(m(), 1921, 1080);
    FAIL() << "expected SimError";
  } catch (const sim::SimError& e) {
    EXPECT_NE(std::string(e.what()).find("offwidth"), std::string::npos) << e.what();
  }
  EXPECT_THROW(OffscreenRenderer(m(), 1920, 1081), sim::SimError);
  EXPECT_THROW(OffscreenRenderer(m(), 0, 480), sim::SimError);
}

TEST_F(RenderTest, VideoWriterWritesAnMp4ThatReadsBack) {
  const std::string path = test_support::TestTempDir() + "render_test.mp4";
  std::remove(path.c_str());
  Image first;
  {
    VideoWriter writer(path, kWidth, kHeight, 25);
    EXPECT_FALSE(writer.encoder_name().empty());
    for (int i = 0; i < 20; ++i) {
      const ArrowOverlay arrow{BodyPosition("l_hand"), Eigen::Vector3d(0, 0.01 * i, 0.01 * i), {1, 0, 0, 1}};
      const Image& image = renderer().Render(d(), {arrow}, {}, "frame " + std::to_string(i));
      if (i == 0) first = image;
      writer.AddFrame(image.data());
    }
    EXPECT_EQ(writer.frames_written(), 20);
    writer.Close();
    writer.Close();  // a second Close does nothing
    EXPECT_THROW(writer.AddFrame(first.data()), sim::SimError);
  }

  const DecodedVideo video = ReadVideo(path);
  std::remove(path.c_str());
  EXPECT_EQ(video.streams, 1);
  EXPECT_EQ(video.video_streams, 1);
  EXPECT_EQ(video.width, kWidth);
  EXPECT_EQ(video.height, kHeight);
  EXPECT_EQ(video.packets, 20);
  EXPECT_EQ(video.frames, 20);
  EXPECT_NEAR(video.frame_rate, 25, 1e-6);
  EXPECT_NEAR(video.duration, 20 / 25.0, 0.001);  // [s]
  // Lossy yuv420p: the first frame matches its source within a few levels on average (1.5 with
  // libx264 at crf 20), so the colours survive the RGB -> BT.601 conversion and rows stay top-down.
  ASSERT_EQ(video.frame.size(), first.size());
  double error = 0;
  for (size_t i = 0; i < first.size(); ++i) error += std::abs(video.frame[i] - first[i]);
  EXPECT_LT(error / first.size(), 3.0);
}

TEST(VideoWriter, RejectsOddSizesAndUnwritablePaths) {
  const std::string path = test_support::TestTempDir() + "odd.mp4";
  try {
    VideoWriter writer(path, 641, 480, 25);
    FAIL() << "expected SimError";
  } catch (const sim::SimError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("even"), std::string::npos) << e.what();
  }
  EXPECT_THROW(VideoWriter(path, 640, 480, 0), sim::SimError);
  EXPECT_THROW(VideoWriter(path, 640, 480, NAN), sim::SimError);
  const std::string unwritable = "/nonexistent-forcesim-dir/video.mp4";
  try {
    VideoWriter writer(unwritable, 640, 480, 25);
    FAIL() << "expected SimError";
  } catch (const sim::SimError& e) {
    EXPECT_NE(std::string(e.what()).find(unwritable), std::string::npos) << e.what();
  }
}

TEST(VideoWriter, DestructorFinishesAnUnclosedFile) {
  const std::string path = test_support::TestTempDir() + "unclosed.mp4";
  std::remove(path.c_str());
  {
    const Image grey(64 * 48 * 3, 128);
    VideoWriter writer(path, 64, 48, 10);
    for (int i = 0; i < 3; ++i) writer.AddFrame(grey.data());
  }
  const DecodedVideo video = ReadVideo(path);
  std::remove(path.c_str());
  EXPECT_EQ(video.width, 64);
  EXPECT_EQ(video.height, 48);
  EXPECT_EQ(video.frames, 3);
  EXPECT_NEAR(video.duration, 0.3, 0.001);  // [s]
}

TEST_F(RenderTest, PngReadsBackPixelForPixel) {
  const Image image = renderer().Render(d(), {}, {}, "png");
  const std::string path = test_support::TestTempDir() + "render_test.png";
  WritePng(path, kWidth, kHeight, image.data());

  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  ASSERT_TRUE(png_image_begin_read_from_file(&png, path.c_str())) << png.message;
  EXPECT_EQ(png.width, static_cast<png_uint_32>(kWidth));
  EXPECT_EQ(png.height, static_cast<png_uint_32>(kHeight));
  png.format = PNG_FORMAT_RGB;
  Image read(PNG_IMAGE_SIZE(png));
  ASSERT_TRUE(png_image_finish_read(&png, nullptr, read.data(), 0, nullptr)) << png.message;
  std::remove(path.c_str());
  ASSERT_EQ(read.size(), image.size());
  // Corners and centre, then everything: PNG is lossless.
  for (size_t i :
       {size_t{0}, size_t{3 * (kWidth - 1)}, size_t{3 * (kWidth * (kHeight / 2) + kWidth / 2)}, image.size() - 3})
    for (size_t c = 0; c < 3; ++c) EXPECT_EQ(read[i + c], image[i + c]) << "byte " << i + c;
  EXPECT_EQ(CountDifferentBytes(read, image), 0u);

  EXPECT_THROW(WritePng(path, 0, kHeight, image.data()), sim::SimError);
  const std::string unwritable = "/nonexistent-forcesim-dir/image.png";
  try {
    WritePng(unwritable, kWidth, kHeight, image.data());
    FAIL() << "expected SimError";
  } catch (const sim::SimError& e) {
    EXPECT_NE(std::string(e.what()).find(unwritable), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace forcesim::render