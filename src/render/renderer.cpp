#include "workcell/render/renderer.hpp"

#include <GL/osmesa.h>
#include <png.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "workcell/mujoco/handles.hpp"

namespace workcell::render {

namespace {

constexpr int kMinSize = 16;
constexpr int kMaxSize = 4096;
// geoms per mjvScene: the workcell has a few hundred, leave room for decor
constexpr int kMaxGeom = 2000;

/// Owns an OSMesa context and the colour buffer it renders into.
class OsMesaContext {
 public:
  OsMesaContext(int width, int height)
      : width_(width), height_(height),
        buffer_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4) {
    // RGBA, 24-bit depth, 8-bit stencil, no accumulation buffer, no shared context
    ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (ctx_ == nullptr) throw std::runtime_error("OSMesa: OSMesaCreateContextExt failed (is libOSMesa usable here?)");
    try {
      makeCurrent();
    } catch (...) {
      OSMesaDestroyContext(ctx_);
      throw;
    }
  }
  ~OsMesaContext() {
    if (OSMesaGetCurrentContext() == ctx_) OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx_);
  }
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  /// Makes this context current on the calling thread unless it already is.
  void makeCurrent() {
    if (OSMesaGetCurrentContext() == ctx_) return;
    if (OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_) == 0)
      throw std::runtime_error("OSMesa: OSMesaMakeCurrent failed for " + std::to_string(width_) + "x" +
                               std::to_string(height_));
  }

 private:
  OSMesaContext ctx_ = nullptr;
  int width_, height_;
  std::vector<unsigned char> buffer_;
};

/// Owns an mjvScene.
struct SceneHandle {
  mjvScene scn;
  SceneHandle(const mjModel* m, int maxgeom) {
    mjv_defaultScene(&scn);
    mjv_makeScene(m, &scn, maxgeom);
  }
  ~SceneHandle() { mjv_freeScene(&scn); }
  SceneHandle(const SceneHandle&) = delete;
  SceneHandle& operator=(const SceneHandle&) = delete;
};

/// Owns an mjrContext (its GL context must be current when it is created and freed).
struct RenderContextHandle {
  mjrContext con;
  RenderContextHandle(const mjModel* m, int fontscale) {
    mjr_defaultContext(&con);
    mjr_makeContext(m, &con, fontscale);
  }
  ~RenderContextHandle() { mjr_freeContext(&con); }
  RenderContextHandle(const RenderContextHandle&) = delete;
  RenderContextHandle& operator=(const RenderContextHandle&) = delete;
};

// mjr_makeContext ends the process through mju_error when GL is unusable, so check it first
void checkGl(int width, int height) {
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  if (version == nullptr) throw std::runtime_error("OSMesa: no GL version string; the GL context is unusable");
  int major = 0, minor = 0;
  if (std::sscanf(version, "%d.%d", &major, &minor) != 2 || major * 10 + minor < 15)
    throw std::runtime_error(std::string("OSMesa: OpenGL 1.5 or newer needed, got ") + version);
  GLint maxRenderbuffer = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxRenderbuffer);
  if (maxRenderbuffer > 0 && (width > maxRenderbuffer || height > maxRenderbuffer))
    throw std::runtime_error("MuJoCo: offscreen size " + std::to_string(width) + "x" + std::to_string(height) +
                             " exceeds GL_MAX_RENDERBUFFER_SIZE " + std::to_string(maxRenderbuffer));
}

void checkSize(int width, int height) {
  if (width < kMinSize || width > kMaxSize || height < kMinSize || height > kMaxSize)
    throw std::runtime_error("renderer: image size " + std::to_string(width) + "x" + std::to_string(height) +
                             " outside " + std::to_string(kMinSize) + ".." + std::to_string(kMaxSize));
}

// the overlay keeps its share of the image: MuJoCo's smallest font (100%, 18-pixel lines; 2.2.2 makes
// 100% of a request for 50%) suits about 360 rows or more, and it grows in steps of 50%. Below 360 rows
// the text is drawn at 100% in a larger viewport and shrunk onto the frame, so a line stays a
// twentieth of the image height
struct OverlayScale {
  int fontscale;
  double shrink;  // the text pass is this many times the frame's size; 1 draws straight onto it
};
OverlayScale overlayScaleFor(int height) {
  constexpr int kDirectRows = 360;
  if (height < kDirectRows) return {mjFONTSCALE_100, std::min(4.0, static_cast<double>(kDirectRows) / height)};
  if (height <= 600) return {mjFONTSCALE_100, 1};
  if (height <= 900) return {mjFONTSCALE_150, 1};
  if (height <= 1200) return {mjFONTSCALE_200, 1};
  if (height <= 1500) return {mjFONTSCALE_250, 1};
  return {mjFONTSCALE_300, 1};
}

