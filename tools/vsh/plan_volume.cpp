// plan_volume.cpp - loading a scene's volume; a small reader of NRRD headers and their raw-encoded data.
#include "plan_volume.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

#include "demo.hpp"
#include "error.hpp"
#include "generate.hpp"
#include "raw_io.hpp"

namespace vsh {
namespace {

std::string trim(const std::string &s)
{
    const size_t b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos)
        return {};
    return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::string lower(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

bool scalar_of(const std::string &name, vsh_scalar &type)
{
    static const std::pair<const char *, vsh_scalar> names[] = {
        {"signed char", VSH_SCALAR_S8}, {"int8", VSH_SCALAR_S8}, {"int8_t", VSH_SCALAR_S8},
        {"uchar", VSH_SCALAR_U8}, {"unsigned char", VSH_SCALAR_U8}, {"uint8", VSH_SCALAR_U8},
        {"uint8_t", VSH_SCALAR_U8}, {"short", VSH_SCALAR_S16}, {"short int", VSH_SCALAR_S16},
        {"signed short", VSH_SCALAR_S16}, {"signed short int", VSH_SCALAR_S16}, {"int16", VSH_SCALAR_S16},
        {"int16_t", VSH_SCALAR_S16}, {"ushort", VSH_SCALAR_U16}, {"unsigned short", VSH_SCALAR_U16},
        {"unsigned short int", VSH_SCALAR_U16}, {"uint16", VSH_SCALAR_U16}, {"uint16_t", VSH_SCALAR_U16},
    };
    for (const auto &[n, t] : names)
        if (name == n) {
            type = t;
            return true;
        }
    return false;
}

std::vector<double> numbers(const std::string &text)
{
    std::vector<double> out;
    std::istringstream in(text);
    std::string word;
    while (in >> word) {
        char *end = nullptr;
        const double v = std::strtod(word.c_str(), &end);
        if (end != word.c_str() + word.size())
            return {};
        out.push_back(v);
    }
    return out;
}

// "(1,0,0) (0,1,0) (0,0,2)" -> the three vector lengths.
bool direction_lengths(const std::string &text, std::array<double, 3> &out)
{
    size_t pos = 0;
    for (size_t axis = 0; axis < 3; ++axis) {
        const size_t open = text.find('(', pos), close = text.find(')', open);
        if (open == std::string::npos || close == std::string::npos)
            return false;
        std::string inner = text.substr(open + 1, close - open - 1);
        std::replace(inner.begin(), inner.end(), ',', ' ');
        const std::vector<double> v = numbers(inner);
        if (v.size() != 3)
            return false;
        out[axis] = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        pos = close + 1;
    }
    return trim(text.substr(pos)).empty();
}

} // namespace

NrrdHeader read_nrrd_header(const std::filesystem::path &file)
{
    const std::string name = file.string();
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw Error(name, "cannot open the NRRD file");
    NrrdHeader h;
    h.data_file = file;
    std::string line;
    size_t number = 0;
    bool have_type = false, have_sizes = false, have_endian = false, have_encoding = false, ended = false;
    int64_t byte_skip = 0;
    auto fail = [&](const std::string &what) { throw Error(name, "line " + std::to_string(number) + ": " + what); };
    while (std::getline(in, line)) {
        ++number;
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        if (number == 1) {
            if (line.rfind("NRRD000", 0) != 0 || line.size() != 8 || line[7] < '1' || line[7] > '5')
                fail("not an NRRD file (the first line must be NRRD0001 .. NRRD0005), got '" + line.substr(0, 40) + "'");
            continue;
        }
        if (line.empty()) {
            ended = true;
            break;
        }
        if (line[0] == '#' || line.find(":=") != std::string::npos)
            continue;
        const size_t colon = line.find(": ");
        if (colon == std::string::npos)
            fail("expected 'field: value', got '" + line.substr(0, 60) + "'");
        const std::string field = lower(trim(line.substr(0, colon)));
        const std::string value = trim(line.substr(colon + 2));
        if (field == "type") {
            if (!scalar_of(lower(value), h.type))
                fail("type '" + value + "': only 8- and 16-bit integer samples can be normalized (u8, s8, u16, s16)");
            have_type = true;
        } else if (field == "dimension") {
            if (value != "3")
                fail("dimension " + value + ": a volume has 3");
        } else if (field == "sizes") {
            const std::vector<double> v = numbers(value);
            if (v.size() != 3)
                fail("sizes '" + value + "': expected three sizes");
            for (size_t a = 0; a < 3; ++a) {
                if (!(v[a] >= 1 && v[a] <= 65535) || std::floor(v[a]) != v[a])
                    fail("sizes '" + value + "': each must be a whole number 1 .. 65535");
                h.dims[a] = uint32_t(v[a]);
            }
            have_sizes = true;
        } else if (field == "endian") {
            if (value != "little" && value != "big")
                fail("endian '" + value + "': expected little or big");
            h.endian = value == "big" ? ByteOrder::big : ByteOrder::little;
            have_endian = true;
        } else if (field == "encoding") {
            if (value != "raw")
                fail("encoding '" + value + "': only raw is read (re-save the file uncompressed)");
            have_encoding = true;
        } else if (field == "spacings") {
            const std::vector<double> v = numbers(value);
            if (v.size() != 3 || !std::all_of(v.begin(), v.end(), [](double s) { return std::isfinite(s) && s > 0; }))
                fail("spacings '" + value + "': expected three positive numbers");
            h.aspect = {v[0], v[1], v[2]};
        } else if (field == "space directions") {
            if (!direction_lengths(value, h.aspect)
                || !std::all_of(h.aspect.begin(), h.aspect.end(), [](double s) { return std::isfinite(s) && s > 0; }))
                fail("space directions '" + value + "': expected three non-zero vectors like (1,0,0) (0,1,0) (0,0,2)");
        } else if (field == "data file" || field == "datafile") {
            if (value.rfind("LIST", 0) == 0 || value.find('%') != std::string::npos)
                fail("data file '" + value + "': a list of data files is not read; give one file");
            std::filesystem::path p = value;
            h.data_file = p.is_relative() ? file.parent_path() / p : p;
        } else if (field == "byte skip") {
            const std::vector<double> v = numbers(value);
            // Bounded before the conversion: a double beyond int64_t (1e300) is undefined behaviour.
            if (v.size() != 1 || std::floor(v[0]) != v[0] || !(v[0] >= -1 && v[0] <= 9007199254740992.0))
                fail("byte skip '" + value + "': expected a whole number from -1 to 2^53");
            byte_skip = int64_t(v[0]);
        } else if (field == "line skip") {
            if (value != "0")
                fail("line skip " + value + ": not supported (use byte skip)");
        }
    }
    if (!have_type || !have_sizes)
        throw Error(name, std::string("the NRRD header has no ") + (have_type ? "sizes" : "type") + " field");
    if (!have_encoding)
        throw Error(name, "the NRRD header has no encoding field (raw is read)");
    if (scalar_bytes(h.type) == 2 && !have_endian)
        throw Error(name, "the NRRD header has no endian field, which 16-bit samples need");
    const bool attached = h.data_file == file;
    if (attached && !ended)
        throw Error(name, "the NRRD header never ends (no blank line before the data)");
    const uint64_t need = uint64_t(h.dims[0]) * h.dims[1] * h.dims[2] * scalar_bytes(h.type);
    std::error_code ec;
    const uint64_t size = std::filesystem::file_size(h.data_file, ec);
    if (ec)
        throw Error(h.data_file.string(), "cannot read the NRRD data file's size: " + ec.message());
    const uint64_t start = attached ? uint64_t(in.tellg()) : 0;
    h.data_offset = byte_skip == -1 ? (size >= need ? size - need : 0) : start + uint64_t(byte_skip);
    if (size < h.data_offset || size - h.data_offset != need)
        throw Error(h.data_file.string(), "holds " + std::to_string(size >= h.data_offset ? size - h.data_offset : 0)
                                              + " bytes of samples after the header, but " + std::to_string(h.dims[0])
                                              + "x" + std::to_string(h.dims[1]) + "x" + std::to_string(h.dims[2]) + " "
                                              + scalar_name(h.type) + " needs exactly " + std::to_string(need));
    return h;
}

Volume read_nrrd(const std::filesystem::path &file, const std::string &name)
{
    const NrrdHeader h = read_nrrd_header(file);
    Volume v(name, h.dims[0], h.dims[1], h.dims[2], h.type, h.aspect);
    std::ifstream in(h.data_file, std::ios::binary);
    if (!in)
        throw Error(h.data_file.string(), "cannot open the NRRD data");
    in.seekg(std::streamoff(h.data_offset));
    in.read(reinterpret_cast<char *>(v.bytes.data()), std::streamsize(v.bytes.size()));
    if (size_t(in.gcount()) != v.bytes.size())
        throw Error(h.data_file.string(), "short read of the NRRD data");
    if (scalar_bytes(h.type) == 2 && h.endian != native_byte_order())
        for (size_t i = 0; i + 1 < v.bytes.size(); i += 2)
            std::swap(v.bytes[i], v.bytes[i + 1]);
    return v;
}

Volume load_scene_volume(const SceneVolume &s, const std::string &shared_dir_option)
{
    if (s.builtin == "sphere")
        return make_sphere();
    if (s.builtin == "phantom")
        return make_phantom();
    if (s.builtin == "cthead") {
        const std::filesystem::path ct = cthead_path(shared_dir(shared_dir_option));
        std::error_code ec;
        if (!std::filesystem::exists(ct, ec))
            throw Error(ct.string(), "the CT head is not there (set --shared or VSH_SHARED_DIR to the folder holding "
                                     "data/cthead/)");
        return read_cthead(ct);
    }
    if (s.nrrd)
        return read_nrrd(s.path, s.name);
    return read_raw(s.path.string(), s.name, s.dims, s.type, s.endian, s.aspect);
}

} // namespace vsh
