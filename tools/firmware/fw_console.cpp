// fw_console.cpp - reads the bare-metal demo's console log line by line into FwConsole.
#include "fw_console.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "base/error.hpp"

namespace vsh {
namespace {

bool starts_with(const std::string &s, const std::string &prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

uint32_t number(const std::string &path, const std::string &text, int base)
{
    size_t used = 0;
    unsigned long v = 0;
    try {
        v = std::stoul(text, &used, base);
    } catch (const std::exception &) {
        used = 0;
    }
    if (used == 0 || used != text.size() || v > 0xffffffffUL)
        throw Error(path, "not a number: \"" + text + "\"");
    return static_cast<uint32_t>(v);
}

// "key=value" -> value, for the expected key.
std::string field(const std::string &path, const std::string &token, const std::string &key)
{
    if (!starts_with(token, key + "="))
        throw Error(path, "expected " + key + "=..., got \"" + token + "\"");
    return token.substr(key.size() + 1);
}

void read_size(const std::string &path, const std::string &text, uint32_t &w, uint32_t &h)
{
    const size_t x = text.find('x');
    if (x == std::string::npos)
        throw Error(path, "not a WxH size: \"" + text + "\"");
    w = number(path, text.substr(0, x), 10);
    h = number(path, text.substr(x + 1), 10);
}

// "key=0xADDRESS+BYTES".
FwExtent read_extent(const std::string &path, const std::string &token, const std::string &key)
{
    const std::string v = field(path, token, key);
    const size_t plus = v.find('+');
    if (!starts_with(v, "0x") || plus == std::string::npos)
        throw Error(path, "expected " + key + "=0xADDRESS+BYTES, got \"" + token + "\"");
    FwExtent e;
    e.address = number(path, v.substr(2, plus - 2), 16);
    e.bytes = number(path, v.substr(plus + 1), 10);
    return e;
}

void read_row(const std::string &path, FwConsole &c, std::istringstream &in, uint32_t &next_row)
{
    std::string index, hex;
    in >> index >> hex;
    if (!c.has_image || number(path, index, 10) != next_row || next_row >= c.image_h)
        throw Error(path, "row " + index + " out of order (expected row " + std::to_string(next_row) + ")");
    if (hex.size() != size_t(c.image_w) * 6u)
        throw Error(path, "row " + index + " holds " + std::to_string(hex.size()) + " hex digits, not " +
                              std::to_string(size_t(c.image_w) * 6u));
    for (size_t i = 0; i < hex.size(); i += 2)
        c.image.push_back(static_cast<uint8_t>(number(path, hex.substr(i, 2), 16)));
    ++next_row;
}

} // namespace

FwConsole read_fw_console(const std::string &path)
{
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw Error(path, "is a directory, not a console log");
    std::ifstream file(path);
    if (!file)
        throw Error(path, "cannot open the console log");
    FwConsole c;
    uint32_t next_row = 0;
    std::string line;
    while (std::getline(file, line)) {
        std::istringstream in(line);
        std::string word;
        in >> word;
        if (word == "demo" && line != "demo ok" && !starts_with(line, "demo failed")) {
            c.banner = line;
        } else if (line == "demo ok") {
            c.ok = true;
        } else if (starts_with(line, "demo failed")) {
            c.failure = line;
        } else if (word == "volume") {
            std::string dims, kept, rle, ws;
            in >> dims >> kept >> rle >> ws;
            if (dims.size() < 3 || dims.substr(dims.size() - 2) != "^3")
                throw Error(path, "not a volume line: \"" + line + "\"");
            c.n = number(path, dims.substr(0, dims.size() - 2), 10);
            c.kept = number(path, field(path, kept, "kept"), 10);
            c.rle_bytes = number(path, field(path, rle, "rle_bytes"), 10);
            c.workspace = number(path, field(path, ws, "workspace"), 10);
            c.has_volume = true;
        } else if (word == "fault") {
            const size_t colon = line.find(": "), exp = line.rfind(" expected ");
            if (colon == std::string::npos || exp == std::string::npos || exp < colon)
                throw Error(path, "not a fault line: \"" + line + "\"");
            c.faults.push_back({line.substr(6, colon - 6), line.substr(colon + 2, exp - colon - 2), line.substr(exp + 10)});
        } else if (word == "frame") {
            std::string k, size, crc;
            in >> k >> size >> crc;
            const uint32_t f = number(path, k, 10);
            if (c.frame_crc.count(f))
                throw Error(path, "frame " + k + " listed twice");
            if (!c.frame_size.empty() && c.frame_size != size)
                throw Error(path, "frame " + k + " is " + size + ", the others " + c.frame_size);
            c.frame_size = size;
            c.frame_crc[f] = number(path, field(path, crc, "crc32"), 16);
        } else if (word == "count") {
            std::string k, ticks;
            in >> k >> ticks;
            c.frame_count[number(path, k, 10)] = number(path, ticks, 10);
        } else if (word == "calibration") {
            std::string instructions, word1, ticks;
            in >> instructions >> word1 >> ticks;
            c.calibration_instructions = number(path, instructions, 10);
            c.calibration_ticks = number(path, ticks, 10);
        } else if (word == "image") {
            std::string k, size;
            in >> k >> size;
            if (c.has_image)
                throw Error(path, "a second image");
            c.image_frame = number(path, k, 10);
            read_size(path, size, c.image_w, c.image_h);
            c.has_image = true;
        } else if (word == "row") {
            read_row(path, c, in, next_row);
        } else if (word == "stack") {
            std::string used, n, of, m;
            in >> used >> n >> of >> m;
            c.stack_used = number(path, n, 10);
            c.stack_size = number(path, m, 10);
            c.stack_reported = true;
        } else if (word == "placement") {
            std::string way, tables, materials, streams, calls, rest;
            in >> way >> tables >> materials >> streams >> calls >> rest;
            if (c.has_placement)
                throw Error(path, "a second placement line");
            if (!rest.empty())
                throw Error(path, "placement line ends in \"" + rest + "\"");
            c.way = number(path, field(path, way, "way"), 10);
            c.tables = read_extent(path, tables, "tables");
            c.materials = read_extent(path, materials, "materials");
            c.streams = read_extent(path, streams, "streams");
            c.stream_calls = number(path, field(path, calls, "calls"), 10);
            c.has_placement = true;
        } else if (word == "exception") {
            c.exception = line;
        } else if (word == "halt") {
            std::string code;
            in >> code;
            c.halt_code = static_cast<int>(number(path, code, 10));
            c.halted = true;
        }
    }
    if (c.has_image && next_row != c.image_h)
        throw Error(path, "the image stops after " + std::to_string(next_row) + " of " + std::to_string(c.image_h) +
                              " rows");
    return c;
}

} // namespace vsh
