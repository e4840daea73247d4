// raw_io.cpp - reading and writing raw volume files, with exact size checks and byte swapping.
#include "io/raw_io.hpp"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <system_error>
#include <utility>

#include "base/atomic_file.hpp"
#include "base/error.hpp"
#include "base/parse.hpp"
#include "base/progress.hpp"
#include "base/sys_io.hpp"

namespace vsh {
namespace {

void swap_pairs(std::vector<uint8_t> &bytes)
{
    for (size_t i = 0; i + 1 < bytes.size(); i += 2)
        std::swap(bytes[i], bytes[i + 1]);
}

} // namespace

Volume read_raw(const std::string &path, const std::string &name, const std::array<uint32_t, 3> &dims,
                vsh_scalar type, ByteOrder order, const std::array<double, 3> &aspect, uint64_t header_bytes)
{
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw Error(path, ec ? ec.message() : "no such regular file");
    const auto size = std::filesystem::file_size(path, ec);
    if (ec)
        throw Error(path, "cannot read its size: " + ec.message());

    const size_t bytes_per = scalar_bytes(type);
    if (bytes_per == 0)
        throw Error(path, "unknown sample type");
    // Sizes first, allocation after: dimensions that lie must not reach the allocator.
    const uint64_t voxels = check_voxel_count(path, dims[0], dims[1], dims[2], bytes_per);
    const uint64_t samples = voxels * bytes_per;
    if (header_bytes > std::numeric_limits<uint64_t>::max() - samples)
        throw Error(path, "--header-bytes " + std::to_string(header_bytes) + " is too large");
    const uint64_t want = header_bytes + samples;
    const std::string header = header_bytes ? " after a " + std::to_string(header_bytes) + "-byte header" : "";
    if (size != want)
        throw Error(path, "file is " + std::to_string(size) + " bytes, but " + std::to_string(dims[0]) + "x"
                              + std::to_string(dims[1]) + "x" + std::to_string(dims[2]) + " " + scalar_name(type) + header
                              + " needs exactly " + std::to_string(want) + " bytes (" + std::to_string(voxels)
                              + " voxels x " + std::to_string(bytes_per) + (header_bytes ? " + the header" : "") + ")"
                              + (size < want ? ": truncated, or the dimensions are wrong" : ""));
    Volume volume(name, dims[0], dims[1], dims[2], type, aspect);

    const int fd = sys::open(path.c_str(), O_RDONLY);
    if (fd < 0)
        throw Error(path, std::string("cannot open for reading: ") + std::strerror(errno));
    try {
        if (header_bytes > 0 && ::lseek(fd, static_cast<off_t>(header_bytes), SEEK_SET) < 0)
            throw Error(path, std::string("cannot skip the header: ") + std::strerror(errno));
        sys::read_all(fd, volume.bytes.data(), volume.bytes.size(), path);
    } catch (...) {
        sys::close(fd);
        throw;
    }
    sys::close(fd);
    if (scalar_bytes(type) == 2 && order != native_byte_order())
        swap_pairs(volume.bytes);
    return volume;
}

void write_raw(const Volume &volume, const std::string &path, ByteOrder order)
{
    const std::filesystem::path target(path);
    const std::filesystem::path folder = target.has_parent_path() ? target.parent_path() : ".";
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec))
        throw Error(path, "folder " + folder.string() + " does not exist");

    std::vector<uint8_t> bytes = volume.bytes;
    if (scalar_bytes(volume.type) == 2 && order != native_byte_order())
        swap_pairs(bytes);

    AtomicFile file(path);
    file.append(bytes.data(), bytes.size());
    file.commit();
}

std::optional<Volume> read_raw_option(const RawVolumeArgs &a)
{
    if (!a.raw.empty()) {
        if (a.dims.empty())
            throw Error("--dims", "required with --raw (e.g. --dims 256x256x113)");
        if (a.type.empty())
            throw Error("--type", "required with --raw (u8, s8, u16 or s16)");
        const auto dims = parse_dims(a.dims, "--dims");
        const vsh_scalar type = parse_scalar(a.type, "--type");
        const ByteOrder order = parse_byte_order(a.endian, "--endian");
        const auto aspect = parse_aspect(a.aspect, "--aspect");
        gradient_weights(aspect, "--aspect");
        progress("reading " + a.raw);
        const std::string stem = std::filesystem::path(a.raw).stem().string();
        const uint64_t header = a.header_bytes.empty() ? 0 : parse_header_bytes(a.header_bytes, "--header-bytes");
        return read_raw(a.raw, "raw_" + stem, dims, type, order, aspect, header);
    }
    if (!a.dims.empty() || !a.type.empty() || !a.header_bytes.empty())
        throw Error(!a.header_bytes.empty() ? "--header-bytes" : a.dims.empty() ? "--type" : "--dims",
                    "only means something with --raw FILE");
    return std::nullopt;
}

} // namespace vsh
