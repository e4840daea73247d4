// render_png.cpp - pasting, captions and the atomic PNG writer (AtomicFile removes the temporary on a signal).
#include "image/render_png.hpp"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <unistd.h>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include "base/atomic_file.hpp"
#include "base/error.hpp"

namespace vsh {

RgbImage::RgbImage(uint32_t w, uint32_t h, std::array<uint8_t, 3> fill) : width(w), height(h)
{
    rgb.resize(static_cast<size_t>(w) * h * 3);
    for (size_t i = 0; i < rgb.size(); i += 3) {
        rgb[i] = fill[0];
        rgb[i + 1] = fill[1];
        rgb[i + 2] = fill[2];
    }
}

void paste(RgbImage &dst, const RgbImage &src, uint32_t x, uint32_t y)
{
    for (uint32_t row = 0; row < src.height && y + row < dst.height; ++row) {
        if (x >= dst.width)
            break;
        const uint32_t n = std::min(src.width, dst.width - x);
        std::memcpy(dst.at(x, y + row), src.at(0, row), static_cast<size_t>(n) * 3);
    }
}

bool draw_text(RgbImage &image, int x, int y, const std::string &text, int size, std::array<uint8_t, 3> colour)
{
    if (image.width == 0 || image.height == 0 || text.empty())
        return true;
    OIIO::ImageSpec spec(static_cast<int>(image.width), static_cast<int>(image.height), 3, OIIO::TypeDesc::UINT8);
    OIIO::ImageBuf buf(spec, image.rgb.data()); // wraps our pixels: drawing writes straight into them
    const float c[3] = {colour[0] / 255.0f, colour[1] / 255.0f, colour[2] / 255.0f};
    // DejaVu Sans (Debian's fonts-dejavu-core) first, then whatever OpenImageIO finds by default.
    for (const char *font : {"DejaVuSans", ""})
        if (OIIO::ImageBufAlgo::render_text(buf, x, y, text, size, font, c, OIIO::ImageBufAlgo::TextAlignX::Left,
                                            OIIO::ImageBufAlgo::TextAlignY::Top))
            return true;
    return false;
}

RgbImage side_by_side(const std::vector<const RgbImage *> &panels, const std::vector<std::string> &captions,
                      uint32_t gap, std::array<uint8_t, 3> background)
{
    uint32_t width = gap, height = 0;
    for (const RgbImage *p : panels) {
        width += p->width + gap;
        height = std::max(height, p->height);
    }
    const bool captioned = std::any_of(captions.begin(), captions.end(), [](const std::string &s) { return !s.empty(); });
    const uint32_t strip = captioned ? 28 : 0;
    RgbImage out(width, height + strip + 2 * gap, background);
    uint32_t x = gap;
    for (size_t i = 0; i < panels.size(); ++i) {
        paste(out, *panels[i], x, gap + strip);
        if (i < captions.size() && !captions[i].empty())
            draw_text(out, static_cast<int>(x) + 2, static_cast<int>(gap) + 2, captions[i], 16);
        x += panels[i]->width + gap;
    }
    return out;
}

std::vector<unsigned char> encode_image(const std::string &path, uint32_t width, uint32_t height, const uint8_t *rgb)
{
    // Into memory, then written by AtomicFile: OpenImageIO's own file writes do not report a
    // failed write or close (a full disk gave a truncated PNG and "wrote").
    std::vector<unsigned char> bytes;
    OIIO::Filesystem::IOVecOutput memory(bytes);
    auto out = OIIO::ImageOutput::create(path);
    if (!out)
        throw Error(path, "OpenImageIO has no writer for this name: " + OIIO::geterror());
    if (!out->supports("ioproxy"))
        throw Error(path, std::string("OpenImageIO's ") + out->format_name() + " writer cannot write to memory");
    if (!out->set_ioproxy(&memory))
        throw Error(path, "OpenImageIO refused the memory output: " + out->geterror());
    const OIIO::ImageSpec spec(static_cast<int>(width), static_cast<int>(height), 3, OIIO::TypeDesc::UINT8);
    if (!out->open(path, spec))
        throw Error(path, "cannot encode the image: " + out->geterror());
    if (!out->write_image(OIIO::TypeDesc::UINT8, rgb)) {
        const std::string why = out->geterror();
        out->close();
        throw Error(path, "cannot encode the image: " + why);
    }
    if (!out->close())
        throw Error(path, "cannot encode the image: " + out->geterror());
    return bytes;
}

void write_png(const RgbImage &image, const std::string &path)
{
    if (image.width == 0 || image.height == 0)
        throw Error(path, "internal: an empty image");
    const std::filesystem::path target(path);
    const std::filesystem::path folder = target.has_parent_path() ? target.parent_path() : ".";
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec))
        throw Error(path, "folder " + folder.string() + " does not exist");

    AtomicFile file(path);
    const std::vector<unsigned char> encoded = encode_image(path, image.width, image.height, image.rgb.data());
    file.append(encoded.data(), encoded.size());
    file.commit();
}

} // namespace vsh
