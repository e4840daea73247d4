// nrrd_header_check.cpp - reads a NRRD header the way Teem splits it, bounded, and refuses what would make Teem hang or allocate without limit.
#include "io/nrrd_header_check.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <system_error>
#include <vector>

#include "base/error.hpp"
#include "base/parse.hpp"

namespace vsh {
namespace {

// Teem splits lines at "\n", "\r\n" and a lone "\r" (airOneLine) and a C string ends at NUL;
// the header ends at the first empty line (or at the end of a detached .nhdr).
struct HeaderLines {
    std::vector<std::string> lines;
    bool ended = false; // an empty line was seen
};

HeaderLines split_header(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw Error(path, "cannot open for reading");
    std::vector<char> head(nrrd_header_max_bytes + 1);
    in.read(head.data(), std::streamsize(head.size()));
    const size_t got = size_t(in.gcount());
    HeaderLines h;
    std::string line;
    size_t i = 0;
    for (; i < got; ++i) {
        const char c = head[i];
        if (c != '\n' && c != '\r') {
            line += c;
            if (line.size() > nrrd_header_max_line)
                throw Error(path, "a NRRD header line is longer than " + std::to_string(nrrd_header_max_line)
                                      + " bytes (not read: Teem 1.12 formats its messages into a fixed 1 KiB buffer)");
            continue;
        }
        if (c == '\r' && i + 1 < got && head[i + 1] == '\n')
            ++i;
        if (line.empty()) {
            h.ended = true;
            break;
        }
        if (h.lines.size() >= nrrd_header_max_lines)
            throw Error(path, "the NRRD header has more than " + std::to_string(nrrd_header_max_lines)
                                  + " lines (not read: Teem's key/value parsing slows quadratically)");
        h.lines.push_back(line.substr(0, line.find('\0')));
        line.clear();
    }
    if (!h.ended && got > nrrd_header_max_bytes)
        throw Error(path, "the NRRD header is longer than " + std::to_string(nrrd_header_max_bytes)
                              + " bytes (no blank line ends it)");
    if (!line.empty())
        h.lines.push_back(line.substr(0, line.find('\0')));
    return h;
}

std::string lower_no_space(const std::string &text)
{
    std::string out;
    for (unsigned char c : text)
        if (!std::isspace(c))
            out += static_cast<char>(std::tolower(c));
    return out;
}

std::string trim(const std::string &text)
{
    const char *space = " \t\v\f";
    const size_t first = text.find_first_not_of(space);
    if (first == std::string::npos)
        return std::string();
    return text.substr(first, text.find_last_not_of(space) - first + 1);
}

void check_sizes(const std::string &path, const std::string &value)
{
    uint64_t count = 1, longest = 0;
    bool overflow = false;
    std::istringstream words(value);
    std::string w;
    while (words >> w) {
        std::string digits = w[0] == '+' ? w.substr(1) : w;
        if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos)
            throw Error(path, "not a readable NRRD: sizes " + value + ": '" + w + "' is not a whole number");
        digits.erase(0, std::min(digits.find_first_not_of('0'), digits.size() - 1)); // 0008 is 8
        if (digits.size() > 19) // more digits than any 64-bit count has
            throw Error(path, "sizes " + value + ": " + w + " does not fit 64 bits");
        const uint64_t v = std::stoull(digits);
        longest = std::max(longest, v);
        if (v != 0 && count > std::numeric_limits<uint64_t>::max() / v)
            overflow = true;
        else
            count *= v;
    }
    if (overflow)
        throw Error(path, "sizes " + value + ": the voxel count overflows 64 bits");
    if (count > max_voxels())
        throw Error(path, "sizes " + value + ": " + std::to_string(count) + " voxels, over the limit of "
                              + std::to_string(max_voxels()) + " (--max-voxels or VSH_MAX_VOXELS)");
    if (longest > max_axis()) // before Teem reads (and inflates) the data
        throw Error(path, "sizes " + value + ": " + std::to_string(longest)
                              + " voxels along one axis, over the renderer's limit of " + std::to_string(max_axis())
                              + " per axis");
}

// "byte skip" (and "line skip"): -1 (byte skip only: the data end the file) or a whole number of
// at most 2^53; Teem reads the field with a C conversion that takes "1e300" as 1.
void check_skip(const std::string &path, const std::string &field_name, const std::string &value, bool minus_one)
{
    std::string digits = value[0] == '+' ? value.substr(1) : value;
    digits.erase(0, std::min(digits.find_first_not_of('0'), digits.size() == 0 ? 0 : digits.size() - 1)); // 007 is 7
    const bool whole = !digits.empty() && digits.find_first_not_of("0123456789") == std::string::npos;
    const bool ok = (minus_one && value == "-1")
                    || (whole && (digits.size() < 16 || (digits.size() == 16 && digits <= "9007199254740992")));
    if (!ok)
        throw Error(path, field_name + " '" + value + "': expected a whole number from " + (minus_one ? "-1" : "0")
                              + " to 2^53");
}

void check_data_file(const std::string &path, const std::string &value)
{
    if (value.rfind("LIST", 0) == 0 || value.find('%') != std::string::npos)
        throw Error(path, "detached data in several files (data file: " + value + ") is not read here");
    if (value == "-")
        throw Error(path, "its data file is standard input ('-'), which is not read here");
    std::filesystem::path data(value);
    if (data.is_relative())
        data = std::filesystem::path(path).parent_path() / data;
    std::error_code ec;
    const std::filesystem::file_status st = std::filesystem::status(data, ec);
    if (st.type() == std::filesystem::file_type::not_found)
        return; // Teem says it cannot open it
    if (ec)
        throw Error(path, "its data file " + data.string() + ": " + ec.message());
    if (st.type() != std::filesystem::file_type::regular)
        throw Error(path, "its data file " + data.string() + " is not a regular file");
}

} // namespace

void check_nrrd_header(const std::string &path)
{
    const HeaderLines h = split_header(path);
    if (h.lines.empty() || h.lines[0].rfind("NRRD000", 0) != 0)
        throw Error(path, "not a readable NRRD: the first line is not NRRD0001 .. NRRD0005");
    // Every line with a colon is looked at whatever its spacing ("data file:  x", "sizes:\t8"),
    // key/value lines included: stricter than Teem, never more lenient.
    for (size_t n = 1; n < h.lines.size(); ++n) {
        const std::string &line = h.lines[n];
        const size_t colon = line.find(':');
        if (line[0] == '#' || colon == std::string::npos)
            continue;
        const std::string field = lower_no_space(line.substr(0, colon));
        const std::string value = trim(line.substr(colon + 1));
        if (field == "sizes")
            check_sizes(path, value);
        else if (field == "datafile")
            check_data_file(path, value);
        else if (field == "byteskip")
            check_skip(path, "byte skip", value, true);
        else if (field == "lineskip")
            check_skip(path, "line skip", value, false);
    }
}

} // namespace vsh
