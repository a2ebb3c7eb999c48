#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

#include "workcell/bt/clock.hpp"
#include "workcell/exec/executor.hpp"
#include "workcell/episode/run.hpp"
#include "workcell/mujoco/handles.hpp"
#include "workcell/mujoco/scene_source.hpp"
#include "workcell/render/auto_camera.hpp"
#include "workcell/render/contact_sheet.hpp"
#include "workcell/render/frame_recorder.hpp"
#include "workcell/render/recorder_observer.hpp"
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

// ---------------------------------------------------------------------------------------------------
// auto camera, overlay modes, contact sheet

constexpr double kPi = std::numbers::pi;

/// The kitting cell: two arms on the -y edge, a person at the station on the +y side.
struct KittingCell {
  workcell::sim::Scene scene;
  workcell::mujoco::DataPtr data;
  int person = -1;
  KittingCell() {
    workcell::sim::SceneSpec spec;
    spec.arms.push_back({"left", {-0.45, -0.3, 0.75}, kPi / 2});
    spec.arms.push_back({"right", {0.45, -0.3, 0.75}, kPi / 2});
    spec.parts.push_back({"cube", "cube1", {0.6, 0.10, 0.785}});
    spec.humans.push_back({"ana", {0.0, 1.4, 0.0}, -kPi / 2});
    scene = workcell::sim::buildScene(spec);
    data = workcell::mujoco::makeData(scene.model.get());
    mj_forward(scene.model.get(), data.get());
    person = mj_name2id(scene.model.get(), mjOBJ_BODY, "ana");
  }
  const mjModel* m() const { return scene.model.get(); }
  mjData* d() const { return data.get(); }
  /// Stands the person's body (pelvis mocap) at floor point (x, y).
  void movePerson(double x, double y) {
    const int mocap = m()->body_mocapid[person];
    d()->mocap_pos[3 * mocap] = x;
    d()->mocap_pos[3 * mocap + 1] = y;
    mj_kinematics(m(), d());
  }
};

bool inImage(const std::optional<std::array<double, 2>>& px, int w, int h) {
  return px && (*px)[0] >= 0 && (*px)[0] <= w && (*px)[1] >= 0 && (*px)[1] <= h;
}

std::string where(const std::optional<std::array<double, 2>>& px) {
  return px ? std::to_string((*px)[0]) + ", " + std::to_string((*px)[1]) : std::string("behind the camera");
}

// Tests that a point projected by projectPoint is where MuJoCo draws it: the cube's centre pixel,
// seen obliquely, has the cube's colour.
TEST(AutoCamera, ProjectPointMatchesTheRenderedImage) {
  Fixture f;
  CameraSpec cam;
  cam.free = true;
  cam.position = {0.5, -0.4, 1.3};
  cam.target = {0.1, 0.05, 0.75};
  OffscreenRenderer r(f.m(), kW, kH);
  r.setCamera(cam);
  std::vector<unsigned char> rgb;
  r.render(f.d(), rgb);
  const auto px = workcell::render::projectPoint(cam, f.m()->vis.global.fovy, kW, kH, kCubePos);
  ASSERT_TRUE(inImage(px, kW, kH)) << where(px);
  const std::size_t i = (static_cast<std::size_t>((*px)[1]) * kW + static_cast<std::size_t>((*px)[0])) * 3;
  const std::array<double, 3> pixel{double(rgb[i]), double(rgb[i + 1]), double(rgb[i + 2])};
  const std::array<double, 3> cube{0.2, 0.6, 0.85}, table{0.75, 0.7, 0.62}, tray{0.2, 0.55, 0.3};
  EXPECT_LT(chromaDistance(pixel, cube), chromaDistance(pixel, table));
  EXPECT_LT(chromaDistance(pixel, cube), chromaDistance(pixel, tray));
}

