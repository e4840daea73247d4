// render_png.hpp - RGB8 images of the render tools: panels, captions (OpenImageIO text), PNG written atomically.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace vsh {

struct RgbImage {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgb; // row-major, row 0 at the top, 3 bytes per pixel

    RgbImage() = default;
    RgbImage(uint32_t w, uint32_t h, std::array<uint8_t, 3> fill = {0, 0, 0});
    uint8_t *at(uint32_t x, uint32_t y) { return &rgb[(static_cast<size_t>(y) * width + x) * 3]; }
    const uint8_t *at(uint32_t x, uint32_t y) const { return &rgb[(static_cast<size_t>(y) * width + x) * 3]; }
};

// Copies src into dst with its top-left corner at (x, y) (clipped to dst).
void paste(RgbImage &dst, const RgbImage &src, uint32_t x, uint32_t y);

// Draws ASCII text with its top-left corner near (x, y), through OpenImageIO's render_text (FreeType,
// DejaVu Sans, else its default font).  Returns false, drawing nothing, when no font can be loaded.
bool draw_text(RgbImage &image, int x, int y, const std::string &text, int size,
               std::array<uint8_t, 3> colour = {255, 255, 255});

// Panels side by side (gap pixels apart, `background` between), each with a caption above it
// when captions are given (empty captions leave the strip blank).
RgbImage side_by_side(const std::vector<const RgbImage *> &panels, const std::vector<std::string> &captions,
                      uint32_t gap = 8, std::array<uint8_t, 3> background = {32, 32, 32});

// An RGB8 image (row-major, 3 bytes per pixel) encoded in memory in the format path's name
// asks for (.png, ...) by OpenImageIO; throws Error(path, ...).
std::vector<unsigned char> encode_image(const std::string &path, uint32_t width, uint32_t height, const uint8_t *rgb);

// Writes an RGB8 PNG under a temporary name in the same folder, renamed to path when complete;
// every write, the fsync and the close checked; on failure or a terminating signal during the write the temporary file is removed, so path is
// either the old file or the complete new one.  Throws Error(path, ...).
void write_png(const RgbImage &image, const std::string &path);

} // namespace vsh
