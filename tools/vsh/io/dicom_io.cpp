// dicom_io.cpp - DCMTK's dataset (positions, spacing) and DicomImage (modality pixel values) behind read_dicom_series.
#include "io/dicom_io.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <system_error>

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcrledrg.h>
#include <dcmtk/dcmimgle/dcmimage.h>
#include <dcmtk/dcmjpeg/djdecode.h>
#include <dcmtk/dcmjpls/djdecode.h>
#include <dcmtk/oflog/oflog.h>

#include "base/error.hpp"
#include "base/file_order.hpp"
#include "base/orientation.hpp"
#include "base/parse.hpp"
#include "base/progress.hpp"
#include "base/value_units.hpp"
#include "io/dicom_nesting.hpp"

namespace vsh {
namespace {

// Codecs and logging once: DCMTK's own log lines would repeat what our one error line says.
void dcmtk_setup()
{
    static const bool done = [] {
        OFLog::configure(OFLogger::FATAL_LOG_LEVEL);
        DcmRLEDecoderRegistration::registerCodecs();
        DJDecoderRegistration::registerCodecs();
        DJLSDecoderRegistration::registerCodecs();
        return true;
    }();
    (void)done;
}

std::string lower(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

bool get_doubles(DcmDataset &ds, const DcmTagKey &tag, double *out, unsigned long count)
{
    for (unsigned long i = 0; i < count; ++i) {
        Float64 v = 0.0;
        if (ds.findAndGetFloat64(tag, v, i).bad() || !std::isfinite(v))
            return false;
        out[i] = v;
    }
    return true;
}

// The units of the modality values (after Rescale Slope/Intercept): Rescale Type (0028,1054) when
// given, else "HU" for Modality (0008,0060) CT, whose rescaled values are Hounsfield units by
// the standard; "" otherwise.
std::string dicom_value_units(DcmDataset &ds)
{
    OFString text;
    if (ds.findAndGetOFString(DCM_RescaleType, text).good() && !text.empty())
        return names_hounsfield(text.c_str()) ? "HU" : std::string(text.c_str());
    if (ds.findAndGetOFString(DCM_Modality, text).good() && text == "CT")
        return "HU";
    return "";
}

struct Slice {
    std::string file;
    SliceKey key;
    double pixel_spacing[2] = {0.0, 0.0}; // rows (y), columns (x)
    double thickness = 0.0, between = 0.0;
    bool has_ipp = false, has_iop = false;
    double ipp[3] = {0, 0, 0}; // ImagePositionPatient, LPS mm
    double iop[6] = {0, 0, 0, 0, 0, 0}; // ImageOrientationPatient: row (x) then column (y) direction, LPS
};

std::unique_ptr<DcmFileFormat> load(const std::string &file)
{
    std::error_code ec;
    if (!std::filesystem::exists(file, ec))
        throw Error(file, ec ? ec.message() : "no such file");
    if (!std::filesystem::is_regular_file(file, ec))
        throw Error(file, "not a regular file");
    // DCMTK reads a sequence by recursion: too deep a nesting would overflow the stack.
    check_dicom_nesting(file);
    auto ff = std::make_unique<DcmFileFormat>();
    const OFCondition c = ff->loadFile(file.c_str());
    if (c.bad())
        throw Error(file, std::string("not a readable DICOM file: ") + c.text());
    return ff;
}

Slice describe(const std::string &file, DcmDataset &ds)
{
    Slice s;
    s.file = file;
    s.key.file = file;
    double *ipp = s.ipp, *iop = s.iop, loc = 0.0;
    s.has_iop = get_doubles(ds, DCM_ImageOrientationPatient, iop, 6);
    // The slice normal, row x column.  Zero or parallel directions are refused here, before the
    // normal orders the series (every position would be 0 and the slices look like duplicates).
    const double n[3] = {iop[1] * iop[5] - iop[2] * iop[4], iop[2] * iop[3] - iop[0] * iop[5],
                         iop[0] * iop[4] - iop[1] * iop[3]};
    const double row_col = std::sqrt((iop[0] * iop[0] + iop[1] * iop[1] + iop[2] * iop[2])
                                     * (iop[3] * iop[3] + iop[4] * iop[4] + iop[5] * iop[5]));
    if (s.has_iop && !(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) > 1e-3 * row_col))
        throw Error(file, "Image Orientation (Patient): the row and column directions are zero or parallel, so "
                          "the patient's orientation is unknown");
    if (get_doubles(ds, DCM_ImagePositionPatient, ipp, 3)) {
        s.key.has_position = true;
        s.has_ipp = true;
        s.key.position = s.has_iop ? ipp[0] * n[0] + ipp[1] * n[1] + ipp[2] * n[2] : ipp[2];
    } else if (get_doubles(ds, DCM_SliceLocation, &loc, 1)) {
        s.key.has_position = true;
        s.key.position = loc;
    }
    if (s.key.has_position && !std::isfinite(s.key.position))
        throw Error(file, "its slice position (ImagePositionPatient along the slice normal) overflows a double");
    if (!get_doubles(ds, DCM_PixelSpacing, s.pixel_spacing, 2))
        s.pixel_spacing[0] = s.pixel_spacing[1] = 0.0;
    get_doubles(ds, DCM_SliceThickness, &s.thickness, 1);
    get_doubles(ds, DCM_SpacingBetweenSlices, &s.between, 1);
    return s;
}

// Uncompressed pixel data must hold every pixel the header claims: DCMTK would pad a truncated
// one with zeros and report success.
void check_native_pixel_length(const std::string &file, DcmDataset &ds, uint64_t pixels)
{
    DcmElement *data = nullptr;
    if (ds.findAndGetElement(DCM_PixelData, data).bad() || !data)
        throw Error(file, "has no pixel data");
    const Uint32 length = data->getLength();
    if (length == DCM_UndefinedLength || DcmXfer(ds.getOriginalXfer()).isEncapsulated())
        return; // compressed fragments: the codec reports a short frame
    Uint16 bits = 0, samples = 1;
    if (ds.findAndGetUint16(DCM_BitsAllocated, bits).bad() || bits == 0)
        return; // DicomImage says what is missing
    if (ds.findAndGetUint16(DCM_SamplesPerPixel, samples).bad() || samples == 0)
        samples = 1;
    const uint64_t need = (pixels * samples * bits + 7) / 8;
    if (length < need)
        throw Error(file, "its pixel data is truncated: " + std::to_string(length) + " bytes, but "
                              + std::to_string(pixels) + " pixels of " + std::to_string(bits) + " bits need "
                              + std::to_string(need));
}

// The modality values of every frame of one file, and their size.
struct Pixels {
    unsigned long width = 0, height = 0, frames = 0;
    bool is_signed = false, eight_bit = false;
    std::vector<int32_t> values;
};

template <class T>
void copy_values(const void *data, unsigned long count, std::vector<int32_t> &out)
{
    const T *p = static_cast<const T *>(data);
    out.resize(count);
    for (unsigned long i = 0; i < count; ++i)
        out[i] = static_cast<int32_t>(p[i]);
}

Pixels read_pixels(const std::string &file, DcmFileFormat &ff)
{
    // The header's size against the voxel limit, before DCMTK allocates for the pixels.
    DcmDataset &ds = *ff.getDataset();
    Uint16 rows = 0, columns = 0;
    if (ds.findAndGetUint16(DCM_Rows, rows).bad() || ds.findAndGetUint16(DCM_Columns, columns).bad())
        throw Error(file, "has no Rows and Columns: not an image");
    // NumberOfFrames is an integer string: read as text, so 99999999999 is not wrapped to 32 bits.
    uint64_t frames = 1;
    OFString frames_text;
    if (ds.findAndGetOFString(DCM_NumberOfFrames, frames_text).good() && !frames_text.empty()) {
        std::string t = frames_text.c_str();
        t.erase(0, t.find_first_not_of(' '));
        t.erase(t.find_last_not_of(' ') + 1);
        if (t.empty() || t.size() > 12 || t.find_first_not_of("0123456789") != std::string::npos || std::stoull(t) < 1)
            throw Error(file, "NumberOfFrames is '" + t + "', not a whole number from 1 to 999999999999");
        frames = std::stoull(t);
    }
    check_voxel_count(file, columns, rows, frames, 4);
    check_native_pixel_length(file, ds, uint64_t(rows) * columns * frames);
    DicomImage image(&ff, ff.getDataset()->getOriginalXfer());
    if (image.getStatus() != EIS_Normal)
        throw Error(file, std::string("cannot decode the pixels: ") + DicomImage::getString(image.getStatus()));
    if (!image.isMonochrome())
        throw Error(file, "is a colour image; a volume slice must be monochrome");
    Pixels px;
    px.width = image.getWidth();
    px.height = image.getHeight();
    px.frames = image.getFrameCount();
    const DiPixel *inter = image.getInterData();
    if (!inter || !inter->getData())
        throw Error(file, "DCMTK gave no pixel data");
    const unsigned long want = px.width * px.height * px.frames;
    if (inter->getCount() < want)
        throw Error(file, "DCMTK gave " + std::to_string(inter->getCount()) + " pixels for " + std::to_string(px.width)
                              + "x" + std::to_string(px.height) + "x" + std::to_string(px.frames));
    switch (inter->getRepresentation()) {
    case EPR_Uint8: copy_values<Uint8>(inter->getData(), want, px.values); px.eight_bit = true; break;
    case EPR_Sint8: copy_values<Sint8>(inter->getData(), want, px.values); px.eight_bit = px.is_signed = true; break;
    case EPR_Uint16: copy_values<Uint16>(inter->getData(), want, px.values); break;
    case EPR_Sint16: copy_values<Sint16>(inter->getData(), want, px.values); px.is_signed = true; break;
    case EPR_Uint32: copy_values<Uint32>(inter->getData(), want, px.values); break;
    case EPR_Sint32: copy_values<Sint32>(inter->getData(), want, px.values); px.is_signed = true; break;
    default: throw Error(file, "unknown DCMTK pixel representation");
    }
    return px;
}

// The folder's regular files (hidden ones skipped), in natural order of their names.
std::vector<std::string> folder_files(const std::string &folder)
{
    return list_folder(folder, [](const std::filesystem::directory_entry &e) {
        std::error_code ec;
        return e.is_regular_file(ec);
    });
}

// The series' patient axes: x along the rows (ImageOrientationPatient's first triple), y down
// the columns (its second), z from the first slice's position to the last one's in read order
// (one slice, or no positions: the normal row x column).  None without ImageOrientationPatient;
// slices of different orientations, or degenerate directions, are errors.
std::optional<PatientAxes> series_axes(const std::vector<Slice> &slices, const std::vector<size_t> &order)
{
    const Slice &first = slices[order.front()];
    if (!first.has_iop)
        return std::nullopt;
    for (size_t i : order) {
        const Slice &s = slices[i];
        bool same = s.has_iop;
        for (int k = 0; k < 6 && same; ++k)
            same = std::fabs(s.iop[k] - first.iop[k]) <= 1e-4;
        if (!same)
            throw Error(s.file, "its Image Orientation (Patient) is not the one of " + first.file
                                    + ": the files are not one series");
    }
    const double *r = first.iop, *c = first.iop + 3;
    std::array<std::array<double, 3>, 3> direction{{{r[0], r[1], r[2]}, {c[0], c[1], c[2]},
                                                    {r[1] * c[2] - r[2] * c[1], r[2] * c[0] - r[0] * c[2],
                                                     r[0] * c[1] - r[1] * c[0]}}};
    const Slice &last = slices[order.back()];
    if (order.size() > 1 && first.has_ipp && last.has_ipp)
        for (int k = 0; k < 3; ++k)
            direction[2][static_cast<size_t>(k)] = last.ipp[k] - first.ipp[k];
    return checked_axes(direction, first.file, "Image Orientation (Patient) and the slice positions");
}

} // namespace

bool is_dicom_file(const std::string &path)
{
    const std::string name = std::filesystem::path(path).filename().string();
    if (lower(name) == "dicomdir")
        return false;
    std::ifstream in(path, std::ios::binary);
    char head[132] = {};
    if (in.read(head, sizeof head) && std::memcmp(head + 128, "DICM", 4) == 0)
        return true;
    const std::string ext = lower(std::filesystem::path(path).extension().string());
    return ext == ".dcm" || ext == ".dicom" || ext == ".ima";
}

std::vector<std::string> list_dicom_files(const std::string &folder)
{
    std::vector<std::string> out;
    for (const std::string &f : folder_files(folder))
        if (is_dicom_file(f))
            out.push_back(f);
    return out;
}

std::vector<size_t> order_series(const std::vector<SliceKey> &slices)
{
    std::vector<size_t> order(slices.size());
    for (size_t i = 0; i < order.size(); ++i)
        order[i] = i;
    const SliceKey *with = nullptr, *without = nullptr;
    for (const SliceKey &s : slices)
        (s.has_position ? with : without) = &s;
    if (with && without)
        throw Error(without->file, "carries no slice position (ImagePositionPatient or SliceLocation), but "
                                       + with->file + " does: the series cannot be ordered");
    if (!with) {
        std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
            return natural_name_less(slices[a].file, slices[b].file);
        });
        return order;
    }
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return slices[a].position < slices[b].position; });
    for (size_t i = 1; i < order.size(); ++i) {
        const SliceKey &a = slices[order[i - 1]], &b = slices[order[i]];
        if (b.position - a.position <= 1e-6 * std::max(1.0, std::fabs(a.position)))
            throw Error(b.file, "is at the same slice position (" + std::to_string(b.position) + ") as " + a.file
                                    + ": two series mixed, or a duplicate slice");
    }
    return order;
}