int scaled(int size, double factor) { return std::min(kMaxSize, static_cast<int>(std::ceil(size * factor))); }

// breaks a line wider than `room` pixels at its last double space that fits, so a compact overlay
// of several tasks stays inside a narrow image
std::string wrapToWidth(const std::string& text, const mjrContext& con, int room) {
  std::string out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    std::string line = text.substr(start, end - start);
    while (true) {
      int width = 0;
      std::size_t cut = std::string::npos;
      for (std::size_t i = 0; i < line.size(); ++i) {
        const auto c = static_cast<unsigned char>(line[i]);
        width += c < 127 ? con.charWidth[c] : 0;
        if (width > room) break;
        if (i + 1 < line.size() && line[i] == ' ' && line[i + 1] == ' ') cut = i;
      }
      if (width <= room || cut == std::string::npos || cut == 0) break;
      out += line.substr(0, cut) + '\n';
      const std::size_t next = line.find_first_not_of(' ', cut);
      line = next == std::string::npos ? std::string() : line.substr(next);
    }
    out += line;
    if (end >= text.size()) break;
    out += '\n';
    start = end + 1;
  }
  return out;
}

mujoco::ModelPtr renderModel(const mjModel* model, int width, int height, double shrink) {
  if (model == nullptr) throw std::runtime_error("renderer: null model");
  mujoco::ModelPtr copy(mj_copyModel(nullptr, model));
  if (!copy) throw std::runtime_error("renderer: mj_copyModel failed");
  // the offscreen framebuffer must hold the image; multisampling is expensive in software GL
  // (and the overlay's text pass, drawn larger than the frame, fits where it can)
  copy->vis.global.offwidth = std::max(copy->vis.global.offwidth, scaled(width, shrink));
  copy->vis.global.offheight = std::max(copy->vis.global.offheight, scaled(height, shrink));
  copy->vis.quality.offsamples = 0;
  return copy;
}

}  // namespace

struct OffscreenRenderer::Impl {
  int width, height;
  OverlayScale overlayScale;
  mujoco::ModelPtr model;
  OsMesaContext gl;
  SceneHandle scene;
  std::optional<RenderContextHandle> con;
  mjvOption opt{};
  mjvCamera cam{};
  std::vector<unsigned char> scratch, coverage;  // the shrunk overlay's text pass

  Impl(const mjModel* m, int w, int h)
      : width(w),
        height(h),
        overlayScale(overlayScaleFor(h)),
        model(renderModel(m, w, h, overlayScale.shrink)),
        gl(w, h),
        scene(model.get(), kMaxGeom) {
    checkGl(model->vis.global.offwidth, model->vis.global.offheight);
    con.emplace(model.get(), overlayScale.fontscale);
    if (con->con.offFBO == 0) throw std::runtime_error("MuJoCo: mjr_makeContext created no offscreen framebuffer");
    mjr_setBuffer(mjFB_OFFSCREEN, &con->con);
    if (con->con.currentBuffer != mjFB_OFFSCREEN)
      throw std::runtime_error("MuJoCo: offscreen framebuffer not available");
    // cheap software rendering: no shadow map pass, no mirrored pass, no skybox
    scene.scn.flags[mjRND_SHADOW] = 0;
    scene.scn.flags[mjRND_REFLECTION] = 0;
    scene.scn.flags[mjRND_SKYBOX] = 0;
    mjv_defaultOption(&opt);
    mjv_defaultFreeCamera(model.get(), &cam);
    if (mj_name2id(model.get(), mjOBJ_CAMERA, "overview") >= 0) setCamera(CameraSpec{});
  }

