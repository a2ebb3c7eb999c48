#include "workcell/render/contact_sheet.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "workcell/render/renderer.hpp"

namespace workcell::render {

namespace {

constexpr int kColumns = 4;
constexpr int kGap = 4;                    // pixels between thumbnails and round the sheet
constexpr unsigned char kBackground = 40;  // dark grey behind the thumbnails
constexpr int kGlyphW = 3, kGlyphH = 5;

// a 3x5 bitmap font of what a time label needs ("12.4 s"), one row per byte, bit 2 on the left;
// tiny enough to keep here, and it draws the same pixels on every machine
std::array<unsigned char, kGlyphH> glyph(char c) {
  switch (c) {
    case '0':
      return {7, 5, 5, 5, 7};
    case '1':
      return {2, 6, 2, 2, 7};
    case '2':
      return {7, 1, 7, 4, 7};
    case '3':
      return {7, 1, 7, 1, 7};
    case '4':
      return {5, 5, 7, 1, 1};
    case '5':
      return {7, 4, 7, 1, 7};
    case '6':
      return {7, 4, 7, 5, 7};
    case '7':
      return {7, 1, 1, 1, 1};
    case '8':
      return {7, 5, 7, 5, 7};
    case '9':
      return {7, 5, 7, 1, 7};
    case '.':
      return {0, 0, 0, 0, 2};
    case 's':
      return {0, 3, 4, 1, 6};
    default:
      return {0, 0, 0, 0, 0};
  }
}

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  unsigned char* at(int x, int y) { return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3; }
};

void fill(Image& img, int x0, int y0, int w, int h, unsigned char value) {
  for (int y = std::max(0, y0); y < std::min(img.height, y0 + h); ++y)
    for (int x = std::max(0, x0); x < std::min(img.width, x0 + w); ++x) std::fill_n(img.at(x, y), 3, value);
}

// the frame shrunk to w x h, each thumbnail pixel the mean of the frame pixels it covers
void shrinkInto(const Image& frame, Image& sheet, int x0, int y0, int w, int h) {
  for (int ty = 0; ty < h; ++ty) {
    const int sy0 = ty * frame.height / h, sy1 = std::max(sy0 + 1, (ty + 1) * frame.height / h);
    for (int tx = 0; tx < w; ++tx) {
      const int sx0 = tx * frame.width / w, sx1 = std::max(sx0 + 1, (tx + 1) * frame.width / w);
      std::array<unsigned, 3> sum{};
      for (int sy = sy0; sy < sy1; ++sy)
        for (int sx = sx0; sx < sx1; ++sx)
          for (std::size_t c = 0; c < 3; ++c)
            sum[c] += frame.rgb[(static_cast<std::size_t>(sy) * frame.width + sx) * 3 + c];
      const unsigned n = static_cast<unsigned>((sy1 - sy0) * (sx1 - sx0));
      unsigned char* out = sheet.at(x0 + tx, y0 + ty);
      for (std::size_t c = 0; c < 3; ++c) out[c] = static_cast<unsigned char>(sum[c] / n);
    }
  }
}

// white text on a dark box in the tile's bottom-left corner
void label(Image& sheet, int x0, int y0, int h, const std::string& text) {
  const int scale = std::max(1, h / 60);
  const int pad = scale;
  const int textW = static_cast<int>(text.size()) * (kGlyphW + 1) * scale - scale;
  const int boxH = kGlyphH * scale + 2 * pad;
  const int bx = x0, by = y0 + h - boxH;
  fill(sheet, bx, by, textW + 2 * pad, boxH, 0);
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto rows = glyph(text[i]);
    const int gx = bx + pad + static_cast<int>(i) * (kGlyphW + 1) * scale;
    for (int r = 0; r < kGlyphH; ++r)
      for (int col = 0; col < kGlyphW; ++col)
        if ((rows[static_cast<std::size_t>(r)] >> (kGlyphW - 1 - col)) & 1)
          fill(sheet, gx + col * scale, by + pad + r * scale, scale, scale, 255);
  }
}

std::string framePathIn(const std::string& dir, int frame) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06d.png", frame);
  return (std::filesystem::path(dir) / name).string();
}

}  // namespace

std::vector<int> contactFrames(int frames, int tiles) {
  std::vector<int> out;
  if (frames <= 0 || tiles <= 0) return out;
  if (frames <= tiles) {
    for (int k = 0; k < frames; ++k) out.push_back(k);
    return out;
  }
  if (tiles == 1) return {0};
  // rounded evenly spaced positions; with more frames than tiles no two coincide
  for (int i = 0; i < tiles; ++i)
    out.push_back(static_cast<int>(std::lround(static_cast<double>(i) * (frames - 1) / (tiles - 1))));
  return out;
}

void writeContactSheet(const std::string& dir, int frames, double fps) {
  if (frames < 1) throw std::invalid_argument("contact sheet: no frames in " + dir);
  if (!(fps > 0)) throw std::invalid_argument("contact sheet: fps must be positive");
  const std::vector<int> picks = contactFrames(frames);
  Image frame;
  readPng(framePathIn(dir, picks.front()), frame.width, frame.height, frame.rgb);
  const int tw = std::min(frame.width, std::clamp(frame.width / 2, 160, 320));
  const int th = std::max(1, static_cast<int>(std::lround(static_cast<double>(tw) * frame.height / frame.width)));
  const int cols = std::min(kColumns, static_cast<int>(picks.size()));
  const int rows = (static_cast<int>(picks.size()) + cols - 1) / cols;
  Image sheet;
  sheet.width = kGap + cols * (tw + kGap);
  sheet.height = kGap + rows * (th + kGap);
  sheet.rgb.assign(static_cast<std::size_t>(sheet.width) * sheet.height * 3, kBackground);
  for (std::size_t i = 0; i < picks.size(); ++i) {
    const std::string path = framePathIn(dir, picks[i]);
    if (i > 0) readPng(path, frame.width, frame.height, frame.rgb);
    const int x0 = kGap + static_cast<int>(i) % cols * (tw + kGap);
    const int y0 = kGap + static_cast<int>(i) / cols * (th + kGap);
    shrinkInto(frame, sheet, x0, y0, tw, th);
    char text[32];
    std::snprintf(text, sizeof text, "%.1f s", picks[i] / fps);
    label(sheet, x0, y0, th, text);
  }
  writePng((std::filesystem::path(dir) / "contact.png").string(), sheet.width, sheet.height, sheet.rgb);
}

}  // namespace workcell::render
