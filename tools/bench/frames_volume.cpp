// frames_volume.cpp - reading or generating the frame benchmark's volumes, 8-bit, and normalizing them once.
#include "frames_volume.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <system_error>

#include "bench_volume.hpp"
#include "base/error.hpp"
#include "io/generate.hpp"
#include "progress_line.hpp"
#include "io/raw_io.hpp"

namespace vsh::bench {
namespace {

// material = value (256 materials), the magnitude code at mag_shift 0, the spacing's weights; then the
// exact unit normals of the same gradients (host.h) for VolPack's vpNormalIndex.
void normalize(FrameVolume &f)
{
    const Volume &v = f.volume;
    const size_t n = v.voxels();
    std::vector<uint8_t> identity(256);
    for (int i = 0; i < 256; ++i)
        identity[size_t(i)] = uint8_t(i);
    const std::array<uint16_t, 3> w = gradient_weights(v.aspect, f.label);
    vsh_normalize_params p{};
    p.classify = identity.data();
    p.classify_shift = 0;
    p.weight_q8[0] = w[0];
    p.weight_q8[1] = w[1];
    p.weight_q8[2] = w[2];
    p.mag_shift = 0;
    const vsh_volume view = v.view();
    progress_line(f.label + ": vsh_normalize (material = value, magnitude code, normal codes)");
    f.packed.resize(n);
    check(vsh_normalize(&view, &p, f.packed.data(), n), "vsh_normalize", f.label);
    progress_line(f.label + ": exact unit normals (VolPack's vpNormalIndex input)");
    std::vector<vsh_float_voxel> fv(n);
    check(vsh_trad_voxels_float(&view, &p, fv.data(), n), "vsh_trad_voxels_float", f.label);
    f.normals.resize(n);
    for (size_t i = 0; i < n; ++i)
        f.normals[i] = {fv[i].n[0], fv[i].n[1], fv[i].n[2]};
}

uint16_t le16(const unsigned char *p) { return uint16_t(p[0] | p[1] << 8); }
uint16_t be16(const unsigned char *p) { return uint16_t(p[0] << 8 | p[1]); }

} // namespace

uint8_t FrameVolume::value_alpha(uint32_t m) const
{
    const int lo = ramps.value_lo, hi = ramps.value_hi, v = int(m);
    if (v <= lo)
        return 0;
    if (v >= hi)
        return 255;
    return uint8_t(std::lround(255.0 * (v - lo) / (hi - lo)));
}

double FrameVolume::grad_ramp(uint32_t g) const
{
    const int lo = ramps.grad_lo, hi = ramps.grad_hi, v = int(g);
    if (v <= lo)
        return 0.0;
    if (v >= hi)
        return 1.0;
    return double(v - lo) / double(hi - lo);
}

uint8_t FrameVolume::plan_alpha(uint32_t m, uint32_t g) const
{
    const uint32_t a = value_alpha(m), lo = uint32_t(ramps.grad_lo), hi = uint32_t(ramps.grad_hi);
    if (g >= hi)
        return uint8_t(a);
    if (g <= lo)
        return 0;
    return uint8_t((a * (g - lo) + (hi - lo) / 2u) / (hi - lo));
}

FrameVolume load_frame_cthead(const std::filesystem::path &shared)
{
    const std::filesystem::path file = cthead_file(shared);
    progress_line("cthead: reading " + file.string());
    const Volume raw = read_raw(file.string(), "cthead", {256, 256, 113}, VSH_SCALAR_S16, ByteOrder::big, {1, 1, 2});
    FrameVolume f;
    f.label = "cthead";
    f.volume = Volume("cthead", raw.nx, raw.ny, raw.nz, VSH_SCALAR_U8, raw.aspect);
    int32_t top = 1;
    for (size_t i = 0; i < raw.voxels(); ++i)
        top = std::max(top, raw.get(i));
    for (size_t i = 0; i < raw.voxels(); ++i)
        f.volume.set(i, int32_t(std::lround(255.0 * std::max(0, raw.get(i)) / top)));
    f.source = file.string() + ", scaled to 8 bits: round(255 v / " + std::to_string(top) + ")";
    // Bone: CT numbers from ~1100 (8-bit 86) fully opaque from ~1800 (140).
    f.ramps = {86, 140, 4, 24};
    f.up = {0, 0, -1};     // slice 0 is the top of the skull
    f.front = {0, -1, 0};  // the face looks towards -y
    f.width = f.height = 512;
    normalize(f);
    return f;
}

FrameVolume load_frame_sphere()
{
    progress_line("sphere: generating 128^3");
    FrameVolume f;
    f.label = "sphere";
    f.source = "generated (tools/vsh/io/generate.cpp make_sphere)";
    f.volume = make_sphere();
    f.ramps = {40, 160, 2, 9};
    f.up = {0, 0, 1};
    f.front = {0, -1, 0};
    f.width = f.height = 256;
    normalize(f);
    return f;
}

std::filesystem::path brainsmall_default_path()
{
    return "/usr/share/doc/libvolpack1-dev/examples/brainsmall.den";
}

FrameVolume load_frame_brainsmall(const std::filesystem::path &den)
{
    // .den header (VolPack's examples/denfile.c): int16 version (1; 0x0100 when byte-swapped), 27
    // int16 of original / extracted / map min, max and length, int16 warps, int32 sample count:
    // 62 bytes, then the 8-bit densities, x fastest.  The map lengths are int16 at byte 50.
    progress_line("brainsmall: reading " + den.string());
    std::ifstream in(den, std::ios::binary);
    if (!in)
        throw Error(den.string(), "cannot open (Debian package libvolpack1-dev ships it)");
    std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    constexpr size_t header = 62;
    if (bytes.size() < header)
        throw Error(den.string(), "shorter than the 62-byte .den header");
    const bool little = le16(&bytes[0]) == 1;
    if (!little && be16(&bytes[0]) != 1)
        throw Error(den.string(), "not a .den file (version word is neither 1 nor byte-swapped 1)");
    auto rd16 = [&](size_t at) { return little ? le16(&bytes[at]) : be16(&bytes[at]); };
    const uint32_t nx = rd16(50), ny = rd16(52), nz = rd16(54);
    const uint32_t count = little ? uint32_t(rd16(58)) | uint32_t(rd16(60)) << 16
                                  : uint32_t(rd16(58)) << 16 | uint32_t(rd16(60));
    if (nx == 0 || ny == 0 || nz == 0 || size_t(nx) * ny * nz != count)
        throw Error(den.string(), "inconsistent .den header: " + std::to_string(nx) + "x" + std::to_string(ny) + "x" +
                                      std::to_string(nz) + " but " + std::to_string(count) + " samples");
    if (bytes.size() != header + count)
        throw Error(den.string(), "file holds " + std::to_string(bytes.size() - header) + " samples after the header, "
                                      "the header says " + std::to_string(count));
    FrameVolume f;
    f.label = "brainsmall";
    f.source = den.string() + " (MRI, " + std::to_string(nx) + "x" + std::to_string(ny) + "x" + std::to_string(nz) + ")";
    f.volume = Volume("brainsmall", nx, ny, nz, VSH_SCALAR_U8, {1, 1, 1});
    std::copy(bytes.begin() + header, bytes.end(), f.volume.bytes.begin());
    // VolPack's own example ramps for this volume (examples/volume.h): density 0 -> 24, gradient 5 -> 20.
    f.ramps = {0, 24, 5, 20};
    // Its z slices are sagittal: y runs from the crown (y = 0) down to the neck, the face at low x.
    f.up = {0, -1, 0};
    f.front = {-1, 0, 0};
    f.width = f.height = 256;
    normalize(f);
    return f;
}

} // namespace vsh::bench
