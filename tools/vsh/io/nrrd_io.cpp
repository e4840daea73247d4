// nrrd_io.cpp - the Teem side of NRRD input and output: type mapping, axes and spacing, Teem's error text.
#include "io/nrrd_io.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <memory>
#include <optional>
#include <system_error>
#include <vector>

#include <teem/nrrd.h>

#include "base/atomic_file.hpp"
#include "base/error.hpp"
#include "base/orientation.hpp"
#include "base/parse.hpp"
#include "io/nrrd_header_check.hpp"

namespace vsh {
namespace {

// The root cause from Teem's accumulated error text: its last line, without the "[nrrd] " key
// and the reporting function's name ("_nrrdEncodingRaw_read: fread got only ..." -> "fread ...").
std::string teem_error()
{
    char *text = biffGetDone(NRRD);
    if (!text)
        return "Teem gave no reason";
    std::string last, line;
    for (const char *p = text;; ++p) {
        if (*p == '\n' || *p == '\0') {
            const std::string key = "[nrrd] ";
            if (line.compare(0, key.size(), key) == 0)
                line.erase(0, key.size());
            const size_t colon = line.find(": ");
            if (colon != std::string::npos && line.find(' ') > colon)
                line.erase(0, colon + 2);
            if (!line.empty())
                last = line;
            line.clear();
            if (*p == '\0')
                break;
        } else {
            line += *p;
        }
    }
    std::free(text);
    return last.empty() ? "Teem gave no reason" : last;
}

struct NrrdNuke {
    void operator()(Nrrd *n) const { nrrdNuke(n); }
};
struct NrrdNix {
    void operator()(Nrrd *n) const { nrrdNix(n); }
};
struct IoStateNix {
    void operator()(NrrdIoState *s) const { nrrdIoStateNix(s); }
};

bool scalar_of(int nrrd_type, vsh_scalar &out)
{
    switch (nrrd_type) {
    case nrrdTypeUChar: out = VSH_SCALAR_U8; return true;
    case nrrdTypeChar: out = VSH_SCALAR_S8; return true;
    case nrrdTypeUShort: out = VSH_SCALAR_U16; return true;
    case nrrdTypeShort: out = VSH_SCALAR_S16; return true;
    default: return false;
    }
}

int nrrd_type_of(vsh_scalar type)
{
    switch (type) {
    case VSH_SCALAR_U8: return nrrdTypeUChar;
    case VSH_SCALAR_S8: return nrrdTypeChar;
    case VSH_SCALAR_U16: return nrrdTypeUShort;
    case VSH_SCALAR_S16: return nrrdTypeShort;
    }
    return nrrdTypeUnknown;
}

// Sample distance along one axis: its spacing, else the length of its space direction, else 1.
double axis_spacing(const Nrrd &n, unsigned axis)
{
    const NrrdAxisInfo &a = n.axis[axis];
    if (std::isfinite(a.spacing) && a.spacing != 0.0)
        return std::fabs(a.spacing);
    if (n.spaceDim > 0) {
        double sum = 0.0;
        bool known = true;
        for (unsigned d = 0; d < n.spaceDim; ++d) {
            known = known && std::isfinite(a.spaceDirection[d]);
            sum += a.spaceDirection[d] * a.spaceDirection[d];
        }
        if (known && sum > 0.0)
            return std::sqrt(sum);
    }
    return 1.0;
}

// The axes that make x, y, z: a 4-D NRRD with a first axis of size 1 drops it.  Throws for
// any other dimension.
unsigned first_volume_axis(const std::string &path, const Nrrd &n)
{
    if (n.dim == 4 && n.axis[0].size == 1)
        return 1;
    if (n.dim != 3 && n.dim != 2)
        throw Error(path, "a " + std::to_string(n.dim) + "-D NRRD; a volume needs 3 axes (or 2 for one slice)");
    return 0;
}

// The patient axes of a 3-D volume in one of the patient spaces (right-anterior-superior,
// left-anterior-superior, left-posterior-superior, with or without time), turned into LPS; none
// for other spaces (scanner-xyz, 3D-right-handed, ...: not the patient's) or without space
// directions.  Degenerate directions are an error (checked_axes).
std::optional<PatientAxes> nrrd_patient_axes(const std::string &path, const Nrrd &n, unsigned first, unsigned axes)
{
    std::array<double, 3> to_lps{1, 1, 1};
    switch (n.space) {
    case nrrdSpaceRightAnteriorSuperior:
    case nrrdSpaceRightAnteriorSuperiorTime: to_lps = {-1, -1, 1}; break;
    case nrrdSpaceLeftAnteriorSuperior:
    case nrrdSpaceLeftAnteriorSuperiorTime: to_lps = {1, -1, 1}; break;
    case nrrdSpaceLeftPosteriorSuperior:
    case nrrdSpaceLeftPosteriorSuperiorTime: break;
    default: return std::nullopt;
    }
    if (axes != 3 || n.spaceDim < 3)
        return std::nullopt;
    std::array<std::array<double, 3>, 3> direction{};
    for (unsigned a = 0; a < 3; ++a)
        for (unsigned r = 0; r < 3; ++r)
            direction[a][r] = to_lps[r] * n.axis[first + a].spaceDirection[r];
    return checked_axes(direction, path, "space directions");
}

} // namespace

bool is_nrrd_name(const std::string &path)
{
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".nrrd" || ext == ".nhdr";
}

namespace {

// The volume a loaded (or header-only) nrrd describes: sample type, sizes and spacing of the
// three volume axes.  Throws Error(path, ...) for what this tool cannot render.
struct NrrdShape {
    vsh_scalar type = VSH_SCALAR_U8;
    unsigned first = 0, axes = 3;
    std::array<size_t, 3> size{1, 1, 1};
    std::array<double, 3> spacing{1.0, 1.0, 1.0};
};

NrrdShape nrrd_shape(const std::string &path, const Nrrd &n)
{
    NrrdShape s;
    if (!scalar_of(n.type, s.type))
        throw Error(path, std::string("sample type '") + airEnumStr(nrrdType, n.type)
                              + "' is not a volume type here (uchar, char, ushort or short)");
    s.first = first_volume_axis(path, n);
    s.axes = n.dim - s.first;
    for (unsigned a = 0; a < s.axes; ++a) {
        s.size[a] = n.axis[s.first + a].size;
        s.spacing[a] = axis_spacing(n, s.first + a);
        if (!std::isfinite(s.spacing[a]))
            throw Error(path, "axis " + std::to_string(s.first + a) + ": its spacing (or space direction) overflows a double");
        if (s.size[a] == 0 || s.size[a] > 0xFFFFFFFFu)
            throw Error(path, "axis " + std::to_string(s.first + a) + " has " + std::to_string(s.size[a]) + " samples");
    }
    if (s.axes == 2)
        s.spacing[2] = std::min(s.spacing[0], s.spacing[1]);
    check_voxel_count(path, s.size[0], s.size[1], s.size[2], scalar_bytes(s.type));
    return s;
}

// Teem reads the header (and the samples unless header_only) of a file already checked by
// check_nrrd_header.
std::unique_ptr<Nrrd, NrrdNuke> load(const std::string &path, bool header_only)
{
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw Error(path, ec ? ec.message() : "no such regular file");
    // The header's sizes and data file first, before Teem allocates for the data they claim.
    check_nrrd_header(path);
    std::unique_ptr<Nrrd, NrrdNuke> n(nrrdNew());
    std::unique_ptr<NrrdIoState, IoStateNix> io(nrrdIoStateNew());
    if (!n || !io)
        throw Error(path, "Teem could not allocate a nrrd");
    nrrdIoStateSet(io.get(), nrrdIoStateSkipData, header_only ? AIR_TRUE : AIR_FALSE);
    if (nrrdLoad(n.get(), path.c_str(), io.get()) != 0)
        throw Error(path, "not a readable NRRD: " + teem_error());
    return n;
}

} // namespace

NrrdInfo read_nrrd_info(const std::string &path)
{
    const auto n = load(path, true);
    const NrrdShape s = nrrd_shape(path, *n);
    NrrdInfo info;
    info.type = s.type;
    for (unsigned a = 0; a < 3; ++a)
        info.dims[a] = static_cast<uint32_t>(s.size[a]);
    info.aspect = s.spacing;
    return info;
}

Volume read_nrrd(const std::string &path)
{
    const auto n = load(path, false);
    const NrrdShape s = nrrd_shape(path, *n);
    const std::string name = std::filesystem::path(path).stem().string();
    Volume v(name, static_cast<uint32_t>(s.size[0]), static_cast<uint32_t>(s.size[1]), static_cast<uint32_t>(s.size[2]),
             s.type, s.spacing);
    if (nrrdElementNumber(n.get()) != v.voxels() || !n->data)
        throw Error(path, "Teem's element count does not match the axes");
    // Teem has already converted the samples to this host's byte order.
    std::memcpy(v.bytes.data(), n->data, v.bytes.size());
    v.patient_axes = nrrd_patient_axes(path, *n, s.first, s.axes);
    if (n->sampleUnits) { // the NRRD field "sample units"; Teem writes it quoted and reads the quotes back
        v.units = n->sampleUnits;
        if (v.units.size() >= 2 && v.units.front() == '"' && v.units.back() == '"')
            v.units = v.units.substr(1, v.units.size() - 2);
    }
    return v;
}

void write_nrrd(const Volume &v, const std::string &path, ByteOrder order)
{
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext != ".nrrd")
        throw Error(path, "writes only attached-header .nrrd files (name it *.nrrd)");
    const std::filesystem::path target(path);
    const std::filesystem::path folder = target.has_parent_path() ? target.parent_path() : ".";
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec))
        throw Error(path, "folder " + folder.string() + " does not exist");

    // Teem wants a non-const pointer, and the samples may be swapped below: a copy.
    std::vector<uint8_t> samples = v.bytes;
    std::unique_ptr<Nrrd, NrrdNix> n(nrrdNew());
    std::unique_ptr<NrrdIoState, IoStateNix> io(nrrdIoStateNew());
    if (!n || !io)
        throw Error(path, "Teem could not allocate a nrrd");
    if (nrrdWrap_va(n.get(), samples.data(), nrrd_type_of(v.type), 3u, static_cast<size_t>(v.nx),
                    static_cast<size_t>(v.ny), static_cast<size_t>(v.nz)) != 0)
        throw Error(path, "Teem refused the volume: " + teem_error());
    double spacing[3] = {v.aspect[0], v.aspect[1], v.aspect[2]};
    nrrdAxisInfoSet_nva(n.get(), nrrdAxisInfoSpacing, spacing);
    int centers[3] = {nrrdCenterCell, nrrdCenterCell, nrrdCenterCell};
    nrrdAxisInfoSet_nva(n.get(), nrrdAxisInfoCenter, centers);
    // The units are not written: Teem 1.12's writer overflows its buffer printing "sample units"
    // (AddressSanitizer: heap-buffer-overflow in _nrrdFprintFieldInfo, test_render_sampling), so a
    // written .nrrd carries sizes, type and spacing only; reading the field is safe.
    io->format = nrrdFormatNRRD;
    io->encoding = nrrdEncodingRaw;
    // Teem writes nio->endian into the header but the samples as they are in memory: swap our
    // copy when the file's order is not this host's.
    io->endian = order == ByteOrder::big ? airEndianBig : airEndianLittle;
    if (scalar_bytes(v.type) > 1 && order != native_byte_order())
        nrrdSwapEndian(n.get());
    io->detachedHeader = AIR_FALSE;

    AtomicFile file(path);
    if (nrrdSave(file.temp_path().c_str(), n.get(), io.get()) != 0)
        throw Error(path, "Teem could not write it: " + teem_error());
    file.commit();
}

} // namespace vsh
