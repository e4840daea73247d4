// nvol_io.cpp - .vshn files through the library's own header parser and codec, with a message for every failure.
#include "io/nvol_io.hpp"

#include <filesystem>
#include <fstream>
#include <limits>
#include <system_error>

#include "base/atomic_file.hpp"
#include "base/error.hpp"
#include "base/parse.hpp"
#include "base/volume.hpp"
#include "base/vsh_api.hpp"

namespace vsh {

std::string NormalizedVolume::dims_string() const
{
    return std::to_string(nx) + "x" + std::to_string(ny) + "x" + std::to_string(nz);
}

namespace {

uint32_t be32(const uint8_t *p)
{
    return static_cast<uint32_t>(p[0]) << 24 | static_cast<uint32_t>(p[1]) << 16 | static_cast<uint32_t>(p[2]) << 8 | p[3];
}

// Says which header field is wrong (the library only says RANGE).
std::string header_fault(const uint8_t *h)
{
    static const char magic[7] = {'V', 'S', 'H', 'N', 'V', 'O', 'L'};
    for (size_t i = 0; i < sizeof magic; ++i)
        if (h[i] != static_cast<uint8_t>(magic[i]))
            return "not a normalized volume (the file does not start with \"VSHNVOL\")";
    if (h[7] != 1 && h[7] != 2)
        return "unknown .vshn version " + std::to_string(h[7]) + " (this tool reads versions 1 and 2)";
    if (h[8] > 1)
        return "bad payload byte order code " + std::to_string(h[8]) + " (0 big, 1 little)";
    if (h[9] != 1)
        return "unknown voxel format " + std::to_string(h[9]) + " (1 is the 32-bit word of voxel.h)";
    if (h[7] == 1 && (h[10] || h[11] || h[28] || h[29] || h[30] || h[31]))
        return "reserved header bytes are not zero";
    if (h[7] == 2 && ((!h[10] && !h[11]) || (!h[28] && !h[29]) || (!h[30] && !h[31])))
        return "a voxel spacing in the version 2 header is zero";
    if (be32(h + 12) == 0 || be32(h + 16) == 0 || be32(h + 20) == 0)
        return "a dimension is zero (" + std::to_string(be32(h + 12)) + "x" + std::to_string(be32(h + 16)) + "x"
             + std::to_string(be32(h + 20)) + ")";
    return "bad header";
}

} // namespace

NormalizedVolume read_nvol(const std::string &path)
{
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw Error(path, ec ? ec.message() : "no such regular file");
    const auto size = std::filesystem::file_size(path, ec);
    if (ec)
        throw Error(path, "cannot read its size: " + ec.message());
    if (size < VSH_NVOL_HEADER_BYTES)
        throw Error(path, "file is " + std::to_string(size) + " bytes, shorter than the "
                              + std::to_string(VSH_NVOL_HEADER_BYTES) + "-byte .vshn header");

    // The header first: the payload is read only once its size is known to match the file.
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw Error(path, "cannot open for reading");
    uint8_t header[VSH_NVOL_HEADER_BYTES];
    in.read(reinterpret_cast<char *>(header), sizeof header);
    if (static_cast<size_t>(in.gcount()) != sizeof header)
        throw Error(path, "short read of the header: got " + std::to_string(in.gcount()) + " bytes");

    const uint32_t nx = be32(header + 12), ny = be32(header + 16), nz = be32(header + 20);
    const std::string dims = std::to_string(nx) + "x" + std::to_string(ny) + "x" + std::to_string(nz);
    const size_t file_bytes = size > std::numeric_limits<size_t>::max() ? std::numeric_limits<size_t>::max()
                                                                         : static_cast<size_t>(size);
    vsh_nvol_info info{};
    const vsh_status st = vsh_nvol_parse_header(header, file_bytes, &info);
    if (st == VSH_ERR_RANGE)
        throw Error(path, header_fault(header));
    // Header integers are big-endian; a writer that used its own little-endian order is common,
    // and then the byte-swapped dimensions fit the file exactly.
    const auto swapped = [](uint32_t v) { return (v >> 24) | ((v >> 8) & 0xFF00u) | ((v << 8) & 0xFF0000u) | (v << 24); };
    const unsigned __int128 want_swapped = VSH_NVOL_HEADER_BYTES
                                         + (unsigned __int128)4u * swapped(nx) * swapped(ny) * swapped(nz);
    const std::string little = want_swapped == size ? ": the header's dimensions are little-endian (they must be big-endian)" : "";
    if (st == VSH_ERR_OVERFLOW)
        throw Error(path, "its dimensions " + dims + " are too large for this host (the byte count overflows size_t)" + little);
    if (st == VSH_ERR_SIZE) {
        const unsigned long long want = VSH_NVOL_HEADER_BYTES + 4ull * nx * ny * nz;
        throw Error(path, "file is " + std::to_string(size) + " bytes, but its header (" + dims + ") needs exactly "
                              + std::to_string(want) + (little.empty() ? " (truncated or padded)" : little));
    }
    check(st, "vsh_nvol_parse_header", path);
    check_voxel_count(path, nx, ny, nz, 4);

    std::vector<uint8_t> payload(info.voxels * 4u);
    in.read(reinterpret_cast<char *>(payload.data()), static_cast<std::streamsize>(payload.size()));
    if (static_cast<size_t>(in.gcount()) != payload.size())
        throw Error(path, "short read: got " + std::to_string(in.gcount()) + " of " + std::to_string(payload.size())
                              + " payload bytes");

    NormalizedVolume v;
    v.name = std::filesystem::path(path).stem().string();
    v.nx = info.nx;
    v.ny = info.ny;
    v.nz = info.nz;
    v.file_order = info.byte_order == VSH_NVOL_LITTLE_ENDIAN ? ByteOrder::little : ByteOrder::big;
    if (info.version >= 2)
        v.aspect = std::array<double, 3>{info.spacing[0] / 256.0, info.spacing[1] / 256.0, info.spacing[2] / 256.0};
    v.words.resize(info.voxels);
    check(vsh_nvol_decode(&info, payload.data(), payload.size(), 0, info.voxels, v.words.data(), 4 * v.words.size()),
          "vsh_nvol_decode", path);
    const uint32_t sum = vsh_fnv1a_words(VSH_FNV_OFFSET, v.words.data(), v.words.size());
    if (sum != info.checksum)
        throw Error(path, "payload checksum does not match the header (stored " + std::to_string(info.checksum)
                              + ", computed " + std::to_string(sum) + "): the file is damaged, or its payload byte order "
                              "is not the one byte 8 says");
    return v;
}

void write_nvol(const NormalizedVolume &v, const std::string &path)
{
    if (v.nx == 0 || v.ny == 0 || v.nz == 0)
        throw Error(path, "cannot write a volume with a zero dimension (" + v.dims_string() + ")");
    if (v.words.size() != v.voxels())
        throw Error(path, "internal: " + std::to_string(v.words.size()) + " words for " + v.dims_string());
    const uint32_t order = v.file_order == ByteOrder::little ? VSH_NVOL_LITTLE_ENDIAN : VSH_NVOL_BIG_ENDIAN;
    std::vector<uint8_t> bytes(VSH_NVOL_HEADER_BYTES + 4 * v.words.size());
    if (v.aspect) {
        const std::array<uint16_t, 3> spacing = render_spacing(*v.aspect, path);
        check(vsh_nvol_make_header_spaced(v.nx, v.ny, v.nz, order, spacing.data(), v.words.data(),
                                          v.words.size(), bytes.data()),
              "vsh_nvol_make_header_spaced", path);
    } else {
        check(vsh_nvol_make_header(v.nx, v.ny, v.nz, order, v.words.data(), v.words.size(), bytes.data()),
              "vsh_nvol_make_header", path);
    }
    check(vsh_nvol_encode(order, v.words.data(), v.words.size(), bytes.data() + VSH_NVOL_HEADER_BYTES,
                          bytes.size() - VSH_NVOL_HEADER_BYTES),
          "vsh_nvol_encode", path);

    const std::filesystem::path target(path);
    const std::filesystem::path folder = target.has_parent_path() ? target.parent_path() : ".";
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec))
        throw Error(path, "folder " + folder.string() + " does not exist");
    AtomicFile file(path);
    file.append(bytes.data(), bytes.size());
    file.commit();
}

} // namespace vsh
