// fuzz_support.hpp - what the reader fuzz targets share: a private temp folder, the input as a file, the voxel limit.
#pragma once

#include <cstddef>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "base/parse.hpp"
#include "base/volume.hpp"

namespace fuzz {

// One private folder per process, removed at exit; readers that take a path read from it.
inline const std::filesystem::path &temp_dir()
{
    static const std::filesystem::path dir = [] {
        char tmpl[] = "/tmp/vsh_fuzz_XXXXXX";
        const char *p = ::mkdtemp(tmpl);
        if (!p) {
            std::perror("mkdtemp");
            std::abort();
        }
        static std::filesystem::path kept = p;
        std::atexit([] {
            std::error_code ec;
            std::filesystem::remove_all(kept, ec);
        });
        // Small inputs only: keep every reader's allocations far below libFuzzer's malloc limit.
        vsh::set_max_voxels(uint64_t(1) << 22);
        return kept;
    }();
    return dir;
}

// Writes the bytes to temp_dir()/name (replacing it) and returns the path.
inline std::string write_input(const std::string &name, const uint8_t *data, size_t size)
{
    const std::filesystem::path p = temp_dir() / name;
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char *>(data), static_cast<std::streamsize>(size));
    out.close();
    if (!out)
        std::abort();
    return p.string();
}

// An invariant the reader broke: a finding, reported like a crash.
[[noreturn]] inline void violated(const char *what)
{
    std::fprintf(stderr, "fuzz invariant violated: %s\n", what);
    std::abort();
}

// What every volume a reader returns must be: one sample per voxel, within the voxel limit, with
// positive, finite spacings.  `reader` names the function in the finding.
inline void check_volume(const vsh::Volume &v, const std::string &reader)
{
    if (v.voxels() == 0 || v.voxels() > vsh::max_voxels())
        violated((reader + " returned an empty volume or one over the voxel limit").c_str());
    if (v.bytes.size() != v.voxels() * vsh::scalar_bytes(v.type))
        violated((reader + "'s samples do not match its dimensions").c_str());
    for (double a : v.aspect)
        if (!(a > 0.0) || !std::isfinite(a))
            violated((reader + " returned a spacing that is not a positive number").c_str());
}

} // namespace fuzz
