// fw_console.hpp - the bare-metal demo's console log (tools/firmware/demo_main.c's protocol), read into fields.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace vsh {

struct FwFault {
    std::string what, got, expected;
};

// One placed buffer of the "placement" line: "name=0xADDRESS+BYTES".
struct FwExtent {
    uint32_t address = 0, bytes = 0;
};

struct FwConsole {
    std::string banner;                      // "demo <machine> tables=<rom|ram>"
    bool has_volume = false;
    uint32_t n = 0, kept = 0, rle_bytes = 0, workspace = 0;
    std::vector<FwFault> faults;
    std::map<uint32_t, uint32_t> frame_crc;  // frame K -> crc32
    std::map<uint32_t, uint32_t> frame_count; // frame K -> CP0 Count ticks (boards with one)
    uint32_t calibration_instructions = 0, calibration_ticks = 0; // the known loop, boards with a counter
    std::string frame_size;                  // "WxH" of the frame lines (all must agree)
    bool has_image = false;
    uint32_t image_frame = 0, image_w = 0, image_h = 0;
    std::vector<uint8_t> image;              // image_w x image_h x 3, rows in order
    uint32_t stack_used = 0, stack_size = 0;
    bool stack_reported = false;
    bool has_placement = false;              // the "placement ..." line (FW_DEMO_PLACED images)
    uint32_t way = 0;
    FwExtent tables, materials;
    FwExtent streams;                        // every byte the shade calls read (voxels) or wrote (colours)
    uint32_t stream_calls = 0;               // the shade calls that extent covers
    std::string exception;                   // the "exception ..." line, if any
    std::string failure;                     // a "demo failed: ..." line, if any
    bool ok = false;                         // "demo ok" seen
    bool halted = false;
    int halt_code = 0;
};

// Reads the log; throws Error(path, ...) for a line of the protocol that is malformed (a row of
// the wrong length or out of order, a bad hex digit, a frame listed twice).
FwConsole read_fw_console(const std::string &path);

} // namespace vsh
