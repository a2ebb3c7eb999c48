#pragma once

#include <string>
#include <vector>

namespace workcell::render {

/// Thumbnails on a contact sheet at most (4 columns by 3 rows).
inline constexpr int kContactTiles = 12;

/// The frames a contact sheet shows: min(frames, tiles) indices evenly spaced over 0..frames-1, the
/// first and the last frame included, in increasing order without repeats.
std::vector<int> contactFrames(int frames, int tiles = kContactTiles);

/// Writes dir/contact.png: the contactFrames of dir/frame_000000.png, ... (frame k taken at k/fps s)
/// as thumbnails on a grid of up to 4 columns, each labelled with its simulated time ("12.4 s").
/// Thumbnails are half the frame (at least 160 and at most 320 pixels wide, never larger than the
/// frame). Throws std::runtime_error naming the file when a frame cannot be read or the sheet written,
/// std::invalid_argument when frames < 1 or fps <= 0.
void writeContactSheet(const std::string& dir, int frames, double fps);

}  // namespace workcell::render
