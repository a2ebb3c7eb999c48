#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "workcell/mujoco/handles.hpp"
#include "workcell/render/frame_recorder.hpp"
#include "workcell/render/renderer.hpp"
#include "workcell/sim/scene.hpp"

namespace {

using workcell::render::CameraSpec;
using workcell::render::FrameRecorder;
using workcell::render::OffscreenRenderer;
using workcell::render::RecorderOptions;
namespace fs = std::filesystem;

constexpr int kW = 160;
constexpr int kH = 120;
// the cube rests on the kit tray at the table centre (tray top z = 0.76, cube half height 0.025)
constexpr std::array<double, 3> kCubePos{0.0, 0.0, 0.785};

/// A scene without arms and one cube at the table centre, with forward kinematics done.
struct Fixture {
  workcell::sim::Scene scene;
  workcell::mujoco::DataPtr data;
  Fixture() {
    workcell::sim::SceneSpec spec;
    spec.parts.push_back({"cube", "cube1", kCubePos});
    scene = workcell::sim::buildScene(spec);
    data = workcell::mujoco::makeData(scene.model.get());
    mj_forward(scene.model.get(), data.get());
  }
  const mjModel* m() const { return scene.model.get(); }
  mjData* d() const { return data.get(); }
};

CameraSpec topDown() {
  CameraSpec cam;
  cam.free = true;
  cam.target = kCubePos;
  cam.position = {kCubePos[0], kCubePos[1], kCubePos[2] + 0.5};
  return cam;
}

double variance(const std::vector<unsigned char>& rgb) {
  double sum = 0, sum2 = 0;
  for (unsigned char c : rgb) {
    sum += c;
    sum2 += static_cast<double>(c) * c;
  }
  const double n = static_cast<double>(rgb.size());
  return sum2 / n - (sum / n) * (sum / n);
}

// chromaticity distance: lighting scales brightness, the colour ratio stays
double chromaDistance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  const double sa = a[0] + a[1] + a[2] + 1e-9, sb = b[0] + b[1] + b[2] + 1e-9;
  double dist = 0;
  for (std::size_t i = 0; i < 3; ++i) dist += std::pow(a[i] / sa - b[i] / sb, 2);
  return std::sqrt(dist);
}

fs::path scratchDir(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("workcell_render_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  return dir;
}

/// Reads a PNG's size with libpng's simplified API; false when the file is not a valid PNG.
bool readPngSize(const fs::path& path, int& width, int& height) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&image, path.c_str()) == 0) return false;
  image.format = PNG_FORMAT_RGB;
  std::vector<unsigned char> pixels(PNG_IMAGE_SIZE(image));
  if (png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr) == 0) return false;
  width = static_cast<int>(image.width);
  height = static_cast<int>(image.height);
  return true;
}

/// Sets PATH for the scope of the object.
struct ScopedPath {
  std::string saved;
  bool had;
  explicit ScopedPath(const std::string& value) {
    const char* old = std::getenv("PATH");
    had = old != nullptr;
    if (had) saved = old;
    ::setenv("PATH", value.c_str(), 1);
  }
  ~ScopedPath() {
    if (had) ::setenv("PATH", saved.c_str(), 1);
    else ::unsetenv("PATH");
  }
};

TEST(OffscreenRenderer, FrameHasSizeAndIsNotBlank) {
  Fixture f;
  OffscreenRenderer r(f.m(), kW, kH);
  EXPECT_EQ(r.width(), kW);
  EXPECT_EQ(r.height(), kH);
  std::vector<unsigned char> rgb;
  r.render(f.d(), rgb);
  ASSERT_EQ(rgb.size(), static_cast<std::size_t>(kW * kH * 3));
  EXPECT_GT(variance(rgb), 100.0);
}

TEST(OffscreenRenderer, CubeAppearsAtImageCentre) {
  Fixture f;
  OffscreenRenderer r(f.m(), kW, kH);
  r.setCamera(topDown());
  std::vector<unsigned char> rgb;
  r.render(f.d(), rgb);
  const std::size_t centre = (static_cast<std::size_t>(kH / 2) * kW + kW / 2) * 3;
  const std::array<double, 3> pixel{double(rgb[centre]), double(rgb[centre + 1]), double(rgb[centre + 2])};
  const std::array<double, 3> cube{0.2, 0.6, 0.85}, table{0.75, 0.7, 0.62}, tray{0.2, 0.55, 0.3};
  const double toCube = chromaDistance(pixel, cube);
  EXPECT_LT(toCube, chromaDistance(pixel, table)) << "centre pixel " << pixel[0] << " " << pixel[1] << " " << pixel[2];
  EXPECT_LT(toCube, chromaDistance(pixel, tray)) << "centre pixel " << pixel[0] << " " << pixel[1] << " " << pixel[2];
}

TEST(OffscreenRenderer, SameStateSameFrameMovedPartDifferentFrame) {
  Fixture f;
  OffscreenRenderer r(f.m(), kW, kH);
  r.setCamera(topDown());
  std::vector<unsigned char> a, b, c;
  r.render(f.d(), a);
  r.render(f.d(), b);
  EXPECT_EQ(a, b);
  const int joint = mj_name2id(f.m(), mjOBJ_JOINT, "cube1_joint");
  ASSERT_GE(joint, 0);
  f.d()->qpos[f.m()->jnt_qposadr[joint]] += 0.1;
  mj_forward(f.m(), f.d());
  r.render(f.d(), c);
  EXPECT_NE(a, c);
}

