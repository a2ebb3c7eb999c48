#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <mujoco/mujoco.h>

namespace workcell::render {

/// A camera: a named one of the scene, or a free one at a position looking at a target.
struct CameraSpec {
  std::string name = "overview";       ///< scene camera name, used when free is false
  bool free = false;                   ///< true -> free camera from position towards target
  std::array<double, 3> position{};    ///< free camera eye position in the world [m]
  std::array<double, 3> target{};      ///< free camera look-at point in the world [m]
};

/// Offscreen MuJoCo rendering through OSMesa, into RGB bytes (rows top to bottom).
///
/// The renderer keeps its own copy of the model (mj_copyModel) with the offscreen buffer grown to
/// the requested size and multisampling off, so the caller's model is never modified.
/// Cheap software settings: no shadows, no reflections, no skybox, no multisampling.
/// The OSMesa context is created in the constructor on the constructing thread; an OSMesa context
/// is current per thread, so construct, use and destroy the renderer on one and the same thread
/// (any thread, not necessarily the one that created the mjModel). Several renderers may live on
/// one thread: each makes its own context current before it draws.
class OffscreenRenderer {
 public:
  /// Creates the GL context and MuJoCo render context; throws std::runtime_error on a size outside
  /// 16..4096, an OSMesa failure or a MuJoCo context failure. The camera starts as "overview" when
  /// the scene has it, else MuJoCo's default free camera.
  OffscreenRenderer(const mjModel* model, int width, int height);
  /// Frees the MuJoCo scene, render context and OSMesa context.
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// Throws std::invalid_argument naming the camera and listing the scene's cameras when unknown.
  void setCamera(const CameraSpec& camera);
  /// Renders the state in d (only reads it) with an optional overlay text drawn in the top-left
  /// corner (mjr_overlay), into rgb (resized to width*height*3, rows top to bottom). The font scales
  /// with the image height (50% up to 300 rows, 100% up to 600, ...); a line wider than the image
  /// breaks at its last double space that fits.
  void render(const mjData* d, std::vector<unsigned char>& rgb, const std::string& overlay = {});
  /// Image width in pixels.
  int width() const;
  /// Image height in pixels.
  int height() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Names of the cameras of a model, comma separated (for error messages).
std::string cameraNames(const mjModel* model);

/// Throws std::invalid_argument naming the camera and listing the model's cameras when a named
/// camera is unknown, or when a free camera has its position equal to its target.
void validateCamera(const mjModel* model, const CameraSpec& camera);

/// Writes an RGB image as PNG; throws std::runtime_error naming the file on failure.
void writePng(const std::string& path, int width, int height, const std::vector<unsigned char>& rgb);

/// Reads a PNG (any colour type) as 8-bit RGB, rows top to bottom; throws std::runtime_error naming
/// the file when it cannot be read.
void readPng(const std::string& path, int& width, int& height, std::vector<unsigned char>& rgb);

/// Parses "640x480"; nullopt when malformed or out of 16..4096.
std::optional<std::pair<int, int>> parseSize(std::string_view text);

}  // namespace workcell::render
