// fuzz_nvol.cpp - libFuzzer target: the input as a .vshn file through read_nvol, and as a buffer through the library's nvol.h parser.
//
// Every failure must be a vsh::Error or a library status; what is accepted must be consistent:
// exactly header + 4 bytes per voxel, the stored checksum, and an encode that gives the bytes back.
#include <cstring>
#include <vector>

#include "base/error.hpp"
#include "fuzz_support.hpp"
#include "base/vsh_api.hpp"
#include "io/nvol_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    // The library alone, on the buffer as it is.
    vsh_nvol_info info{};
    if (size >= VSH_NVOL_HEADER_BYTES && vsh_nvol_parse_header(data, size, &info) == VSH_OK) {
        if (info.voxels != size_t(info.nx) * info.ny * info.nz || size != VSH_NVOL_HEADER_BYTES + 4 * info.voxels)
            fuzz::violated("vsh_nvol_parse_header accepted a size that does not match the dimensions");
        std::vector<uint32_t> words(info.voxels);
        if (vsh_nvol_decode(&info, data + VSH_NVOL_HEADER_BYTES, size - VSH_NVOL_HEADER_BYTES, 0, info.voxels,
                            words.data(), 4 * words.size()) != VSH_OK)
            fuzz::violated("vsh_nvol_decode refused a payload its parser accepted");
        std::vector<uint8_t> again(4 * info.voxels);
        if (vsh_nvol_encode(info.byte_order, words.data(), words.size(), again.data(), again.size()) != VSH_OK
            || (!again.empty() && std::memcmp(again.data(), data + VSH_NVOL_HEADER_BYTES, again.size()) != 0))
            fuzz::violated("vsh_nvol_encode does not give the decoded payload back");
        // One word past the end must be refused.
        uint32_t extra = 0;
        if (vsh_nvol_decode(&info, data + VSH_NVOL_HEADER_BYTES, size - VSH_NVOL_HEADER_BYTES, info.voxels, 1, &extra,
                            sizeof extra) != VSH_ERR_RANGE)
            fuzz::violated("vsh_nvol_decode read past the payload");
    }

    // The tool's reader, on the same bytes as a file.
    const std::string path = fuzz::write_input("input.vshn", data, size);
    try {
        const vsh::NormalizedVolume v = vsh::read_nvol(path);
        if (v.words.size() != v.voxels() || size != VSH_NVOL_HEADER_BYTES + 4 * v.words.size())
            fuzz::violated("read_nvol accepted a file whose size does not match its header");
        if (v.voxels() > vsh::max_voxels())
            fuzz::violated("read_nvol accepted more voxels than the limit");
        uint32_t stored = 0;
        for (int i = 24; i < 28; ++i)
            stored = stored << 8 | data[i];
        if (vsh_fnv1a_words(VSH_FNV_OFFSET, v.words.data(), v.words.size()) != stored)
            fuzz::violated("read_nvol accepted a payload whose checksum is not the stored one");
    } catch (const vsh::Error &) {
    }
    return 0;
}