  // the overlay for small frames: white text on black in a larger viewport, read back as coverage,
  // shrunk by box filter and blended onto the frame (rows bottom to top, as GL reads them) over a
  // darkened box round it
  void shrunkOverlay(const std::string& overlay, std::vector<unsigned char>& rgb) {
    const double k = overlayScale.shrink;
    const int bw = std::min(scaled(width, k), con->con.offWidth), bh = std::min(scaled(height, k), con->con.offHeight);
    const mjrRect big{0, 0, bw, bh};
    mjr_rectangle(big, 0, 0, 0, 1);
    const int room = bw - 2 * con->con.charWidth[static_cast<unsigned char>('M')] - 4;
    const std::string text = wrapToWidth(overlay, con->con, room);
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, big, text.c_str(), nullptr, &con->con);
    scratch.resize(static_cast<std::size_t>(bw) * static_cast<std::size_t>(bh) * 3);
    mjr_readPixels(scratch.data(), nullptr, big, &con->con);
    // coverage of each frame pixel by the text: the mean of the text pass's pixels it covers (both
    // images have row 0 at the bottom, so the text's top rows land at the frame's top)
    const int sw = std::min(width, static_cast<int>(bw / k)), sh = std::min(height, static_cast<int>(bh / k));
    const int yShift = height - sh, syShift = bh - static_cast<int>(std::floor(sh * k));
    coverage.assign(static_cast<std::size_t>(sw) * static_cast<std::size_t>(sh), 0);
    int x0 = sw, x1 = -1, y0 = sh, y1 = -1;
    for (int y = 0; y < sh; ++y) {
      const int ya = syShift + static_cast<int>(std::floor(y * k)),
                yb = std::max(ya + 1, syShift + static_cast<int>(std::floor((y + 1) * k)));
      for (int x = 0; x < sw; ++x) {
        const int xa = static_cast<int>(std::floor(x * k)),
                  xb = std::max(xa + 1, static_cast<int>(std::floor((x + 1) * k)));
        int sum = 0, n = 0;
        for (int sy = ya; sy < std::min(yb, bh); ++sy)
          for (int sx = xa; sx < std::min(xb, bw); ++sx, ++n) {
            const unsigned char* p = scratch.data() + (static_cast<std::size_t>(sy) * bw + sx) * 3;
            sum += std::max({p[0], p[1], p[2]});
          }
        const int c = n > 0 ? sum / n : 0;
        coverage[static_cast<std::size_t>(y) * sw + x] = static_cast<unsigned char>(c);
        if (c > 0) x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
    }
    if (x1 < 0) return;
    // a dark box a few pixels round the text, as mjr_overlay draws at full size
    constexpr int kPad = 3;
    const int bx0 = std::max(0, x0 - kPad), bx1 = std::min(width - 1, x1 + kPad);
    const int by0 = std::max(0, y0 - kPad), by1 = std::min(sh - 1, y1 + kPad);
    for (int y = by0; y <= by1; ++y)
      for (int x = bx0; x <= bx1; ++x) {
        unsigned char* p = rgb.data() + (static_cast<std::size_t>(y + yShift) * width + x) * 3;
        const int c = x < sw ? coverage[static_cast<std::size_t>(y) * sw + x] : 0;
        for (int i = 0; i < 3; ++i) p[i] = static_cast<unsigned char>((p[i] * 2 / 5 * (255 - c) + 255 * c) / 255);
      }
  }

  void setCamera(const CameraSpec& spec) {
    validateCamera(model.get(), spec);
    if (!spec.free) {
      cam.type = mjCAMERA_FIXED;
      cam.fixedcamid = mj_name2id(model.get(), mjOBJ_CAMERA, spec.name.c_str());
      return;
    }
    // MuJoCo's free camera sits at lookat - distance * (cos el cos az, cos el sin az, sin el)
    const double dx = spec.target[0] - spec.position[0];
    const double dy = spec.target[1] - spec.position[1];
    const double dz = spec.target[2] - spec.position[2];
    const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
    cam.type = mjCAMERA_FREE;
    for (int i = 0; i < 3; ++i) cam.lookat[i] = spec.target[static_cast<std::size_t>(i)];
    cam.distance = dist;
    cam.azimuth = std::atan2(dy, dx) * 180.0 / std::numbers::pi;
    cam.elevation = std::asin(std::clamp(dz / dist, -1.0, 1.0)) * 180.0 / std::numbers::pi;
  }
};

OffscreenRenderer::OffscreenRenderer(const mjModel* model, int width, int height) {
  checkSize(width, height);
  impl_ = std::make_unique<Impl>(model, width, height);
}

OffscreenRenderer::~OffscreenRenderer() {
  // mjr_freeContext deletes GL objects, which needs this renderer's context current
  if (impl_) {
    try {
      impl_->gl.makeCurrent();
    } catch (...) {
    }
  }
}

void OffscreenRenderer::setCamera(const CameraSpec& camera) { impl_->setCamera(camera); }

