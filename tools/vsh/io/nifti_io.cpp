// nifti_io.cpp - reading NIfTI-1/2 files with nifti2_io: header checks before any allocation, value scaling onto the tool's integer types, spacing and LPS axes.
#include "io/nifti_io.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <system_error>
#include <vector>

#include <nifti2_io.h>

#include "base/error.hpp"
#include "base/orientation.hpp"
#include "base/parse.hpp"
#include "base/text_table.hpp"
#include "base/value_units.hpp"

namespace vsh {
namespace {

struct ImageFree {
    void operator()(nifti_image *p) const { nifti_image_free(p); }
};
using Image = std::unique_ptr<nifti_image, ImageFree>;

std::string lower(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

bool ends_with(const std::string &s, const std::string &tail)
{
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// The stored value of voxel i as a double, for the datatypes read.
double stored_value(const nifti_image &im, size_t i)
{
    const void *d = im.data;
    switch (im.datatype) {
    case DT_UINT8: return static_cast<const uint8_t *>(d)[i];
    case DT_INT8: return static_cast<const int8_t *>(d)[i];
    case DT_UINT16: return static_cast<const uint16_t *>(d)[i];
    case DT_INT16: return static_cast<const int16_t *>(d)[i];
    case DT_UINT32: return static_cast<const uint32_t *>(d)[i];
    case DT_INT32: return static_cast<const int32_t *>(d)[i];
    case DT_FLOAT32: return static_cast<const float *>(d)[i];
    case DT_FLOAT64: return static_cast<const double *>(d)[i];
    default: return 0.0;
    }
}

bool datatype_read(int datatype)
{
    switch (datatype) {
    case DT_UINT8: case DT_INT8: case DT_UINT16: case DT_INT16:
    case DT_UINT32: case DT_INT32: case DT_FLOAT32: case DT_FLOAT64: return true;
    default: return false;
    }
}

vsh_scalar direct_type(int datatype)
{
    switch (datatype) {
    case DT_UINT8: return VSH_SCALAR_U8;
    case DT_INT8: return VSH_SCALAR_S8;
    case DT_UINT16: return VSH_SCALAR_U16;
    default: return VSH_SCALAR_S16;
    }
}

// Millimetres per unit of xyz_units (unknown: taken as millimetres).
double millimetres_per_unit(int xyz_units)
{
    switch (XYZT_TO_SPACE(xyz_units)) {
    case NIFTI_UNITS_METER: return 1000.0;
    case NIFTI_UNITS_MICRON: return 0.001;
    default: return 1.0;
    }
}

// The sform's axes (else the qform's) in LPS; none when both codes are 0.  A degenerate matrix
// (a zero, non-finite or parallel column) is an error naming the form (checked_axes).
std::optional<PatientAxes> lps_axes(const nifti_image &im, const std::string &path)
{
    const bool sform = im.sform_code > 0;
    const nifti_dmat44 *m = sform ? &im.sto_xyz : im.qform_code > 0 ? &im.qto_xyz : nullptr;
    if (!m)
        return std::nullopt;
    std::array<std::array<double, 3>, 3> direction{};
    for (int a = 0; a < 3; ++a) {
        direction[static_cast<size_t>(a)][0] = -m->m[0][a]; // RAS +x is right, LPS +x left
        direction[static_cast<size_t>(a)][1] = -m->m[1][a]; // RAS +y is anterior, LPS +y posterior
        direction[static_cast<size_t>(a)][2] = m->m[2][a];  // superior in both
    }
    return checked_axes(direction, path, sform ? "sform" : "qform");
}

template <typename T> T byte_swapped(T v)
{
    uint8_t b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    std::reverse(b, b + sizeof(T));
    std::memcpy(&v, b, sizeof(T));
    return v;
}

// What nifti_image_read forgives, checked on the header as stored: the magic (else the library
// reads the file as ANALYZE 7.5), dimensions of 0 (it makes them 1), a scl_inter that is not a
// finite number.  Returns the NIfTI version, 1 or 2.
template <typename Header> void check_header_fields(const std::string &path, const Header &stored, bool swap)
{
    const auto get = [&](auto v) { return swap ? byte_swapped(v) : v; };
    const int64_t ndim = get(stored.dim[0]);
    for (int64_t d = 1; d <= ndim && d <= 7; ++d)
        if (get(stored.dim[d]) < 1)
            throw Error(path, "dimension " + std::to_string(d) + " is " + std::to_string(get(stored.dim[d]))
                                  + " (every dimension must be at least 1)");
    const double slope = get(stored.scl_slope), inter = get(stored.scl_inter);
    if (slope != 0.0 && std::isfinite(slope) && !std::isfinite(inter))
        throw Error(path, "scl_inter is not a finite number");
}

int check_raw_header(const std::string &path)
{
    int version = 0;
    std::unique_ptr<void, void (*)(void *)> raw(nifti_read_header(path.c_str(), &version, 0), std::free);
    if (!raw)
        throw Error(path, "not a NIfTI-1 or NIfTI-2 file the NIfTI library reads (bad magic or header sizes, "
                          "inconsistent dimensions, or damaged gzip data)");
    if (version == 1) {
        const auto &h = *static_cast<const nifti_1_header *>(raw.get());
        if (std::memcmp(h.magic, "n+1", 4) != 0)
            throw Error(path, "no NIfTI-1 magic \"n+1\" (an ANALYZE 7.5 file, or a .hdr/.img pair, is not read)");
        check_header_fields(path, h, h.sizeof_hdr != 348);
    } else if (version == 2) {
        const auto &h = *static_cast<const nifti_2_header *>(raw.get());
        if (std::memcmp(h.magic, "n+2", 4) != 0)
            throw Error(path, "no NIfTI-2 magic \"n+2\" (a .hdr/.img pair is not read)");
        check_header_fields(path, h, h.sizeof_hdr != 540);
    } else {
        throw Error(path, "not a NIfTI-1 or NIfTI-2 file: no \"n+1\" or \"n+2\" magic (ANALYZE 7.5 files and .hdr/.img "
                          "pairs are not read)");
    }
    return version;
}

} // namespace

bool is_nifti_name(const std::string &path)
{
    const std::string p = lower(path);
    return ends_with(p, ".nii") || ends_with(p, ".nii.gz");
}

NiftiVolume read_nifti(const std::string &path)
{
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw Error(path, ec ? ec.message() : "no such regular file");
    nifti_set_debug_level(0); // every failure becomes one Error line here
    const int version = check_raw_header(path);
    Image header(nifti_image_read(path.c_str(), 0));
    if (!header)
        throw Error(path, "not a NIfTI-1 or NIfTI-2 file the NIfTI library reads (bad magic or header sizes, "
                          "inconsistent dimensions, or damaged gzip data)");
    const nifti_image &h = *header;
    if (h.nifti_type != NIFTI_FTYPE_NIFTI1_1 && h.nifti_type != NIFTI_FTYPE_NIFTI2_1)
        throw Error(path, "not a single-file NIfTI (.nii): an ANALYZE or .hdr/.img pair is not read");
    if (!datatype_read(h.datatype))
        throw Error(path, std::string("datatype ") + nifti_datatype_to_string(h.datatype) + " (" + std::to_string(h.datatype)
                              + ") is not read (u8, s8, u16, s16, u32, s32, float32, float64 are)");
    for (int d = 1; d <= 3; ++d)
        if (h.dim[d] < 1 || h.dim[d] > int64_t(std::numeric_limits<uint32_t>::max()))
            throw Error(path, "dimension " + std::to_string(d) + " is " + std::to_string(h.dim[d]));
    int64_t beyond = 1;
    for (int d = 4; d <= 7 && d <= h.dim[0]; ++d)
        beyond *= std::max<int64_t>(h.dim[d], 1);
    if (beyond > 1)
        throw Error(path, "holds " + std::to_string(beyond) + " volumes (4-D or more); only a 3-D volume is read");
    const uint32_t nx = static_cast<uint32_t>(h.dim[1]), ny = static_cast<uint32_t>(h.dim[2]),
                   nz = static_cast<uint32_t>(h.dim[3]);
    // Sizes first, the data after: dimensions that lie must not reach the allocator.
    check_voxel_count(path, nx, ny, nz, static_cast<uint64_t>(h.nbyper));
    if (nifti_image_load(header.get()) != 0 || !header->data)
        throw Error(path, "cannot read the voxel data (the file is shorter than its header says, or its gzip "
                          "data is damaged)");

    const size_t n = static_cast<size_t>(nx) * ny * nz;
    const bool scaled = h.scl_slope != 0.0 && std::isfinite(h.scl_slope) && !(h.scl_slope == 1.0 && h.scl_inter == 0.0);
    if (scaled && !std::isfinite(h.scl_inter))
        throw Error(path, "scl_inter is not a finite number");
    const double slope = scaled ? h.scl_slope : 1.0, inter = scaled ? h.scl_inter : 0.0;

    NiftiVolume out;
    out.format = version == 2 ? "NIfTI-2" : "NIfTI-1";
    std::array<double, 3> spacing{};
    const double mm = millimetres_per_unit(h.xyz_units);
    for (int a = 0; a < 3; ++a) {
        const double p = std::fabs(h.pixdim[a + 1]) * mm;
        if (!(p > 0.0) || !std::isfinite(p)) {
            std::cerr << "vsh: " << path << ": warning: pixdim[" << a + 1 << "] is " << h.pixdim[a + 1]
                      << ", not a spacing; 1 assumed (give --aspect)\n";
            spacing[static_cast<size_t>(a)] = 1.0;
        } else {
            spacing[static_cast<size_t>(a)] = p;
        }
    }
    const std::string name = std::filesystem::path(path).filename().string();
    const std::string stem = name.substr(0, lower(name).rfind(".nii"));

    const bool small_integer = h.datatype == DT_UINT8 || h.datatype == DT_INT8 || h.datatype == DT_UINT16
                            || h.datatype == DT_INT16;
    if (small_integer && !scaled) {
        out.volume = Volume(stem, nx, ny, nz, direct_type(h.datatype), spacing);
        std::copy_n(static_cast<const uint8_t *>(header->data), out.volume.bytes.size(), out.volume.bytes.begin());
    } else {
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        bool integral = true;
        for (size_t i = 0; i < n; ++i) {
            const double v = slope * stored_value(h, i) + inter;
            if (!std::isfinite(v))
                throw Error(path, "voxel " + std::to_string(i) + " is not a finite number after scaling");
            lo = std::min(lo, v);
            hi = std::max(hi, v);
            integral = integral && v == std::nearbyint(v);
        }
        const double rlo = std::nearbyint(lo), rhi = std::nearbyint(hi);
        const vsh_scalar types[] = {VSH_SCALAR_U8, VSH_SCALAR_S8, VSH_SCALAR_U16, VSH_SCALAR_S16};
        std::optional<vsh_scalar> fit;
        if (integral || hi - lo >= 256.0)
            for (vsh_scalar t : types)
                if (!fit && rlo >= scalar_min(t) && rhi <= scalar_max(t))
                    fit = t;
        const std::string how = scaled ? "scl_slope " + fixed(slope, 6) + ", scl_inter " + fixed(inter, 6) : "unscaled";
        if (fit) {
            out.volume = Volume(stem, nx, ny, nz, *fit, spacing);
            for (size_t i = 0; i < n; ++i)
                out.volume.set(i, static_cast<int32_t>(std::nearbyint(slope * stored_value(h, i) + inter)));
            out.note = std::string(nifti_datatype_to_string(h.datatype)) + ", " + how + ": values " + fixed(lo, 3) + " .. "
                     + fixed(hi, 3) + (integral ? " (integers)" : " rounded to integers") + ", held as "
                     + scalar_name(*fit);
        } else {
            out.volume = Volume(stem, nx, ny, nz, VSH_SCALAR_U16, spacing);
            const double span = hi > lo ? hi - lo : 1.0;
            for (size_t i = 0; i < n; ++i)
                out.volume.set(i, static_cast<int32_t>(std::lround((slope * stored_value(h, i) + inter - lo) / span * 65535.0)));
            out.note = std::string(nifti_datatype_to_string(h.datatype)) + ", " + how + ": values " + fixed(lo, 6) + " .. "
                     + fixed(hi, 6) + " mapped linearly onto u16 0 .. 65535 (transfer function values are in those units)";
        }
    }
    out.volume.patient_axes = lps_axes(h, path);
    // NIfTI has no field for the values' units (xyzt_units are the spatial and time units): a
    // descrip or intent_name naming HU (or Hounsfield) is taken as the statement.
    const std::string intent(h.intent_name, strnlen(h.intent_name, sizeof h.intent_name));
    const std::string descrip(h.descrip, strnlen(h.descrip, sizeof h.descrip));
    out.volume.units = hounsfield_in_text(intent + " " + descrip);
    return out;
}

} // namespace vsh