Volume read_dicom_series(const std::vector<std::string> &files, const std::string &name)
{
    dcmtk_setup();
    if (files.empty())
        throw Error(name, "no DICOM files to read");

    // Headers first (cheap), to order the series before any pixel is decoded.
    std::vector<Slice> slices;
    std::vector<SliceKey> keys;
    for (const std::string &f : files) {
        auto ff = load(f);
        slices.push_back(describe(f, *ff->getDataset()));
        keys.push_back(slices.back().key);
    }
    const std::vector<size_t> order = order_series(keys);
    const std::optional<PatientAxes> axes = series_axes(slices, order);

    std::vector<Pixels> planes;
    unsigned long width = 0, height = 0;
    std::string first_file, units;
    bool any_signed = false, all_eight = true;
    int32_t lo = std::numeric_limits<int32_t>::max(), hi = std::numeric_limits<int32_t>::min();
    for (size_t idx : order) {
        const std::string &f = slices[idx].file;
        auto ff = load(f);
        Pixels px = read_pixels(f, *ff);
        if (files.size() > 1 && px.frames != 1)
            throw Error(f, "has " + std::to_string(px.frames) + " frames; a series needs one slice per file");
        if (planes.empty()) {
            width = px.width;
            height = px.height;
            first_file = f;
            units = dicom_value_units(*ff->getDataset());
        } else if (px.width != width || px.height != height) {
            throw Error(f, "slice is " + std::to_string(px.width) + "x" + std::to_string(px.height)
                               + ", but the first slice (" + first_file + ") is " + std::to_string(width) + "x"
                               + std::to_string(height));
        }
        any_signed = any_signed || px.is_signed;
        all_eight = all_eight && px.eight_bit;
        for (int32_t v : px.values) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        planes.push_back(std::move(px));
    }

    vsh_scalar type;
    if (all_eight && !any_signed && lo >= 0 && hi <= 255)
        type = VSH_SCALAR_U8;
    else if (lo >= 0 && hi <= 65535 && (!any_signed || hi > 32767))
        type = VSH_SCALAR_U16;
    else if (lo >= -32768 && hi <= 32767)
        type = VSH_SCALAR_S16;
    else
        throw Error(first_file, "modality values span " + std::to_string(lo) + " .. " + std::to_string(hi)
                                    + ", more than a 16-bit volume holds");

    // Spacing: PixelSpacing (rows = y, columns = x) and the distance between slice positions.
    const Slice &s0 = slices[order.front()];
    double dx = s0.pixel_spacing[1] > 0.0 ? s0.pixel_spacing[1] : 1.0;
    double dy = s0.pixel_spacing[0] > 0.0 ? s0.pixel_spacing[0] : 1.0;
    double dz = s0.between > 0.0 ? s0.between : s0.thickness > 0.0 ? s0.thickness : std::min(dx, dy);
    if (order.size() > 1 && s0.key.has_position) {
        std::vector<double> steps;
        for (size_t i = 1; i < order.size(); ++i)
            steps.push_back(slices[order[i]].key.position - slices[order[i - 1]].key.position);
        std::vector<double> sorted = steps;
        std::sort(sorted.begin(), sorted.end());
        dz = sorted[sorted.size() / 2];
        for (size_t i = 0; i < steps.size(); ++i)
            if (!std::isfinite(steps[i]))
                throw Error(slices[order[i + 1]].file, "its slice position is too far from the previous slice's ("
                                                           + slices[order[i]].file + "): the distance overflows a double");
        // A step half again the median's is a gap: a slice of the series is not among the files.
        for (size_t i = 0; i < steps.size(); ++i)
            if (steps[i] > 1.5 * dz)
                throw Error(slices[order[i + 1]].file,
                            "a slice is missing before it: its position " + std::to_string(slices[order[i + 1]].key.position)
                                + " is " + std::to_string(steps[i]) + " from the previous slice (" + slices[order[i]].file
                                + "), but the series steps by " + std::to_string(dz));
        std::sort(steps.begin(), steps.end());
        if (steps.back() - steps.front() > 0.01 * dz)
            progress(name + ": slice spacing varies from " + std::to_string(steps.front()) + " to "
                     + std::to_string(steps.back()) + "; using the median " + std::to_string(dz));
    }

    const unsigned long frames = files.size() > 1 ? static_cast<unsigned long>(planes.size()) : planes.front().frames;
    Volume v(name, static_cast<uint32_t>(width), static_cast<uint32_t>(height), static_cast<uint32_t>(frames), type,
             {dx, dy, dz});
    size_t i = 0;
    for (const Pixels &px : planes)
        for (int32_t value : px.values)
            v.set(i++, value);
    v.patient_axes = axes;
    v.units = units;
    return v;
}

} // namespace vsh
