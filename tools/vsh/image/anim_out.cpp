// anim_out.cpp - animated GIF output: every frame a subimage of one OpenImageIO file, encoded in memory, written atomically.
#include "image/anim_out.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "base/atomic_file.hpp"
#include "base/error.hpp"

namespace vsh {
namespace {

std::string lower_extension(const std::string &path)
{
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

} // namespace

bool is_animation_name(const std::string &path)
{
    const std::string ext = lower_extension(path);
    return ext == ".gif" || ext == ".webp";
}

void check_animation_writer(const std::string &path)
{
    auto out = OIIO::ImageOutput::create(path);
    if (!out)
        throw Error(path, "OpenImageIO has no writer for this name: " + OIIO::geterror());
    if (!out->supports("multiimage"))
        throw Error(path, std::string("OpenImageIO's ") + out->format_name()
                              + " writer takes one image only, not an animation; write .gif");
    if (!out->supports("ioproxy"))
        throw Error(path, std::string("OpenImageIO's ") + out->format_name() + " writer cannot write to memory");
}

void write_animation(const std::vector<RgbImage> &frames, const std::string &path, int fps)
{
    if (frames.empty() || frames[0].width == 0 || frames[0].height == 0)
        throw Error(path, "internal: no frames to write");
    for (const RgbImage &f : frames)
        if (f.width != frames[0].width || f.height != frames[0].height)
            throw Error(path, "internal: the frames differ in size");
    const std::filesystem::path target(path);
    const std::filesystem::path folder = target.has_parent_path() ? target.parent_path() : ".";
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec))
        throw Error(path, "folder " + folder.string() + " does not exist");

    check_animation_writer(path);
    std::vector<unsigned char> bytes;
    OIIO::Filesystem::IOVecOutput memory(bytes);
    auto out = OIIO::ImageOutput::create(path);
    if (!out || !out->set_ioproxy(&memory))
        throw Error(path, "OpenImageIO refused the memory output: " + (out ? out->geterror() : OIIO::geterror()));

    OIIO::ImageSpec spec(static_cast<int>(frames[0].width), static_cast<int>(frames[0].height), 3, OIIO::TypeDesc::UINT8);
    const int rate[2] = {std::max(1, fps), 1};
    spec.attribute("FramesPerSecond", OIIO::TypeRational, rate);
    spec.attribute("gif:LoopCount", 0); // for ever
    const std::vector<OIIO::ImageSpec> specs(frames.size(), spec);
    if (!out->open(path, static_cast<int>(specs.size()), specs.data()))
        throw Error(path, "cannot encode the animation: " + out->geterror());
    for (size_t i = 0; i < frames.size(); ++i) {
        if (i > 0 && !out->open(path, spec, OIIO::ImageOutput::AppendSubimage)) {
            const std::string why = out->geterror();
            out->close();
            throw Error(path, "cannot encode frame " + std::to_string(i) + ": " + why);
        }
        if (!out->write_image(OIIO::TypeDesc::UINT8, frames[i].rgb.data())) {
            const std::string why = out->geterror();
            out->close();
            throw Error(path, "cannot encode frame " + std::to_string(i) + ": " + why);
        }
    }
    if (!out->close())
        throw Error(path, "cannot encode the animation: " + out->geterror());

    AtomicFile file(path);
    file.append(bytes.data(), bytes.size());
    file.commit();
}

} // namespace vsh