// Tests that the auto camera sees every drawn geom of the kitting cell (arms, part, table, bins,
// tray) and the person from head to feet, at the station and wherever they walk round the table.
TEST(AutoCamera, FramesEveryGeomAndThePersonHeadToFeet) {
  KittingCell c;
  const double fovy = c.m()->vis.global.fovy;
  for (const auto& [w, h] : {std::pair{320, 240}, std::pair{640, 480}, std::pair{400, 400}}) {
    const CameraSpec cam = workcell::render::autoCamera(c.m(), c.d(), w, h);
    for (int g = 0; g < c.m()->ngeom; ++g) {
      if (c.m()->geom_type[g] == mjGEOM_PLANE || c.m()->geom_group[g] > 2) continue;
      const std::array<double, 3> at{c.d()->geom_xpos[3 * g], c.d()->geom_xpos[3 * g + 1], c.d()->geom_xpos[3 * g + 2]};
      const auto px = workcell::render::projectPoint(cam, fovy, w, h, at);
      EXPECT_TRUE(inImage(px, w, h)) << mj_id2name(c.m(), mjOBJ_GEOM, g) << " at " << where(px) << " in " << w << "x"
                                     << h;
    }
    // the station, the inspection spot, and 0.3 m off both table ends, the far side and a far corner:
    // head top and feet
    for (const auto& [x, y] : {std::pair{0.0, 1.4}, std::pair{-0.3, 0.75}, std::pair{-1.1, 0.0}, std::pair{1.1, 0.0},
                               std::pair{0.0, -0.7}, std::pair{1.1, -0.7}}) {
      const auto head = workcell::render::projectPoint(cam, fovy, w, h, {x, y, 1.75});
      const auto feet = workcell::render::projectPoint(cam, fovy, w, h, {x, y, 0.0});
      EXPECT_TRUE(inImage(head, w, h)) << "head at " << x << ", " << y << ": " << where(head);
      EXPECT_TRUE(inImage(feet, w, h)) << "feet at " << x << ", " << y << ": " << where(feet);
    }
  }
}

// Tests that a scene without arms or people still gets a view of every drawn geom (from -y).
TEST(AutoCamera, FramesABareScene) {
  Fixture f;
  const CameraSpec cam = workcell::render::autoCamera(f.m(), f.d(), kW, kH);
  EXPECT_LT(cam.position[1], 0);
  for (int g = 0; g < f.m()->ngeom; ++g) {
    if (f.m()->geom_type[g] == mjGEOM_PLANE || f.m()->geom_group[g] > 2) continue;
    const std::array<double, 3> at{f.d()->geom_xpos[3 * g], f.d()->geom_xpos[3 * g + 1], f.d()->geom_xpos[3 * g + 2]};
    const auto px = workcell::render::projectPoint(cam, f.m()->vis.global.fovy, kW, kH, at);
    EXPECT_TRUE(inImage(px, kW, kH)) << mj_id2name(f.m(), mjOBJ_GEOM, g) << " at " << where(px);
  }
}

// Tests that the auto camera looks from the person's side of the table, down at 30-40 degrees, so
// the arms on the other edge hide nothing.
TEST(AutoCamera, LooksDownFromThePeoplesSide) {
  KittingCell c;
  const CameraSpec cam = workcell::render::autoCamera(c.m(), c.d(), 320, 240);
  EXPECT_TRUE(cam.free);
  EXPECT_GT(cam.position[1], 0.4) << "the table's +y edge, where the person works";
  const double dx = cam.target[0] - cam.position[0], dy = cam.target[1] - cam.position[1];
  const double down = std::atan2(cam.position[2] - cam.target[2], std::hypot(dx, dy)) * 180 / kPi;
  EXPECT_GE(down, 30);
  EXPECT_LE(down, 40);
  // the same scene gives the same camera
  const CameraSpec again = workcell::render::autoCamera(c.m(), c.d(), 320, 240);
  EXPECT_EQ(cam.position, again.position);
  EXPECT_EQ(cam.target, again.target);
}

