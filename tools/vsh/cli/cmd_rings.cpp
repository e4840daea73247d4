// cmd_rings.cpp - `vsh rings`: reads PNGs through OpenImageIO and prints each one's ring metric (ring_metric.hpp).
#include "cli/cmd_rings.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include <OpenImageIO/imageio.h>

#include "base/error.hpp"
#include "image/ring_metric.hpp"

namespace vsh {

namespace {

struct Rgb8 {
    std::vector<uint8_t> rgb;
    uint32_t width = 0, height = 0;
};

Rgb8 read_rgb8(const std::string &file)
{
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
        throw Error(file, "no such image file");
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(file);
    if (!in)
        throw Error(file, "cannot read the image: " + OIIO::geterror());
    const OIIO::ImageSpec &spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels < 3 || spec.depth != 1)
        throw Error(file, "not an 8-bit RGB image");
    Rgb8 img;
    img.width = static_cast<uint32_t>(spec.width);
    img.height = static_cast<uint32_t>(spec.height);
    std::vector<uint8_t> all(static_cast<size_t>(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, all.data()))
        throw Error(file, "cannot read the image: " + in->geterror());
    img.rgb.resize(static_cast<size_t>(img.width) * img.height * 3);
    for (size_t i = 0; i < static_cast<size_t>(img.width) * img.height; ++i)
        for (size_t c = 0; c < 3; ++c)
            img.rgb[3 * i + c] = all[i * static_cast<size_t>(spec.nchannels) + c];
    return img;
}

} // namespace

CLI::App *add_rings_command(CLI::App &app, RingsOptions &o)
{
    CLI::App *r = app.add_subcommand(
        "rings", "Measure the wood-grain rings of rendered images: the 90th percentile of the luminance detail (image minus "
                 "its sigma-2 blur) on pixels whose 13x13 neighbourhood is all object, in 8-bit levels (docs/rings.md)");
    r->add_option("image", o.images, "PNG images to measure (e.g. written by vsh render)")->required();
    r->add_option("--reference", o.reference,
                  "PNG of the same size and scene (e.g. a finer-sampled render): also print the luminance RMSE "
                  "against it on the same pixels");
    return r;
}

void run_rings(const RingsOptions &o)
{
    Rgb8 ref;
    if (!o.reference.empty())
        ref = read_rgb8(o.reference);
    for (const std::string &file : o.images) {
        const Rgb8 img = read_rgb8(file);
        if (!o.reference.empty() && (img.width != ref.width || img.height != ref.height))
            throw Error(file, "is " + std::to_string(img.width) + "x" + std::to_string(img.height) + " but the reference is "
                                  + std::to_string(ref.width) + "x" + std::to_string(ref.height));
        const RingMetric m = measure_rings(img.rgb, img.width, img.height, o.reference.empty() ? nullptr : &ref.rgb);
        if (m.pixels == 0) {
            std::cout << file << ": nothing to measure (no pixel has a 13x13 neighbourhood that is all object)\n";
            continue;
        }
        char line[160];
        std::snprintf(line, sizeof line, "ring %.3f levels (90th percentile of |detail|), RMS %.3f, over %zu pixels", m.ring_p90,
                      m.ring_rms, m.pixels);
        std::cout << file << ": " << line;
        if (m.rmse_ref >= 0.0) {
            std::snprintf(line, sizeof line, ", RMSE %.3f levels against the reference", m.rmse_ref);
            std::cout << line;
        }
        std::cout << "\n";
    }
}

} // namespace vsh
