// anim_out.hpp - an animation (RGB8 frames of one size) written as one multi-image file through OpenImageIO, atomically.
#pragma once

#include <string>
#include <vector>

#include "image/render_png.hpp"

namespace vsh {

// True when path's extension names an animation format (.gif, .webp).
bool is_animation_name(const std::string &path);

// Throws Error(path, ...) unless OpenImageIO on this machine writes several images into one
// file of path's format (its GIF writer does; 2.4's WebP writer takes one image only).
void check_animation_writer(const std::string &path);

// Writes the frames (all of the same size, at least one) as the subimages of one file, shown
// fps frames per second and looping for ever, encoded in memory and written by AtomicFile (the
// old file or the whole new one).  Throws Error(path, ...).
void write_animation(const std::vector<RgbImage> &frames, const std::string &path, int fps);

} // namespace vsh