// Tests that the person is drawn in the auto view: moving them out of the cell changes the image.
TEST(AutoCamera, ThePersonIsDrawnInTheFrame) {
  KittingCell c;
  const CameraSpec cam = workcell::render::autoCamera(c.m(), c.d(), 320, 240);
  OffscreenRenderer r(c.m(), 320, 240);
  r.setCamera(cam);
  std::vector<unsigned char> with, without;
  r.render(c.d(), with);
  c.movePerson(30, 30);
  r.render(c.d(), without);
  EXPECT_NE(with, without);
}

/// The bounding box of the pixels that differ between two images, as a share of the image; box gets
/// its left, top, right and bottom pixel.
double changedShare(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b, int w, int h,
                    std::array<int, 4>* box = nullptr) {
  int x0 = w, y0 = h, x1 = -1, y1 = -1;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = (static_cast<std::size_t>(y) * w + x) * 3;
      if (a[i] == b[i] && a[i + 1] == b[i + 1] && a[i + 2] == b[i + 2]) continue;
      x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
    }
  if (box != nullptr) *box = {x0, y0, x1, y1};
  if (x1 < 0) return 0;
  return static_cast<double>((x1 - x0 + 1) * (y1 - y0 + 1)) / (w * h);
}

const std::string kActivity = "left: stage_weight\nright: kit_cube\nana: place_cap\n";

// Tests that at 320x240 the compact and the full overlay, for three busy workers, cover at most 15%
// of the frame (the box round all pixels they change).
TEST(Overlay, TakesAtMostFifteenPercentOf320x240) {
  Fixture f;
  OffscreenRenderer r(f.m(), 320, 240);
  std::vector<unsigned char> plain, compact, full;
  r.render(f.d(), plain);
  r.render(f.d(), compact, workcell::render::compactOverlay(123.4, kActivity));
  r.render(f.d(), full, workcell::render::fullOverlay(123.4, kActivity));
  std::array<int, 4> cbox{}, fbox{};
  const double compactShare = changedShare(plain, compact, 320, 240, &cbox);
  const double fullShare = changedShare(plain, full, 320, 240, &fbox);
  EXPECT_GT(compactShare, 0);
  EXPECT_LE(compactShare, 0.15) << cbox[0] << " " << cbox[1] << " " << cbox[2] << " " << cbox[3];
  EXPECT_GT(fullShare, 0);
  EXPECT_LE(fullShare, 0.15) << fbox[0] << " " << fbox[1] << " " << fbox[2] << " " << fbox[3];
  std::printf("overlay share of 320x240: compact %.1f%%, full %.1f%%\n", 100 * compactShare, 100 * fullShare);
}

// Tests that the overlay's font grows with the image: its share of a 640x480 frame stays about that of
// a 320x240 one instead of a quarter of it.
TEST(Overlay, ScalesWithTheImage) {
  Fixture f;
  std::array<double, 2> share{};
  for (std::size_t k = 0; k < 2; ++k) {
    const int w = k == 0 ? 320 : 640, h = k == 0 ? 240 : 480;
    OffscreenRenderer r(f.m(), w, h);
    std::vector<unsigned char> plain, text;
    r.render(f.d(), plain);
    r.render(f.d(), text, workcell::render::fullOverlay(12.3, kActivity));
    share[k] = changedShare(plain, text, w, h);
  }
  // a font of fixed pixel size would cover about a quarter of the share at four times the pixels
  EXPECT_GT(share[1], 0.45 * share[0]);
  EXPECT_LT(share[1], 1.6 * share[0]);
}

// Tests that the compact overlay is the time and the busy workers on one line, idle ones left out.
TEST(Overlay, CompactLeavesOutIdleWorkers) {
  EXPECT_EQ(workcell::render::compactOverlay(12.34, "left: kit_box\nright: idle\nana: inspect\n"),
            "12.3 s  left: kit_box  ana: inspect");
  EXPECT_EQ(workcell::render::compactOverlay(0, "left: idle\n"), "0.0 s");
  EXPECT_EQ(workcell::render::fullOverlay(1, "left: idle\nana: inspect\n"), "t = 1.00 s\nleft: idle\nana: inspect");
}