void OffscreenRenderer::render(const mjData* d, std::vector<unsigned char>& rgb, const std::string& overlay) {
  Impl& s = *impl_;
  s.gl.makeCurrent();
  const mjrRect viewport{0, 0, s.width, s.height};
  // mjv_updateScene takes mjData* but only reads the state (it borrows and restores the stack)
  mjv_updateScene(s.model.get(), const_cast<mjData*>(d), &s.opt, nullptr, &s.cam, mjCAT_ALL, &s.scene.scn);
  mjr_setBuffer(mjFB_OFFSCREEN, &s.con->con);
  mjr_render(viewport, &s.scene.scn, &s.con->con);
  const bool direct = s.overlayScale.shrink == 1;
  if (!overlay.empty() && direct) {
    // mjr_overlay pads the text by about one character on each side
    const int room = s.width - 2 * s.con->con.charWidth[static_cast<unsigned char>('M')] - 4;
    const std::string text = wrapToWidth(overlay, s.con->con, room);
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, text.c_str(), nullptr, &s.con->con);
  }
  const std::size_t row = static_cast<std::size_t>(s.width) * 3;
  rgb.resize(row * static_cast<std::size_t>(s.height));
  mjr_readPixels(rgb.data(), nullptr, viewport, &s.con->con);
  if (!overlay.empty() && !direct) s.shrunkOverlay(overlay, rgb);
  // GL's origin is bottom-left: swap rows in place so row 0 is the top
  for (std::size_t top = 0, bottom = static_cast<std::size_t>(s.height) - 1; top < bottom; ++top, --bottom)
    std::swap_ranges(rgb.begin() + static_cast<std::ptrdiff_t>(top * row),
                     rgb.begin() + static_cast<std::ptrdiff_t>((top + 1) * row),
                     rgb.begin() + static_cast<std::ptrdiff_t>(bottom * row));
}

int OffscreenRenderer::width() const { return impl_->width; }
int OffscreenRenderer::height() const { return impl_->height; }

std::string cameraNames(const mjModel* model) {
  std::string names;
  for (int i = 0; i < model->ncam; ++i) {
    if (!names.empty()) names += ", ";
    const char* n = mj_id2name(model, mjOBJ_CAMERA, i);
    if (n != nullptr) {
      names += n;
    } else {
      names += '#';
      names += std::to_string(i);
    }
  }
  return names.empty() ? "(none)" : names;
}

void validateCamera(const mjModel* model, const CameraSpec& camera) {
  if (camera.free) {
    if (camera.position == camera.target)
      throw std::invalid_argument("free camera: position equals target, no view direction");
    return;
  }
  if (mj_name2id(model, mjOBJ_CAMERA, camera.name.c_str()) < 0)
    throw std::invalid_argument("unknown camera '" + camera.name + "'; the scene has: " + cameraNames(model));
}

namespace {

// plain C-style libpng writer: only trivially destructible locals live across setjmp
bool writePngStream(std::FILE* fp, int width, int height, const unsigned char* rgb) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, fp);
  // fastest deflate and one fixed filter: frames are written at video rate by the recorder
  png_set_compression_level(png, 1);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_write_info(png, info);
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  for (int y = 0; y < height; ++y) png_write_row(png, rgb + static_cast<std::size_t>(y) * row);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

void writePng(const std::string& path, int width, int height, const std::vector<unsigned char>& rgb) {
  if (width <= 0 || height <= 0 ||
      rgb.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3)
    throw std::runtime_error("writePng " + path + ": buffer of " + std::to_string(rgb.size()) +
                             " bytes does not match " + std::to_string(width) + "x" + std::to_string(height) + " RGB");
  std::FILE* fp = std::fopen(path.c_str(), "wb");
  if (fp == nullptr) throw std::runtime_error("writePng: cannot open " + path + " for writing");
  const bool ok = writePngStream(fp, width, height, rgb.data());
  const bool closed = std::fclose(fp) == 0;
  if (!ok || !closed) throw std::runtime_error("writePng: failed to write " + path);
}

void readPng(const std::string& path, int& width, int& height, std::vector<unsigned char>& rgb) {
  // libpng's simplified API: no setjmp, and any colour type comes back as 8-bit RGB
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&image, path.c_str()) == 0)
    throw std::runtime_error("readPng: cannot read " + path + ": " + image.message);
  image.format = PNG_FORMAT_RGB;
  rgb.resize(PNG_IMAGE_SIZE(image));
  if (png_image_finish_read(&image, nullptr, rgb.data(), 0, nullptr) == 0) {
    const std::string reason = image.message;
    png_image_free(&image);
    throw std::runtime_error("readPng: cannot decode " + path + ": " + reason);
  }
  width = static_cast<int>(image.width);
  height = static_cast<int>(image.height);
}

std::optional<std::pair<int, int>> parseSize(std::string_view text) {
  const auto x = text.find('x');
  if (x == std::string_view::npos || x == 0 || x + 1 >= text.size()) return std::nullopt;
  const auto parse = [](std::string_view part) -> std::optional<int> {
    if (part.empty() || part.front() < '0' || part.front() > '9') return std::nullopt;
    int value = 0;
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
    if (ec != std::errc{} || end != part.data() + part.size()) return std::nullopt;
    if (value < kMinSize || value > kMaxSize) return std::nullopt;
    return value;
  };
  const auto w = parse(text.substr(0, x));
  const auto h = parse(text.substr(x + 1));
  if (!w || !h) return std::nullopt;
  return std::pair{*w, *h};
}

}  // namespace workcell::render
