// parse.hpp - parsing of the tool's option values (dims, scalar type, byte order, aspect, vectors) and the input voxel limit.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "base/byte_order.hpp"
#include "base/vsh_api.hpp"

namespace vsh {

// Each throws Error(option, "...") naming the option and what is wrong with its value.
std::array<uint32_t, 3> parse_dims(const std::string &text, const std::string &option);  // "256x256x113"
vsh_scalar parse_scalar(const std::string &text, const std::string &option);             // u8 s8 u16 s16
ByteOrder parse_byte_order(const std::string &text, const std::string &option);          // little | big
std::array<double, 3> parse_aspect(const std::string &text, const std::string &option);  // "1:1:2"
// A direction "0.3,0.5,0.81": not all zero, returned scaled so its largest component is +-1
// (so 1e308,1e308,1e308 is 1,1,1, and a length computed from it cannot overflow).
std::array<double, 3> parse_vector(const std::string &text, const std::string &option);
uint64_t parse_header_bytes(const std::string &text, const std::string &option);          // 0 .. 2^40, digits only

// A list "a,b,c" split at every sep.  split_list keeps empty items (so a caller can refuse
// "a,,b"); split_nonempty drops them ("a,,b," gives a and b).
std::vector<std::string> split_list(const std::string &text, char sep);
std::vector<std::string> split_nonempty(const std::string &text, char sep);

// The most voxels a reader accepts from any input file (raw, NRRD, .vshn, slice stacks, DICOM):
// --max-voxels N where a command has it, else $VSH_MAX_VOXELS, else 2^30 (1024^3).  Checked
// before a reader allocates anything, so a header that lies about its size cannot exhaust memory.
constexpr uint64_t default_max_voxels = uint64_t(1) << 30;
uint64_t max_voxels();                  // the limit in force (reads $VSH_MAX_VOXELS the first time)
void set_max_voxels(uint64_t limit);    // from --max-voxels; 0 is refused by parse_max_voxels
uint64_t parse_max_voxels(const std::string &text, const std::string &option); // 1 .. 2^48

// The longest axis a reader accepts: no limit unless a command that renders sets one (vsh render
// sets VSH_RENDER_DIM_MAX, the renderer's limit), so a volume it cannot draw is refused, naming
// the file and the axis, before any voxel is read or decoded.
void set_max_axis(uint32_t limit);
uint32_t max_axis();

// Throws Error(subject, ...) when an axis is longer than max_axis(), when nx * ny * nz does not fit 64 bits, when nx * ny * nz * bytes_per
// (bytes_per: the reader's largest per-voxel need) does not fit size_t, or when the count is above
// max_voxels().  Returns the count.
uint64_t check_voxel_count(const std::string &subject, uint64_t nx, uint64_t ny, uint64_t nz, uint64_t bytes_per);

} // namespace vsh