TEST(OffscreenRenderer, OverlayDrawsInTopLeft) {
  Fixture f;
  OffscreenRenderer r(f.m(), 320, 240);
  std::vector<unsigned char> plain, text;
  r.render(f.d(), plain);
  r.render(f.d(), text, "t = 1.00 s");
  int changedTop = 0, changedBottom = 0;
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < 320; ++x) {
      const std::size_t i = (static_cast<std::size_t>(y) * 320 + x) * 3;
      if (plain[i] != text[i] || plain[i + 1] != text[i + 1] || plain[i + 2] != text[i + 2])
        (y < 60 && x < 160 ? changedTop : changedBottom)++;
    }
  EXPECT_GT(changedTop, 0);
  EXPECT_EQ(changedBottom, 0);
}

TEST(OffscreenRenderer, WorksOnAnotherThread) {
  Fixture f;
  std::vector<unsigned char> rgb;
  std::string error;
  std::thread worker([&] {
    try {
      OffscreenRenderer r(f.m(), kW, kH);
      r.render(f.d(), rgb);
    } catch (const std::exception& e) {
      error = e.what();
    }
  });
  worker.join();
  EXPECT_EQ(error, "");
  EXPECT_GT(variance(rgb), 100.0);
}

TEST(OffscreenRenderer, UnknownCameraIsNamed) {
  Fixture f;
  OffscreenRenderer r(f.m(), kW, kH);
  try {
    r.setCamera(CameraSpec{"no_such_cam"});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_cam"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cam_human"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(r.setCamera(CameraSpec{"cam_left"}));
  RecorderOptions opt;
  opt.dir = scratchDir("badcam").string();
  opt.camera.name = "no_such_cam";
  EXPECT_THROW(FrameRecorder(f.m(), opt), std::invalid_argument);
}

TEST(OffscreenRenderer, BadSizeThrows) {
  Fixture f;
  EXPECT_THROW(OffscreenRenderer(f.m(), 0, 100), std::runtime_error);
  EXPECT_THROW(OffscreenRenderer(f.m(), 100, 5000), std::runtime_error);
}

TEST(ParseSize, AcceptsAndRejects) {
  using workcell::render::parseSize;
  EXPECT_EQ(parseSize("640x480"), (std::pair{640, 480}));
  EXPECT_EQ(parseSize("16x4096"), (std::pair{16, 4096}));
  for (const char* bad : {"", "640", "x480", "640x", "15x480", "640x4097", "abcxdef", "640x480x3", "-640x480",
                          "+640x480", " 640x480", "640 x480", "640x480 ", "6.4x480", "99999999999x480"})
    EXPECT_FALSE(parseSize(bad).has_value()) << bad;
}

TEST(WritePng, ThrowsNamingTheFile) {
  std::vector<unsigned char> rgb(16 * 16 * 3, 128);
  try {
    workcell::render::writePng("/nonexistent_dir/x.png", 16, 16, rgb);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dir/x.png"), std::string::npos);
  }
}

TEST(FrameRecorder, WritesOneFramePerTenthOfASecondPlusOne) {
  Fixture f;
  RecorderOptions opt;
  const fs::path dir = scratchDir("frames");
  opt.dir = dir.string();
  opt.width = kW;
  opt.height = kH;
  opt.fps = 10;
  opt.queue = 3;
  FrameRecorder rec(f.m(), opt);
  // simulate 1 s; the recorder sees the state after every physics step
  rec.offer(f.d(), f.d()->time, "t = 0");
  while (f.d()->time < 1.0 - 1e-9) {
    mj_step(f.m(), f.d());
    rec.offer(f.d(), f.d()->time, "t = " + std::to_string(f.d()->time));
  }
  rec.finish(f.d(), f.d()->time, "done");
  EXPECT_EQ(rec.framesWritten(), 11);
  for (int k = 0; k <= 10; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.png", k);
    int w = 0, h = 0;
    EXPECT_TRUE(readPngSize(dir / name, w, h)) << name;
    EXPECT_EQ(w, kW) << name;
    EXPECT_EQ(h, kH) << name;
  }
  EXPECT_FALSE(fs::exists(dir / "frame_000011.png"));
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 11u);
}

TEST(FrameRecorder, VideoWithoutFfmpegThrows) {
  Fixture f;
  const fs::path empty = scratchDir("emptypath");
  fs::create_directories(empty);
  ScopedPath path(empty.string());
  RecorderOptions opt;
  opt.dir = scratchDir("novideo").string();
  opt.video = (empty / "out.mp4").string();
  opt.width = -1;  // ffmpeg is reported before any other problem
  try {
    FrameRecorder rec(f.m(), opt);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "--video needs ffmpeg, which is not installed");
  }
}

TEST(FrameRecorder, WritesVideoWithFfmpeg) {
  if (!workcell::render::onPath("ffmpeg")) GTEST_SKIP() << "ffmpeg is not installed";
  Fixture f;
  RecorderOptions opt;
  const fs::path dir = scratchDir("video");
  opt.dir = dir.string();
  opt.video = (dir / "run.mp4").string();
  opt.width = kW;
  opt.height = kH;
  {
    FrameRecorder rec(f.m(), opt);
    while (f.d()->time < 0.5 - 1e-9) {
      mj_step(f.m(), f.d());
      rec.offer(f.d(), f.d()->time, "");
    }
    rec.finish(f.d(), f.d()->time, "");
    EXPECT_EQ(rec.framesWritten(), 6);
  }
  ASSERT_TRUE(fs::exists(opt.video));
  EXPECT_GT(fs::file_size(opt.video), 0u);
}

}  // namespace
