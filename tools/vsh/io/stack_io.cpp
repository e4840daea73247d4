// stack_io.cpp - reading slice images with OpenImageIO: size, type and channel checks that name the file at fault.
#include "io/stack_io.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <set>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

#include <OpenImageIO/imageio.h>

#include "base/error.hpp"
#include "base/parse.hpp"

namespace vsh {
namespace {

// Some image libraries print their own complaint to stderr (libpng: "libpng error: ...") before
// OpenImageIO reports the same failure to us; while a file is read, stderr goes to /dev/null so
// the tool's one error line is all the user sees.
class QuietStderr {
public:
    QuietStderr()
    {
        std::fflush(stderr);
        saved_ = ::dup(STDERR_FILENO);
        const int null = ::open("/dev/null", O_WRONLY);
        if (saved_ >= 0 && null >= 0)
            ::dup2(null, STDERR_FILENO);
        if (null >= 0)
            ::close(null);
    }
    ~QuietStderr()
    {
        std::fflush(stderr);
        if (saved_ >= 0) {
            ::dup2(saved_, STDERR_FILENO);
            ::close(saved_);
        }
    }
    QuietStderr(const QuietStderr &) = delete;
    QuietStderr &operator=(const QuietStderr &) = delete;

private:
    int saved_ = -1;
};

// OpenImageIO's messages may span lines; the tool's error is one line.
std::string one_line(std::string s)
{
    std::string out;
    for (char c : s) {
        if (c == '\n' || c == '\r') {
            if (!out.empty() && out.back() != ' ')
                out += "; ";
        } else {
            out += c;
        }
    }
    while (!out.empty() && (out.back() == ' ' || out.back() == ';'))
        out.pop_back();
    return out;
}

std::string lower(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

// Every extension OpenImageIO reads ("tif", "png", ...), from its "extension_list" attribute
// ("tiff:tif,tiff;png:png;...").
const std::set<std::string> &readable_extensions()
{
    static const std::set<std::string> set = [] {
        std::set<std::string> s;
        const std::string list = OIIO::get_string_attribute("extension_list");
        std::string item;
        bool in_exts = false;
        for (char c : list + ";") {
            if (c == ':') {
                in_exts = true;
                item.clear();
            } else if (c == ',' || c == ';') {
                if (in_exts && !item.empty())
                    s.insert(lower(item));
                item.clear();
                if (c == ';')
                    in_exts = false;
            } else {
                item += c;
            }
        }
        return s;
    }();
    return set;
}

bool scalar_of(const OIIO::TypeDesc &t, vsh_scalar &out)
{
    if (t == OIIO::TypeDesc::UINT8) out = VSH_SCALAR_U8;
    else if (t == OIIO::TypeDesc::INT8) out = VSH_SCALAR_S8;
    else if (t == OIIO::TypeDesc::UINT16) out = VSH_SCALAR_U16;
    else if (t == OIIO::TypeDesc::INT16) out = VSH_SCALAR_S16;
    else return false;
    return true;
}

struct SliceShape {
    int width = 0, height = 0;
    vsh_scalar type = VSH_SCALAR_U8;
    std::string file; // where the shape was first seen
};

// Reads one subimage into `plane` (width * height samples of the shape's type).  `depth` is the
// number of slices the stack will have when known from the file list (else 1): the volume's size
// is checked against the limits from the image's header, before its pixels are decoded.
void read_slice(OIIO::ImageInput &in, const std::string &file, int subimage, SliceShape &shape, bool first,
                uint64_t depth, std::vector<uint8_t> &plane)
{
    const OIIO::ImageSpec &spec = in.spec();
    const std::string where = subimage > 0 ? " (subimage " + std::to_string(subimage) + ")" : "";
    vsh_scalar type;
    if (!scalar_of(spec.format, type))
        throw Error(file, "pixel type " + std::string(spec.format.c_str()) + where
                              + " is not a volume type (uint8, int8, uint16 or int16 grey)");
    if (spec.depth > 1)
        throw Error(file, "is a 3-D image" + where + "; give a stack of 2-D slices");
    if (spec.width < 1 || spec.height < 1 || spec.nchannels < 1)
        throw Error(file, "image" + where + " is " + std::to_string(spec.width) + "x" + std::to_string(spec.height)
                              + " with " + std::to_string(spec.nchannels) + " channels: nothing to read");
    // Before any pixel buffer is allocated: the image's own size against the voxel limit.
    check_voxel_count(file, static_cast<uint64_t>(spec.width), static_cast<uint64_t>(spec.height), depth,
                      static_cast<uint64_t>(spec.nchannels) * scalar_bytes(type));
    if (first) {
        shape.width = spec.width;
        shape.height = spec.height;
        shape.type = type;
        shape.file = file;
    } else if (spec.width != shape.width || spec.height != shape.height) {
        throw Error(file, "slice" + where + " is " + std::to_string(spec.width) + "x" + std::to_string(spec.height)
                              + ", but the first slice (" + shape.file + ") is " + std::to_string(shape.width) + "x"
                              + std::to_string(shape.height));
    } else if (type != shape.type) {
        throw Error(file, "slice" + where + " has pixel type " + std::string(spec.format.c_str())
                              + ", but the first slice (" + shape.file + ") has another");
    }

    const int channels = spec.nchannels;
    const int colour = spec.alpha_channel >= 0 && channels > 1 ? channels - 1 : channels;
    if (colour < 1 || colour == 2 || colour > 3)
        throw Error(file, std::to_string(channels) + " channels" + where + "; a slice must be grey (1 channel, or equal R, G, B)");
    const size_t pixels = static_cast<size_t>(spec.width) * static_cast<size_t>(spec.height);
    const size_t bytes_per = scalar_bytes(type);
    std::vector<uint8_t> all(pixels * static_cast<size_t>(channels) * bytes_per);
    bool read_ok;
    {
        QuietStderr quiet;
        read_ok = in.read_image(subimage, 0, 0, channels, spec.format, all.data());
    }
    if (!read_ok)
        throw Error(file, "cannot read the pixels" + where + ": " + one_line(in.geterror()));

    plane.resize(pixels * bytes_per);
    const size_t stride = static_cast<size_t>(channels) * bytes_per;
    for (size_t i = 0; i < pixels; ++i) {
        const uint8_t *px = &all[i * stride];
        for (int c = 1; c < colour; ++c)
            if (std::memcmp(px, px + static_cast<size_t>(c) * bytes_per, bytes_per) != 0)
                throw Error(file, "is a colour image" + where + " (pixel " + std::to_string(i % static_cast<size_t>(spec.width))
                                      + ", " + std::to_string(i / static_cast<size_t>(spec.width))
                                      + " has unequal R, G, B); a slice must be grey");
        std::memcpy(&plane[i * bytes_per], px, bytes_per);
    }
}

std::unique_ptr<OIIO::ImageInput> open_image(const std::string &file)
{
    std::error_code ec;
    if (!std::filesystem::exists(file, ec))
        throw Error(file, ec ? ec.message() : "no such file"); // a symlink loop says so
    if (!std::filesystem::is_regular_file(file, ec))
        throw Error(file, "not a regular file");
    std::unique_ptr<OIIO::ImageInput> in;
    {
        QuietStderr quiet;
        in = OIIO::ImageInput::open(file);
    }
    if (!in) {
        std::string why = one_line(OIIO::geterror());
        if (why.empty())
            why = "OpenImageIO cannot read it";
        throw Error(file, "cannot read the image: " + why);
    }
    return in;
}

} // namespace

bool is_image_name(const std::string &path)
{
    const std::string ext = lower(std::filesystem::path(path).extension().string());
    // .raw is a volume here (raw_io), never a camera raw photograph.
    if (ext.size() < 2 || ext == ".raw")
        return false;
    return readable_extensions().count(ext.substr(1)) != 0;
}

std::vector<std::string> list_image_files(const std::string &folder)
{
    return list_folder(folder, [](const std::filesystem::directory_entry &e) {
        return is_image_name(e.path().filename().string());
    });
}

namespace {

void check_numbering(const std::vector<std::string> &files)
{
    // Only a zero-padded sequence says for certain which numbers it should hold: every name the
    // same but for one fixed-width run of digits with a leading zero somewhere (slice_001.png).
    if (files.size() < 2)
        return;
    struct Parts {
        std::string prefix, digits, suffix;
    };
    auto split_number = [](const std::string &name, Parts &p) {
        const size_t end = name.find_last_of("0123456789");
        if (end == std::string::npos)
            return false;
        size_t begin = end;
        while (begin > 0 && std::isdigit(static_cast<unsigned char>(name[begin - 1])))
            --begin;
        p.prefix = name.substr(0, begin);
        p.digits = name.substr(begin, end + 1 - begin);
        p.suffix = name.substr(end + 1);
        return p.digits.size() <= 9;
    };
    std::vector<Parts> parts(files.size());
    bool padded = false;
    for (size_t i = 0; i < files.size(); ++i) {
        if (!split_number(std::filesystem::path(files[i]).filename().string(), parts[i]))
            return;
        if (parts[i].prefix != parts[0].prefix || parts[i].suffix != parts[0].suffix
            || parts[i].digits.size() != parts[0].digits.size())
            return;
        padded = padded || (parts[i].digits.size() > 1 && parts[i].digits[0] == '0');
    }
    if (!padded)
        return;
    long step = 0;
    for (size_t i = 1; i < files.size(); ++i) {
        const long d = std::stol(parts[i].digits) - std::stol(parts[i - 1].digits);
        if (d > 0 && (step == 0 || d < step))
            step = d;
    }
    for (size_t i = 1; i < files.size(); ++i) {
        const long a = std::stol(parts[i - 1].digits), b = std::stol(parts[i].digits);
        if (b == a)
            throw Error(files[i], "has the same slice number as " + files[i - 1]);
        if (b - a != step)
            throw Error(files[i], "slice " + std::to_string(a + step) + " is missing: the numbered sequence steps by "
                                      + std::to_string(step) + ", but jumps from " + std::to_string(a) + " to "
                                      + std::to_string(b));
    }
}

} // namespace

Volume read_slice_stack(const std::vector<std::string> &files, const std::string &name,
                        const std::array<double, 3> &aspect)
{
    if (files.empty())
        throw Error(name, "no slice images to read");
    check_numbering(files);
    SliceShape shape;
    std::vector<std::vector<uint8_t>> planes;
    std::vector<uint8_t> plane;
    for (size_t f = 0; f < files.size(); ++f) {
        auto in = open_image(files[f]);
        int subimage = 0;
        do {
            if (files.size() > 1 && subimage > 0)
                break; // one slice per file in a series of files
            read_slice(*in, files[f], subimage, shape, planes.empty(), files.size(), plane);
            check_voxel_count(files[f], static_cast<uint64_t>(shape.width), static_cast<uint64_t>(shape.height),
                              planes.size() + 1, scalar_bytes(shape.type));
            planes.push_back(plane);
            ++subimage;
        } while (files.size() == 1 && in->seek_subimage(subimage, 0));
        in->close();
    }
    Volume v(name, static_cast<uint32_t>(shape.width), static_cast<uint32_t>(shape.height),
             static_cast<uint32_t>(planes.size()), shape.type, aspect);
    const size_t plane_bytes = planes.front().size();
    for (size_t z = 0; z < planes.size(); ++z)
        std::memcpy(&v.bytes[z * plane_bytes], planes[z].data(), plane_bytes);
    return v;
}

} // namespace vsh
