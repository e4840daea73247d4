// plan_volume.hpp - a scene file's volume: built-in, raw or NRRD, read with the tool's volume readers.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>

#include "byte_order.hpp"
#include "scene_json.hpp"
#include "volume.hpp"

namespace vsh {

// What an NRRD header says.  Read: magic NRRD0001 .. NRRD0005; "type" (the 8- and 16-bit integer
// types under any of their NRRD names), "dimension: 3", "sizes", "endian", "encoding: raw",
// "spacings" or "space directions" (the voxel spacing), "data file" (detached data, relative to
// the header; otherwise the data follows the blank line ending the header), "byte skip" (>= 0).
// Other fields are ignored; "line skip", other encodings and "data file: LIST" are refused.
struct NrrdHeader {
    std::array<uint32_t, 3> dims{};
    vsh_scalar type = VSH_SCALAR_U8;
    ByteOrder endian = ByteOrder::little;
    std::array<double, 3> aspect{1.0, 1.0, 1.0};
    std::filesystem::path data_file; // the header's own file when attached
    uint64_t data_offset = 0;        // bytes before the samples in data_file
};

// Throws Error(file, "line N: what is wrong").
NrrdHeader read_nrrd_header(const std::filesystem::path &file);
Volume read_nrrd(const std::filesystem::path &file, const std::string &name);

// The scene's volume: sphere and phantom generated, cthead read from the shared folder
// (shared_dir: explicit, else $VSH_SHARED_DIR, else ../shared), a file by its format.
Volume load_scene_volume(const SceneVolume &volume, const std::string &shared_dir_option);

} // namespace vsh
