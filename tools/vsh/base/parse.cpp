// parse.cpp - parsing of the tool's option values, each error naming the option and the bad text; the voxel limit.
#include "base/parse.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <vector>

#include "base/error.hpp"
#include "base/volume.hpp"

namespace vsh {
namespace {

std::vector<std::string> split(const std::string &text, char sep)
{
    std::vector<std::string> parts(1);
    for (char c : text) {
        if (c == sep)
            parts.emplace_back();
        else
            parts.back() += c;
    }
    return parts;
}

bool to_u32(const std::string &s, uint32_t &out)
{
    if (s.empty() || s.size() > 10)
        return false;
    unsigned long long v = 0;
    for (char c : s) {
        if (c < '0' || c > '9')
            return false;
        v = v * 10 + static_cast<unsigned>(c - '0');
    }
    if (v > 0xFFFFFFFFull)
        return false;
    out = static_cast<uint32_t>(v);
    return true;
}

bool to_double(const std::string &s, double &out)
{
    if (s.empty())
        return false;
    char *end = nullptr;
    errno = 0;
    out = std::strtod(s.c_str(), &end);
    return errno == 0 && end == s.c_str() + s.size() && std::isfinite(out);
}

std::array<double, 3> three_numbers(const std::string &text, char sep, const std::string &option,
                                    const std::string &example)
{
    const auto parts = split(text, sep);
    std::array<double, 3> v{};
    if (parts.size() != 3)
        throw Error(option, "expected three numbers like " + example + ", got '" + text + "'");
    for (size_t i = 0; i < 3; ++i)
        if (!to_double(parts[i], v[i]))
            throw Error(option, "'" + parts[i] + "' is not a number (in '" + text + "')");
    return v;
}

uint64_t limit_in_force = 0; // 0: not read from the environment yet

// A whole number 1 .. 2^48 from text, or 0 when it is not one.
uint64_t to_limit(const std::string &s)
{
    if (s.empty() || s.size() > 15)
        return 0;
    uint64_t v = 0;
    for (char c : s) {
        if (c < '0' || c > '9')
            return 0;
        v = v * 10 + static_cast<unsigned>(c - '0');
    }
    return v <= (uint64_t(1) << 48) ? v : 0;
}

} // namespace

uint64_t max_voxels()
{
    if (limit_in_force == 0) {
        const char *env = std::getenv("VSH_MAX_VOXELS");
        if (env && *env) {
            limit_in_force = to_limit(env);
            if (limit_in_force == 0)
                throw Error("VSH_MAX_VOXELS", "'" + std::string(env) + "' is not a whole number 1 .. 2^48");
        } else {
            limit_in_force = default_max_voxels;
        }
    }
    return limit_in_force;
}

void set_max_voxels(uint64_t limit) { limit_in_force = limit; }

uint64_t parse_max_voxels(const std::string &text, const std::string &option)
{
    const uint64_t v = to_limit(text);
    if (v == 0)
        throw Error(option, "expected a whole number of voxels 1 .. 2^48, got '" + text + "'");
    return v;
}

uint64_t parse_header_bytes(const std::string &text, const std::string &option)
{
    if (text.empty() || text.size() > 13 || text.find_first_not_of("0123456789") != std::string::npos)
        throw Error(option, "expected a whole number of bytes 0 .. 2^40, got '" + text + "'");
    const uint64_t v = std::stoull(text);
    if (v > (uint64_t(1) << 40))
        throw Error(option, "expected a whole number of bytes 0 .. 2^40, got '" + text + "'");
    return v;
}

uint32_t axis_limit_in_force = std::numeric_limits<uint32_t>::max();

void set_max_axis(uint32_t limit) { axis_limit_in_force = limit; }
uint32_t max_axis() { return axis_limit_in_force; }

uint64_t check_voxel_count(const std::string &subject, uint64_t nx, uint64_t ny, uint64_t nz, uint64_t bytes_per)
{
    const std::string dims = std::to_string(nx) + "x" + std::to_string(ny) + "x" + std::to_string(nz);
    if (nx == 0 || ny == 0 || nz == 0)
        throw Error(subject, "dimensions " + dims + ": every dimension must be at least 1");
    const uint64_t top = std::numeric_limits<uint64_t>::max();
    if (ny > top / nx || nz > top / (nx * ny))
        throw Error(subject, "dimensions " + dims + ": the voxel count overflows 64 bits");
    const uint64_t count = nx * ny * nz;
    const uint64_t size_max = std::numeric_limits<size_t>::max();
    if (bytes_per != 0 && count > size_max / bytes_per)
        throw Error(subject, "dimensions " + dims + ": " + std::to_string(count) + " voxels x " + std::to_string(bytes_per)
                                 + " bytes overflows size_t");
    if (count > max_voxels())
        throw Error(subject, "dimensions " + dims + ": " + std::to_string(count) + " voxels, over the limit of "
                                 + std::to_string(max_voxels()) + " (--max-voxels or VSH_MAX_VOXELS)");
    const uint64_t axes[3] = {nx, ny, nz};
    for (int a = 0; a < 3; ++a)
        if (axes[a] > axis_limit_in_force)
            throw Error(subject, "dimensions " + dims + ": axis " + "xyz"[a] + " is " + std::to_string(axes[a])
                                     + " voxels long, over the renderer's limit of " + std::to_string(axis_limit_in_force)
                                     + " per axis");
    return count;
}

std::array<uint32_t, 3> parse_dims(const std::string &text, const std::string &option)
{
    const auto parts = split(text, 'x');
    if (parts.size() != 3)
        throw Error(option, "expected NXxNYxNZ like 256x256x113, got '" + text + "'");
    std::array<uint32_t, 3> d{};
    for (size_t i = 0; i < 3; ++i) {
        if (!to_u32(parts[i], d[i]))
            throw Error(option, "'" + parts[i] + "' is not a whole number (in '" + text + "')");
        if (d[i] == 0)
            throw Error(option, "every dimension must be at least 1, got '" + text + "'");
    }
    return d;
}

vsh_scalar parse_scalar(const std::string &text, const std::string &option)
{
    if (text == "u8") return VSH_SCALAR_U8;
    if (text == "s8") return VSH_SCALAR_S8;
    if (text == "u16") return VSH_SCALAR_U16;
    if (text == "s16") return VSH_SCALAR_S16;
    throw Error(option, "unknown type '" + text + "' (known: u8, s8, u16, s16)");
}

ByteOrder parse_byte_order(const std::string &text, const std::string &option)
{
    if (text == "little" || text == "le") return ByteOrder::little;
    if (text == "big" || text == "be") return ByteOrder::big;
    throw Error(option, "unknown byte order '" + text + "' (known: little, big)");
}

std::array<double, 3> parse_aspect(const std::string &text, const std::string &option)
{
    const auto v = three_numbers(text, ':', option, "1:1:2");
    for (double s : v)
        if (!(s > 0.0))
            throw Error(option, "every spacing must be positive, got '" + text + "'");
    // Every source's --aspect meets the same rule the volumes' own spacings do (integer
    // gradient-weight ratios), so none is rounded or clamped without a word.
    gradient_weights(v, option);
    return v;
}

std::array<double, 3> parse_vector(const std::string &text, const std::string &option)
{
    auto v = three_numbers(text, ',', option, "0.3,0.5,0.81");
    const double largest = std::max({std::fabs(v[0]), std::fabs(v[1]), std::fabs(v[2])});
    if (largest == 0.0)
        throw Error(option, "the zero vector has no direction");
    for (double &c : v)
        c /= largest; // finite (to_double takes no inf), so |c| <= 1 exactly where it was largest
    return v;
}

std::vector<std::string> split_list(const std::string &text, char sep)
{
    std::vector<std::string> out;
    size_t start = 0;
    while (true) {
        const size_t end = text.find(sep, start);
        out.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
        if (end == std::string::npos)
            return out;
        start = end + 1;
    }
}

std::vector<std::string> split_nonempty(const std::string &text, char sep)
{
    std::vector<std::string> out = split_list(text, sep);
    out.erase(std::remove(out.begin(), out.end(), std::string()), out.end());
    return out;
}

} // namespace vsh
