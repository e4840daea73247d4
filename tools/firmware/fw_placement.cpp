// fw_placement.cpp - fwcheck's placement rule (fw_placement.hpp), in set space of the reported way.
#include "fw_placement.hpp"

#include <cstdint>

#include "base/error.hpp"

extern "C" {
#include "vsh_placement.h"
}

namespace vsh {

std::string check_placement(const std::string &log, const FwConsole &c)
{
    if (!c.has_placement)
        throw Error(log, "no placement line (an image built with FW_DEMO_PLACED=1 prints one)");
    const uint32_t way = c.way;
    if (way < VSH_PLACE_ALIGN || (way & (way - 1u)) != 0)
        throw Error(log, "placement: way " + std::to_string(way) + " is not a power of two of at least 64");
    const uintptr_t t = c.tables.address;
    if (t % VSH_PLACE_ALIGN != 0)
        throw Error(log, "placement: the tables at " + std::to_string(t) + " are not on a " +
                             std::to_string(VSH_PLACE_ALIGN) + "-byte boundary (the rule colours in those units)");
    const uint32_t m_at = vsh_place_offset(c.materials.address, t, way);
    const uint32_t m_want = (0u - vsh_place_round(c.materials.bytes)) & (way - 1u);
    if (m_at != m_want)
        throw Error(log, "placement: the material table is at set offset " + std::to_string(m_at) +
                             " from the tables, not " + std::to_string(m_want) + " (just before them)");
    uint32_t begin = 0, length = 0;
    if (!vsh_place_window(way, c.materials.bytes, c.tables.bytes, &begin, &length))
        throw Error(log, "placement: material table and tables leave no window in a " + std::to_string(way) + " B way");
    const FwExtent &s = c.streams;
    if (c.stream_calls == 0 || s.address == 0 || s.bytes == 0)
        throw Error(log, "placement: no shade call was seen");
    if (!vsh_place_in_window(s.address, s.bytes, t, begin, length, way))
        throw Error(log, "placement: the shade streams [set offset " +
                             std::to_string(vsh_place_offset(s.address, t, way)) + " + " + std::to_string(s.bytes) +
                             ") from the tables leave the window [" + std::to_string(begin) + " + " +
                             std::to_string(length) + ")");
    return "placement checked (materials at -" + std::to_string(vsh_place_round(c.materials.bytes)) +
           ", streams of " + std::to_string(c.stream_calls) + " calls: " + std::to_string(s.bytes) + " B in the " +
           std::to_string(length) + " B window at +" + std::to_string(begin) + " of every " + std::to_string(way) +
           " B from the tables)";
}

} // namespace vsh
