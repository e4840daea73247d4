// parse.cpp - parsing of the tool's option values, each error naming the option and the bad text.
#include "parse.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "error.hpp"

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

} // namespace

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
    return v;
}

std::array<double, 3> parse_vector(const std::string &text, const std::string &option)
{
    const auto v = three_numbers(text, ',', option, "0.3,0.5,0.81");
    if (v[0] == 0.0 && v[1] == 0.0 && v[2] == 0.0)
        throw Error(option, "the zero vector has no direction");
    return v;
}

} // namespace vsh