// Tests that a compact line too long for a narrow image breaks at its double spaces instead of
// running off the edge: the text then reaches no further right than in a wide image's share.
TEST(Overlay, LongCompactLineWrapsInsideTheImage) {
  Fixture f;
  OffscreenRenderer r(f.m(), 160, 240);
  std::vector<unsigned char> plain, text;
  r.render(f.d(), plain);
  r.render(f.d(), text, workcell::render::compactOverlay(1, kActivity));
  int rightmost = -1;
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < 160; ++x) {
      const std::size_t i = (static_cast<std::size_t>(y) * 160 + x) * 3;
      if (plain[i] != text[i] || plain[i + 1] != text[i + 1] || plain[i + 2] != text[i + 2])
        rightmost = std::max(rightmost, x);
    }
  EXPECT_GT(rightmost, 0);
  EXPECT_LT(rightmost, 159);
}

// Tests that twelve frames of a long episode are spread from the first to the last, and that a short
// one shows all of its frames.
TEST(ContactSheet, PicksTwelveEvenlySpacedFrames) {
  using workcell::render::contactFrames;
  EXPECT_EQ(contactFrames(5), (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(contactFrames(12).size(), 12u);
  const std::vector<int> picks = contactFrames(100);
  ASSERT_EQ(picks.size(), 12u);
  EXPECT_EQ(picks.front(), 0);
  EXPECT_EQ(picks.back(), 99);
  for (std::size_t i = 1; i < picks.size(); ++i) {
    EXPECT_GE(picks[i] - picks[i - 1], 8);
    EXPECT_LE(picks[i] - picks[i - 1], 10);
  }
  EXPECT_TRUE(contactFrames(0).empty());
}

/// A still MuJoCo scene posing as the physics executor: the test drives its steps and its cube.
class StillCell final : public workcell::exec::Executor, public workcell::mujoco::SceneSource {
 public:
  explicit StillCell(const Fixture& f) : f_(f) {}
  std::string_view name() const override { return "still"; }
  const workcell::bt::Clock& clock() const override { return clock_; }
  double estimate(const std::string&, const std::string&) const override { return 1; }
  std::optional<std::string> start(const std::string&, const std::string&) override { return std::nullopt; }
  workcell::exec::TaskProgress progress(const std::string&) const override { return {}; }
  void halt(const std::string&) override {}
  double nextEventTime() const override { return 1e9; }
  void advanceTo(double t) override { clock_.set(t); }
  const mjModel* sceneModel() const override { return f_.m(); }
  const mjData* sceneData() const override { return f_.d(); }
  void addStepObserver(StepObserver observer) override { observers_.push_back(std::move(observer)); }
  std::string activity() const override { return "left: kit_box\nright: idle\n"; }
  double sceneTime() const override { return clock_.now(); }
  /// Moves the cube by dx and time to t, and tells the step observers.
  void step(double t, double dx) {
    const int joint = mj_name2id(f_.m(), mjOBJ_JOINT, "cube1_joint");
    f_.d()->qpos[f_.m()->jnt_qposadr[joint]] += dx;
    f_.d()->time = t;
    mj_forward(f_.m(), f_.d());
    clock_.set(t);
    for (const auto& o : observers_) o(f_.d(), t);
  }

 private:
  const Fixture& f_;
  workcell::bt::ManualClock clock_;
  std::vector<StepObserver> observers_;
};

/// Runs a StillCell episode of `seconds` at 10 fps through the registered recorder.
void recordStill(Fixture& f, const workcell::exec::RecorderSpec& spec, double seconds) {
  workcell::exec::ExecutorRegistry registry;
  workcell::render::registerFrameRecorder(registry);
  StillCell cell(f);
  auto observer = registry.makeRecorder(cell, spec);
  observer->onStart(cell);
  for (int k = 1; k <= static_cast<int>(std::lround(seconds * 100)); ++k) cell.step(k / 100.0, 0.0005);
  observer->onEnd(cell);
}

workcell::exec::RecorderSpec stillSpec(const fs::path& dir, workcell::exec::OverlayMode overlay) {
  workcell::exec::RecorderSpec spec;
  spec.dir = dir;
  spec.fps = 10;
  spec.width = 160;
  spec.height = 120;
  spec.camera = "free:0.5,-0.4,1.3:0.1,0.05,0.75";
  spec.overlay = overlay;
  return spec;
}

std::vector<unsigned char> readRgb(const fs::path& path, int& w, int& h) {
  std::vector<unsigned char> rgb;
  workcell::render::readPng(path.string(), w, h, rgb);
  return rgb;
}

// Tests that --overlay none draws nothing: its first frame is the plain render of the start state,
// while the compact overlay changes it.
TEST(Overlay, NoneDrawsNothing) {
  Fixture f;
  std::vector<unsigned char> plain;
  {
    OffscreenRenderer r(f.m(), 160, 120);
    CameraSpec cam;
    cam.free = true;
    cam.position = {0.5, -0.4, 1.3};
    cam.target = {0.1, 0.05, 0.75};
    r.setCamera(cam);
    r.render(f.d(), plain);
  }
  const fs::path none = scratchDir("overlay_none"), compact = scratchDir("overlay_compact");
  recordStill(f, stillSpec(none, workcell::exec::OverlayMode::none), 0.2);
  Fixture g;
  recordStill(g, stillSpec(compact, workcell::exec::OverlayMode::compact), 0.2);
  int w = 0, h = 0;
  EXPECT_EQ(readRgb(none / "frame_000000.png", w, h), plain);
  EXPECT_NE(readRgb(compact / "frame_000000.png", w, h), plain);
}

// Tests that a recorded episode also writes contact.png: a 4x3 grid of 12 thumbnails of half the
// frame size, no two alike (the cube moves and each is labelled with its time).
TEST(ContactSheet, TwelveLabelledThumbnailsInAGrid) {
  Fixture f;
  const fs::path dir = scratchDir("contact");
  recordStill(f, stillSpec(dir, workcell::exec::OverlayMode::compact), 3.0);
  int w = 0, h = 0;
  const std::vector<unsigned char> sheet = readRgb(dir / "contact.png", w, h);
  // 160x120 frames give 160x120 thumbnails (never larger than the frame), 4 px apart
  const int tw = 160, th = 120, gap = 4;
  ASSERT_EQ(w, gap + 4 * (tw + gap));
  ASSERT_EQ(h, gap + 3 * (th + gap));
  std::vector<std::vector<unsigned char>> tiles;
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 4; ++col) {
      std::vector<unsigned char> tile;
      for (int y = 0; y < th; ++y) {
        const auto* line =
            sheet.data() + (static_cast<std::size_t>(gap + row * (th + gap) + y) * w + gap + col * (tw + gap)) * 3;
        tile.insert(tile.end(), line, line + tw * 3);
      }
      EXPECT_GT(variance(tile), 50.0) << "tile " << row << ", " << col;
      tiles.push_back(std::move(tile));
    }
  for (std::size_t i = 0; i < tiles.size(); ++i)
    for (std::size_t j = i + 1; j < tiles.size(); ++j) EXPECT_NE(tiles[i], tiles[j]) << i << " and " << j;
  // the frames are still all there besides the sheet
  EXPECT_TRUE(fs::exists(dir / "frame_000030.png"));
}

// Tests that an episode of fewer than twelve frames gets a sheet of all of them, in one row of four
// and a second row.
TEST(ContactSheet, FewFramesUseThemAll) {
  Fixture f;
  const fs::path dir = scratchDir("contact_few");
  recordStill(f, stillSpec(dir, workcell::exec::OverlayMode::none), 0.5);  // frames 0..5
  int w = 0, h = 0;
  (void)readRgb(dir / "contact.png", w, h);
  EXPECT_EQ(w, 4 + 4 * (160 + 4));
  EXPECT_EQ(h, 4 + 2 * (120 + 4));
}

}  // namespace
