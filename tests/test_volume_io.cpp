// test_volume_io.cpp - volumes in and out: NRRD (Teem), raw, .vshn, slice stacks (OpenImageIO), DICOM series (DCMTK), bad inputs.
#include <algorithm>
#include <array>
#include <cstdarg>
#include <cstddef>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

// cmocka.h declares its functions without C linkage for C++.
extern "C" {
#include <cmocka.h>
}

#include "support/tool_test.hpp"

#include <OpenImageIO/imageio.h>
#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcuid.h>
#include <teem/nrrd.h>

#include "base/error.hpp"
#include "base/parse.hpp"
#include "io/dicom_io.hpp"
#include "io/nrrd_io.hpp"
#include "io/nvol_io.hpp"
#include "io/raw_io.hpp"
#include "io/stack_io.hpp"
#include "render/render_source.hpp"

using namespace vsh;
using vsh_test::TempDir;
namespace fs = std::filesystem;

// OpenImageIO 2.4's PNG reader leaks one std::string when libpng longjmps out of its read
// callback on a truncated file (test_stack_bad_inputs reads one on purpose); under the
// sanitizer build LeakSanitizer would fail the test for that library leak.  Only that frame
// is suppressed, which needs full stacks at malloc (libstdc++ has no frame pointers).
extern "C" const char *__lsan_default_suppressions()
{
    return "leak:OpenImageIO_v2_4::PNGInput::PngReadCallback\n";
}
extern "C" const char *__asan_default_options() { return "fast_unwind_on_malloc=0"; }

namespace {

// What the tool would print for f(): the Error's subject and text; empty when nothing is thrown.
struct Failure {
    bool thrown = false;
    std::string subject, what;
};

Failure failure_of(const std::function<void()> &f)
{
    Failure out;
    try {
        f();
    } catch (const Error &e) {
        out.thrown = true;
        out.subject = e.subject();
        out.what = e.what();
    }
    return out;
}

// The error line names the file: "vsh: <file>: <reason>".
void expect_error_naming(const std::function<void()> &f, const std::string &file, const char *reason_part)
{
    const Failure e = failure_of(f);
    if (!e.thrown) {
        std::printf("  expected an error naming %s, got none\n", file.c_str());
        fail();
    }
    std::printf("  error line: vsh: %s: %s\n", e.subject.c_str(), e.what.c_str());
    const std::string line = e.subject + ": " + e.what;
    if (line.find(file) == std::string::npos || e.what.find('\n') != std::string::npos) {
        std::printf("  the error line does not name %s on one line\n", file.c_str());
        fail();
    }
    if (reason_part && e.what.find(reason_part) == std::string::npos) {
        std::printf("  expected the reason to mention '%s'\n", reason_part);
        fail();
    }
}

uint32_t rng_state = 0x1234567u;
uint32_t next_random()
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 17;
    rng_state ^= rng_state << 5;
    return rng_state;
}

Volume random_volume(const std::string &name, uint32_t nx, uint32_t ny, uint32_t nz, vsh_scalar type,
                     std::array<double, 3> aspect)
{
    Volume v(name, nx, ny, nz, type, aspect);
    for (size_t i = 0; i < v.voxels(); ++i) {
        const int32_t lo = scalar_min(type), hi = scalar_max(type);
        int32_t value = lo + static_cast<int32_t>(next_random() % static_cast<uint32_t>(hi - lo + 1));
        if (i == 0) value = lo; // the extremes are always there
        if (i == 1) value = hi;
        v.set(i, value);
    }
    return v;
}

void expect_same_samples(const Volume &a, const Volume &b)
{
    assert_int_equal(a.nx, b.nx);
    assert_int_equal(a.ny, b.ny);
    assert_int_equal(a.nz, b.nz);
    assert_int_equal(a.type, b.type);
    assert_true(a.bytes == b.bytes);
}

void write_bytes(const std::string &path, const std::vector<uint8_t> &bytes)
{
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char *>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

std::vector<uint8_t> read_bytes(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void truncate_file(const std::string &path, size_t drop)
{
    std::vector<uint8_t> b = read_bytes(path);
    b.resize(b.size() - drop);
    write_bytes(path, b);
}

// ---- NRRD ---------------------------------------------------------------------------------

// Written by Teem directly (not by write_nrrd), so the reader is checked against the library.
void teem_write(const std::string &path, const Volume &v, int nrrd_type, int endian, const NrrdEncoding *encoding)
{
    std::vector<uint8_t> data = v.bytes;
    Nrrd *n = nrrdNew();
    assert_int_equal(nrrdWrap_va(n, data.data(), nrrd_type, 3u, size_t(v.nx), size_t(v.ny), size_t(v.nz)), 0);
    double spacing[3] = {v.aspect[0], v.aspect[1], v.aspect[2]};
    nrrdAxisInfoSet_nva(n, nrrdAxisInfoSpacing, spacing);
    NrrdIoState *io = nrrdIoStateNew();
    io->endian = endian;
    io->encoding = encoding;
    if (endian != airMyEndian()) // Teem writes the header's endian field, not the swap
        nrrdSwapEndian(n);
    const int status = nrrdSave(path.c_str(), n, io);
    if (status)
        std::printf("  teem: %s\n", biffGetDone(NRRD));
    assert_int_equal(status, 0);
    nrrdIoStateNix(io);
    nrrdNix(n);
}

void test_nrrd_round_trip(void **)
{
    TempDir dir("volume_io");
    struct Case {
        vsh_scalar type;
        int nrrd_type;
        int endian;
        bool gzip;
        std::array<double, 3> aspect;
    } cases[] = {
        {VSH_SCALAR_U8, nrrdTypeUChar, airEndianLittle, false, {1, 1, 1}},
        {VSH_SCALAR_S8, nrrdTypeChar, airEndianBig, false, {0.5, 0.5, 1.25}},
        {VSH_SCALAR_U16, nrrdTypeUShort, airEndianLittle, false, {1, 2, 3}},
        {VSH_SCALAR_S16, nrrdTypeShort, airEndianBig, false, {1, 1, 2}},
        {VSH_SCALAR_S16, nrrdTypeShort, airEndianLittle, true, {1, 1, 2}},
    };
    int k = 0;
    for (const Case &c : cases) {
        const bool gzip = c.gzip && nrrdEncodingGzip->available();
        if (c.gzip && !gzip) {
            std::printf("  SKIPPED: Teem here has no gzip encoding; that one case is not run\n");
            continue;
        }
        const Volume v = random_volume("vol", 7, 5, 3, c.type, c.aspect);
        const std::string path = dir.file("t" + std::to_string(k++) + ".nrrd");
        teem_write(path, v, c.nrrd_type, c.endian, gzip ? nrrdEncodingGzip : nrrdEncodingRaw);
        const Volume r = read_nrrd(path);
        std::printf("  case %d: %s, %s%s\n", k - 1, scalar_name(c.type), c.endian == airEndianBig ? "big-endian" : "little-endian",
                    gzip ? ", gzip" : "");
        expect_same_samples(v, r);
        for (int a = 0; a < 3; ++a)
            assert_true(std::fabs(r.aspect[static_cast<size_t>(a)] - c.aspect[static_cast<size_t>(a)]) < 1e-12);
    }

    // write_nrrd, read back by Teem itself, both byte orders.
    for (ByteOrder order : {ByteOrder::big, ByteOrder::little}) {
        const Volume v = random_volume("w", 6, 4, 5, VSH_SCALAR_S16, {1, 1, 2});
        const std::string path = dir.file(std::string("w_") + byte_order_name(order) + ".nrrd");
        write_nrrd(v, path, order);
        Nrrd *n = nrrdNew();
        assert_int_equal(nrrdLoad(n, path.c_str(), nullptr), 0);
        assert_int_equal(n->type, nrrdTypeShort);
        assert_int_equal(n->dim, 3);
        assert_int_equal(n->axis[0].size, 6);
        assert_int_equal(n->axis[2].size, 5);
        assert_true(n->axis[2].spacing == 2.0);
        assert_memory_equal(n->data, v.bytes.data(), v.bytes.size());
        nrrdNuke(n);
        expect_same_samples(v, read_nrrd(path));
        // the header says which order the file has
        const std::vector<uint8_t> b = read_bytes(path);
        const std::string head(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(std::min<size_t>(b.size(), 400)));
        assert_true(head.find(std::string("endian: ") + byte_order_name(order)) != std::string::npos);
    }
    // No temporary files are left behind.
    for (const auto &e : fs::directory_iterator(dir.path))
        assert_true(e.path().filename().string()[0] != '.');
}

void test_nrrd_bad_inputs(void **)
{
    TempDir dir("volume_io");
    const Volume v = random_volume("v", 8, 8, 8, VSH_SCALAR_U16, {1, 1, 1});
    const std::string truncated = dir.file("truncated.nrrd");
    teem_write(truncated, v, nrrdTypeUShort, airEndianLittle, nrrdEncodingRaw);
    truncate_file(truncated, 100);
    expect_error_naming([&] { read_nrrd(truncated); }, truncated, "not a readable NRRD");

    const std::string floats = dir.file("float.nrrd");
    {
        std::vector<float> f(27, 1.5f);
        Nrrd *n = nrrdNew();
        assert_int_equal(nrrdWrap_va(n, f.data(), nrrdTypeFloat, 3u, size_t(3), size_t(3), size_t(3)), 0);
        assert_int_equal(nrrdSave(floats.c_str(), n, nullptr), 0);
        nrrdNix(n);
    }
    expect_error_naming([&] { read_nrrd(floats); }, floats, "float");

    const std::string garbage = dir.file("garbage.nrrd");
    write_bytes(garbage, {'h', 'e', 'l', 'l', 'o', '\n'});
    expect_error_naming([&] { read_nrrd(garbage); }, garbage, nullptr);

    const std::string missing = dir.file("missing.nrrd");
    expect_error_naming([&] { read_nrrd(missing); }, missing, nullptr);
    expect_error_naming([&] { write_nrrd(v, dir.file("x.nhdr"), ByteOrder::big); }, dir.file("x.nhdr"), ".nrrd");
    expect_error_naming([&] { write_nrrd(v, dir.file("no/such/folder/x.nrrd"), ByteOrder::big); },
                        dir.file("no/such/folder/x.nrrd"), "does not exist");
}

// ---- raw and .vshn --------------------------------------------------------------------------

void test_raw_round_trip_and_size(void **)
{
    TempDir dir("volume_io");
    for (ByteOrder order : {ByteOrder::big, ByteOrder::little}) {
        const Volume v = random_volume("r", 9, 4, 3, VSH_SCALAR_S16, {1, 1, 2});
        const std::string path = dir.file(std::string("r_") + byte_order_name(order) + ".raw");
        write_raw(v, path, order);
        // the first sample is -32768: its bytes show the order
        const std::vector<uint8_t> b = read_bytes(path);
        assert_int_equal(b.size(), v.bytes.size());
        assert_int_equal(b[order == ByteOrder::big ? 0 : 1], 0x80);
        expect_same_samples(v, read_raw(path, "r", {9, 4, 3}, VSH_SCALAR_S16, order, {1, 1, 2}));
    }
    const std::string path = dir.file("r_big.raw");
    expect_error_naming([&] { read_raw(path, "r", {9, 4, 4}, VSH_SCALAR_S16, ByteOrder::big, {1, 1, 1}); }, path,
                        "needs exactly");
    truncate_file(path, 1);
    expect_error_naming([&] { read_raw(path, "r", {9, 4, 3}, VSH_SCALAR_S16, ByteOrder::big, {1, 1, 1}); }, path,
                        "needs exactly");
    // through the VOLUME dispatcher: a raw file without --dims is refused, naming it
    VolumeArgs args;
    args.inputs = {path};
    expect_error_naming([&] { load_volume(args); }, path, "--dims");
}

void test_nvol_round_trip_and_damage(void **)
{
    TempDir dir("volume_io");
    NormalizedVolume n;
    n.nx = 5;
    n.ny = 3;
    n.nz = 2;
    for (size_t i = 0; i < n.voxels(); ++i)
        n.words.push_back(next_random());
    for (ByteOrder order : {ByteOrder::big, ByteOrder::little}) {
        n.file_order = order;
        const std::string path = dir.file(std::string("n_") + byte_order_name(order) + ".vshn");
        write_nvol(n, path);
        const std::vector<uint8_t> b = read_bytes(path);
        assert_int_equal(b.size(), 32 + 4 * n.voxels());
        assert_int_equal(b[8], order == ByteOrder::big ? 0 : 1);
        const NormalizedVolume r = read_nvol(path);
        assert_int_equal(r.nx, 5);
        assert_int_equal(r.ny, 3);
        assert_int_equal(r.nz, 2);
        assert_true(r.words == n.words);
        assert_true(r.file_order == order);
    }
    const std::string path = dir.file("n_big.vshn");
    std::vector<uint8_t> good = read_bytes(path);

    std::vector<uint8_t> b = good;
    b[40] ^= 1u; // a payload bit
    write_bytes(path, b);
    expect_error_naming([&] { read_nvol(path); }, path, "checksum");
    b = good;
    b[0] = 'X';
    write_bytes(path, b);
    expect_error_naming([&] { read_nvol(path); }, path, "VSHNVOL");
    b = good;
    b.resize(b.size() - 4);
    write_bytes(path, b);
    expect_error_naming([&] { read_nvol(path); }, path, "needs exactly");
    b.resize(20);
    write_bytes(path, b);
    expect_error_naming([&] { read_nvol(path); }, path, "header");
}

// ---- slice stacks ---------------------------------------------------------------------------

// Slice z of a stack test volume: every pixel carries z, so the read order shows.
template <class T>
std::vector<T> slice_pixels(uint32_t w, uint32_t h, uint32_t z, int channels = 1)
{
    std::vector<T> p(static_cast<size_t>(w) * h * static_cast<size_t>(channels));
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x)
            for (int c = 0; c < channels; ++c)
                p[(static_cast<size_t>(y) * w + x) * static_cast<size_t>(channels) + static_cast<size_t>(c)] =
                    static_cast<T>(z * 1000u + y * 10u + x);
    return p;
}

void oiio_write(const std::string &path, uint32_t w, uint32_t h, int channels, OIIO::TypeDesc type, const void *data)
{
    auto out = OIIO::ImageOutput::create(path);
    assert_non_null(out.get());
    OIIO::ImageSpec spec(static_cast<int>(w), static_cast<int>(h), channels, type);
    assert_true(out->open(path, spec));
    assert_true(out->write_image(type, data));
    assert_true(out->close());
}

void test_stack_png_order_by_name(void **)
{
    TempDir dir("volume_io");
    // Written in a scrambled order; names sort naturally: slice_2 before slice_10.
    const uint32_t z_of_name[] = {2, 10, 1, 3};
    for (uint32_t n : z_of_name) {
        const auto px = slice_pixels<uint8_t>(6, 4, n); // the pixel values carry the number (mod 256)
        oiio_write(dir.file("slice_" + std::to_string(n) + ".png"), 6, 4, 1, OIIO::TypeDesc::UINT8, px.data());
    }
    write_bytes(dir.file("notes.txt"), {'x'}); // ignored: not an image
    const std::vector<std::string> files = list_image_files(dir.path.string());
    assert_int_equal(files.size(), 4);
    const char *expect[] = {"slice_1.png", "slice_2.png", "slice_3.png", "slice_10.png"};
    for (size_t i = 0; i < 4; ++i)
        assert_string_equal(fs::path(files[i]).filename().string().c_str(), expect[i]);

    VolumeArgs args;
    args.inputs = {dir.path.string()};
    const LoadedVolume lv = load_volume(args);
    assert_true(lv.volume.has_value());
    const Volume &v = *lv.volume;
    assert_int_equal(v.nx, 6);
    assert_int_equal(v.ny, 4);
    assert_int_equal(v.nz, 4);
    assert_int_equal(v.type, VSH_SCALAR_U8);
    const uint32_t z_value[] = {1, 2, 3, 10};
    for (uint32_t z = 0; z < 4; ++z)
        assert_int_equal(v.get(v.index(5, 3, z)), (z_value[z] * 1000u + 35u) & 0xFFu);

    // several files on the command line: the same order, whatever order they were given in
    VolumeArgs list;
    list.inputs = {files[3], files[0], files[2], files[1]};
    expect_same_samples(v, *load_volume(list).volume);
}

void test_stack_tiff_u16_and_subimages(void **)
{
    TempDir dir("volume_io");
    for (uint32_t z = 0; z < 3; ++z) {
        const auto px = slice_pixels<uint16_t>(5, 3, z);
        oiio_write(dir.file("s" + std::to_string(z) + ".tif"), 5, 3, 1, OIIO::TypeDesc::UINT16, px.data());
    }
    const Volume v = read_slice_stack(list_image_files(dir.path.string()), "t", {1, 1, 1});
    assert_int_equal(v.type, VSH_SCALAR_U16);
    assert_int_equal(v.nz, 3);
    assert_int_equal(v.get(v.index(4, 2, 2)), 2024);

    // one multi-page TIFF: a slice per subimage
    const std::string multi = dir.file("multi.tiff");
    {
        auto out = OIIO::ImageOutput::create(multi);
        assert_true(out->supports("multiimage"));
        std::vector<OIIO::ImageSpec> specs(4, OIIO::ImageSpec(5, 3, 1, OIIO::TypeDesc::INT16));
        assert_true(out->open(multi, static_cast<int>(specs.size()), specs.data()));
        for (uint32_t z = 0; z < 4; ++z) {
            if (z > 0)
                assert_true(out->open(multi, specs[z], OIIO::ImageOutput::AppendSubimage));
            auto px = slice_pixels<int16_t>(5, 3, z);
            px[0] = static_cast<int16_t>(-1000 - static_cast<int>(z));
            assert_true(out->write_image(OIIO::TypeDesc::INT16, px.data()));
        }
        assert_true(out->close());
    }
    const Volume m = read_slice_stack({multi}, "m", {1, 1, 1});
    assert_int_equal(m.type, VSH_SCALAR_S16);
    assert_int_equal(m.nz, 4);
    assert_int_equal(m.get(m.index(0, 0, 3)), -1003);
    assert_int_equal(m.get(m.index(4, 2, 3)), 3024);

    // grey stored as RGB is accepted; colour is not
    const std::string rgb = dir.file("rgb.png");
    const auto grey3 = slice_pixels<uint8_t>(5, 3, 0, 3);
    oiio_write(rgb, 5, 3, 3, OIIO::TypeDesc::UINT8, grey3.data());
    assert_int_equal(read_slice_stack({rgb}, "g", {1, 1, 1}).get(7), 12);
    auto colour = grey3;
    colour[4] = 99;
    oiio_write(rgb, 5, 3, 3, OIIO::TypeDesc::UINT8, colour.data());
    expect_error_naming([&] { read_slice_stack({rgb}, "c", {1, 1, 1}); }, rgb, "colour");
}

void test_stack_bad_inputs(void **)
{
    TempDir dir("volume_io");
    std::vector<std::string> files;
    for (uint32_t z = 0; z < 3; ++z) {
        const uint32_t w = z == 2 ? 7 : 6; // the third is wider
        const auto px = slice_pixels<uint8_t>(w, 4, z);
        files.push_back(dir.file("m" + std::to_string(z) + ".png"));
        oiio_write(files.back(), w, 4, 1, OIIO::TypeDesc::UINT8, px.data());
    }
    expect_error_naming([&] { read_slice_stack(files, "m", {1, 1, 1}); }, files[2], "7x4");

    files[2] = dir.file("m2_missing.png");
    expect_error_naming([&] { read_slice_stack(files, "m", {1, 1, 1}); }, files[2], "no such file");

    const std::string broken = dir.file("m2_broken.png");
    std::vector<uint8_t> png = read_bytes(files[0]);
    png.resize(png.size() / 2); // a truncated PNG
    write_bytes(broken, png);
    files[2] = broken;
    expect_error_naming([&] { read_slice_stack(files, "m", {1, 1, 1}); }, broken, nullptr);

    const std::string garbage = dir.file("m2_garbage.png");
    write_bytes(garbage, std::vector<uint8_t>(64, 0x5A));
    files[2] = garbage;
    expect_error_naming([&] { read_slice_stack(files, "m", {1, 1, 1}); }, garbage, nullptr);

    const std::string floats = dir.file("f.tif");
    const std::vector<float> fp(12, 0.5f);
    oiio_write(floats, 4, 3, 1, OIIO::TypeDesc::FLOAT, fp.data());
    expect_error_naming([&] { read_slice_stack({floats}, "f", {1, 1, 1}); }, floats, "pixel type");

    TempDir empty("volume_io");
    VolumeArgs args;
    args.inputs = {empty.path.string()};
    expect_error_naming([&] { load_volume(args); }, empty.path.string(), "no DICOM files and no image files");
}

void test_natural_order(void **)
{
    assert_true(natural_less("a2", "a10"));
    assert_false(natural_less("a10", "a2"));
    assert_true(natural_less("img_009.png", "img_10.png"));
    assert_true(natural_less("x1y2", "x1y10"));
    assert_true(natural_less("abc", "abd"));
    assert_false(natural_less("same", "same"));
    assert_true(natural_less("01", "1") != natural_less("1", "01")); // a total order, even on equal values
    assert_true(natural_less("slice", "slice0"));
}

// ---- DICOM ----------------------------------------------------------------------------------

struct DicomSlice {
    uint16_t rows = 4, cols = 5;
    bool position = true;
    double z = 0.0;            // ImagePositionPatient z (orientation: axial)
    bool pixel_signed = true;
    const char *intercept = nullptr; // Rescale Intercept, slope 1
    int first_value = 0;       // pixel (x, y) stores first_value + 10 y + x
};

// Written with DCMTK's dataset API, as a CT image a scanner might produce.
void write_dicom(const std::string &path, const DicomSlice &s)
{
    DcmFileFormat ff;
    DcmDataset *ds = ff.getDataset();
    char uid[100];
    ds->putAndInsertString(DCM_SOPClassUID, UID_CTImageStorage);
    ds->putAndInsertString(DCM_SOPInstanceUID, dcmGenerateUniqueIdentifier(uid, SITE_INSTANCE_UID_ROOT));
    ds->putAndInsertString(DCM_Modality, "CT");
    ds->putAndInsertUint16(DCM_Rows, s.rows);
    ds->putAndInsertUint16(DCM_Columns, s.cols);
    ds->putAndInsertUint16(DCM_SamplesPerPixel, 1);
    ds->putAndInsertString(DCM_PhotometricInterpretation, "MONOCHROME2");
    ds->putAndInsertUint16(DCM_BitsAllocated, 16);
    ds->putAndInsertUint16(DCM_BitsStored, 16);
    ds->putAndInsertUint16(DCM_HighBit, 15);
    ds->putAndInsertUint16(DCM_PixelRepresentation, s.pixel_signed ? 1 : 0);
    ds->putAndInsertString(DCM_PixelSpacing, "0.5\\0.25"); // rows (y) 0.5, columns (x) 0.25
    if (s.position) {
        const std::string ipp = "-10\\20\\" + std::to_string(s.z);
        ds->putAndInsertString(DCM_ImagePositionPatient, ipp.c_str());
        ds->putAndInsertString(DCM_ImageOrientationPatient, "1\\0\\0\\0\\1\\0");
    }
    if (s.intercept) {
        ds->putAndInsertString(DCM_RescaleIntercept, s.intercept);
        ds->putAndInsertString(DCM_RescaleSlope, "1");
    }
    std::vector<Uint16> px(static_cast<size_t>(s.rows) * s.cols);
    for (uint16_t y = 0; y < s.rows; ++y)
        for (uint16_t x = 0; x < s.cols; ++x)
            px[static_cast<size_t>(y) * s.cols + x] = static_cast<Uint16>(s.first_value + 10 * y + x);
    assert_true(ds->putAndInsertUint16Array(DCM_PixelData, px.data(), static_cast<unsigned long>(px.size())).good());
    assert_true(ff.saveFile(path.c_str(), EXS_LittleEndianExplicit).good());
}

void test_dicom_order_by_position(void **)
{
    TempDir dir("volume_io");
    // File names in the opposite order of the slice positions; positions 3 mm apart.
    const double z[4] = {9.0, 6.0, 3.0, 0.0};
    for (int i = 0; i < 4; ++i) {
        DicomSlice s;
        s.z = z[i];
        s.intercept = "-1024";
        s.first_value = 1000 + 100 * i; // stored; the modality value is this - 1024
        write_dicom(dir.file("im" + std::to_string(i + 1) + ".dcm"), s);
    }
    write_bytes(dir.file("DICOMDIR"), std::vector<uint8_t>(200, 0)); // not a slice: skipped

    VolumeArgs args;
    args.inputs = {dir.path.string()};
    const LoadedVolume lv = load_volume(args);
    assert_string_equal(lv.kind.c_str(), "DICOM series");
    const Volume &v = *lv.volume;
    assert_int_equal(v.nx, 5);
    assert_int_equal(v.ny, 4);
    assert_int_equal(v.nz, 4);
    assert_int_equal(v.type, VSH_SCALAR_S16); // modality values go below zero
    // z = 0 is the lowest position: im4 (first_value 1300), then im3, im2, im1
    for (uint32_t k = 0; k < 4; ++k) {
        const int first = 1000 + 100 * (3 - static_cast<int>(k));
        assert_int_equal(v.get(v.index(0, 0, k)), first - 1024);
        assert_int_equal(v.get(v.index(4, 3, k)), first + 34 - 1024);
    }
    assert_true(std::fabs(v.aspect[0] - 0.25) < 1e-9);
    assert_true(std::fabs(v.aspect[1] - 0.5) < 1e-9);
    assert_true(std::fabs(v.aspect[2] - 3.0) < 1e-9);

    // order_series on its own
    std::vector<SliceKey> keys = {{"b", true, 2.0}, {"a", true, -1.0}, {"c", true, 0.5}};
    const std::vector<size_t> order = order_series(keys);
    assert_int_equal(order[0], 1);
    assert_int_equal(order[1], 2);
    assert_int_equal(order[2], 0);
}

void test_dicom_order_by_name_and_unsigned(void **)
{
    TempDir dir("volume_io");
    const char *names[3] = {"slice10.dcm", "slice2.dcm", "slice1.dcm"};
    const int number[3] = {10, 2, 1};
    for (int i = 0; i < 3; ++i) {
        DicomSlice s;
        s.position = false;
        s.pixel_signed = false;
        s.first_value = 40000 + number[i]; // unsigned, above 32767
        write_dicom(dir.file(names[i]), s);
    }
    const Volume v = read_dicom_series(list_dicom_files(dir.path.string()), "n");
    assert_int_equal(v.type, VSH_SCALAR_U16);
    assert_int_equal(v.get(v.index(0, 0, 0)), 40001);
    assert_int_equal(v.get(v.index(0, 0, 1)), 40002);
    assert_int_equal(v.get(v.index(0, 0, 2)), 40010);
}

void test_dicom_bad_inputs(void **)
{
    TempDir dir("volume_io");
    std::vector<std::string> files;
    for (int i = 0; i < 3; ++i) {
        DicomSlice s;
        s.z = i;
        s.rows = i == 1 ? 6 : 4; // the second is taller
        files.push_back(dir.file("d" + std::to_string(i) + ".dcm"));
        write_dicom(files.back(), s);
    }
    expect_error_naming([&] { read_dicom_series(files, "d"); }, files[1], "5x6");

    DicomSlice no_position;
    no_position.position = false;
    write_dicom(files[1], no_position);
    expect_error_naming([&] { read_dicom_series(files, "d"); }, files[1], "no slice position");

    DicomSlice duplicate;
    duplicate.z = 2; // the same as d2
    write_dicom(files[1], duplicate);
    expect_error_naming([&] { read_dicom_series(files, "d"); }, files[2], "same slice position");

    const std::string broken = dir.file("broken.dcm");
    std::vector<uint8_t> b = read_bytes(files[0]);
    b.resize(b.size() - 20); // pixel data cut short
    write_bytes(broken, b);
    expect_error_naming([&] { read_dicom_series({files[0], broken}, "d"); }, broken, nullptr);

    const std::string garbage = dir.file("garbage.dcm");
    write_bytes(garbage, std::vector<uint8_t>(300, 0x41));
    expect_error_naming([&] { read_dicom_series({files[0], garbage}, "d"); }, garbage, nullptr);

    const std::string missing = dir.file("missing.dcm");
    expect_error_naming([&] { read_dicom_series({files[0], missing}, "d"); }, missing, "no such file");
}

// ---- the dispatcher ---------------------------------------------------------------------------

void test_load_volume_dispatch(void **)
{
    TempDir dir("volume_io");
    VolumeArgs a;
    a.inputs = {"checkerboard"};
    const LoadedVolume b = load_volume(a);
    assert_string_equal(b.kind.c_str(), "built-in");
    assert_int_equal(b.volume->nx, 64);

    const Volume v = random_volume("n", 4, 4, 4, VSH_SCALAR_U8, {1, 1, 3});
    const std::string nrrd = dir.file("n.nrrd");
    write_nrrd(v, nrrd, ByteOrder::little);
    a.inputs = {nrrd};
    const LoadedVolume n = load_volume(a);
    assert_string_equal(n.kind.c_str(), "NRRD");
    assert_true(n.aspect[2] == 3.0);
    a.aspect = "1:1:2"; // --aspect overrides the file's spacing
    assert_true(load_volume(a).volume->aspect[2] == 2.0);
    a.aspect.clear();

    NormalizedVolume w;
    w.nx = w.ny = w.nz = 2;
    w.words.assign(8, 0x01020304u);
    const std::string vshn = dir.file("w.vshn");
    write_nvol(w, vshn);
    a.inputs = {vshn};
    const LoadedVolume lw = load_volume(a);
    assert_true(lw.words.has_value() && !lw.volume.has_value());
    assert_true(lw.words->words == w.words);

    a.inputs = {dir.file("nothing_here.nrrd")};
    expect_error_naming([&] { load_volume(a); }, a.inputs[0], "no such file");
    a.inputs = {"no_such_builtin"};
    expect_error_naming([&] { load_volume(a); }, "no_such_builtin", nullptr);
}

// ---- bad input (issue #11): sizes checked before allocation, the voxel limit, gaps ----------

// vsh render's axis limit: every reader refuses a longer axis, naming the file and the axis, from
// the header (the raw file here holds 64 bytes, not the 20,000 the dimensions claim).
void test_axis_limit_before_reading(void **)
{
    TempDir dir("axis_limit");
    const std::string small = dir.file("small.raw");
    write_bytes(small, std::vector<uint8_t>(64, 7));
    const std::string nrrd = dir.file("wide.nrrd");
    std::ofstream(nrrd) << "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 4097 2\nencoding: raw\n\nxxxxxxxx";
    // without a limit set, only the voxel count and the file size speak
    expect_error_naming([&] { read_raw(small, "s", {5000, 2, 2}, VSH_SCALAR_U8, ByteOrder::little, {1, 1, 1}); }, small,
                        "needs exactly 20000 bytes");
    set_max_axis(VSH_RENDER_DIM_MAX);
    expect_error_naming([&] { read_raw(small, "s", {5000, 2, 2}, VSH_SCALAR_U8, ByteOrder::little, {1, 1, 1}); }, small,
                        "axis x is 5000 voxels long, over the renderer's limit of 4096 per axis");
    expect_error_naming([&] { read_raw(small, "s", {2, 2, 4097}, VSH_SCALAR_U8, ByteOrder::little, {1, 1, 1}); }, small,
                        "axis z is 4097 voxels long");
    expect_error_naming([&] { read_nrrd(nrrd); }, nrrd, "4097 voxels along one axis, over the renderer's limit of 4096");
    expect_error_naming([&] { check_voxel_count("f", 4096, 4097, 1, 1); }, "f", "axis y is 4097");
    assert_int_equal(check_voxel_count("f", 4096, 1, 1, 1), 4096);
    set_max_axis(UINT32_MAX);
}

// Directions are scaled to a largest component of 1, so huge components stay finite downstream.
void test_directions_scaled(void **)
{
    const auto huge = parse_vector("1e308,-1e308,5e307", "--view");
    assert_true(huge[0] == 1.0 && huge[1] == -1.0 && huge[2] == 0.5);
    const auto small = parse_vector("0,0.25,-0.5", "--light");
    assert_true(small[0] == 0.0 && small[1] == 0.5 && small[2] == -1.0);
    expect_error_naming([&] { parse_vector("0,0,0", "--up"); }, "--up", "no direction");
}

void test_limits_and_lying_sizes(void **)
{
    TempDir dir("volume_io");
    const std::string empty = dir.file("empty.raw");
    write_bytes(empty, {});
    // a byte count that wraps 64 bits would once have allocated 0 bytes for 2^64 voxels
    expect_error_naming([&] { read_raw(empty, "e", {4194304u, 4194304u, 1048576u}, VSH_SCALAR_U8, ByteOrder::little, {1, 1, 1}); },
                        empty, "overflows 64 bits");
    expect_error_naming([&] { read_raw(empty, "e", {2097152u, 2097152u, 2097152u}, VSH_SCALAR_U16, ByteOrder::little, {1, 1, 1}); },
                        empty, "overflows size_t");
    // a header that lies: refused by size before anything is allocated
    expect_error_naming([&] { read_raw(empty, "e", {2048, 2048, 2048}, VSH_SCALAR_U8, ByteOrder::little, {1, 1, 1}); },
                        empty, "over the limit");
    const std::string small = dir.file("small.raw");
    write_bytes(small, std::vector<uint8_t>(64, 7));
    set_max_voxels(63);
    expect_error_naming([&] { read_raw(small, "s", {4, 4, 4}, VSH_SCALAR_U8, ByteOrder::little, {1, 1, 1}); }, small,
                        "64 voxels, over the limit of 63");
    set_max_voxels(64);
    assert_int_equal(read_raw(small, "s", {4, 4, 4}, VSH_SCALAR_U8, ByteOrder::little, {1, 1, 1}).voxels(), 64);
    set_max_voxels(default_max_voxels);
    expect_error_naming([&] { parse_max_voxels("0", "--max-voxels"); }, "--max-voxels", "whole number");
    assert_int_equal(parse_max_voxels("1000", "--max-voxels"), 1000);

    // NRRD: a header with huge sizes is refused before Teem allocates for them
    const std::string huge = dir.file("huge.nrrd");
    const std::string text = "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 100000 100000 100000\nencoding: raw\n\nxx";
    write_bytes(huge, std::vector<uint8_t>(text.begin(), text.end()));
    expect_error_naming([&] { read_nrrd(huge); }, huge, "over the limit");
    const std::string dev = dir.file("dev.nhdr");
    const std::string dtext = "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\ndata file: /dev/zero\n";
    write_bytes(dev, std::vector<uint8_t>(dtext.begin(), dtext.end()));
    expect_error_naming([&] { read_nrrd(dev); }, dev, "not a regular file");

    // .vshn whose header integers were written little-endian: said so
    NormalizedVolume w;
    w.nx = 3;
    w.ny = w.nz = 1;
    w.words = {1, 2, 3};
    const std::string vshn = dir.file("w.vshn");
    write_nvol(w, vshn);
    std::vector<uint8_t> bytes = read_bytes(vshn);
    for (size_t field = 12; field < 24; field += 4) {
        std::swap(bytes[field], bytes[field + 3]);
        std::swap(bytes[field + 1], bytes[field + 2]);
    }
    write_bytes(vshn, bytes);
    expect_error_naming([&] { read_nvol(vshn); }, vshn, "little-endian");
}

void test_missing_slices(void **)
{
    TempDir dir("volume_io");
    // a zero-padded sequence with a gap: the slice after it is named
    std::vector<std::string> files;
    for (uint32_t n : {1u, 2u, 4u}) {
        const auto px = slice_pixels<uint8_t>(6, 4, n);
        files.push_back(dir.file("slice_00" + std::to_string(n) + ".png"));
        oiio_write(files.back(), 6, 4, 1, OIIO::TypeDesc::UINT8, px.data());
    }
    expect_error_naming([&] { read_slice_stack(files, "g", {1, 1, 1}); }, files[2], "slice 3 is missing");
    // a constant step is not a gap
    assert_int_equal(read_slice_stack({files[0], files[1]}, "g", {1, 1, 1}).nz, 2);

    // a DICOM series whose positions jump by two steps
    std::vector<std::string> series;
    for (double z : {0.0, 3.0, 9.0, 12.0}) {
        DicomSlice s;
        s.z = z;
        series.push_back(dir.file("ct" + std::to_string(series.size()) + ".dcm"));
        write_dicom(series.back(), s);
    }
    expect_error_naming([&] { read_dicom_series(series, "d"); }, series[2], "a slice is missing");
    // and the limit holds for DICOM too, before DCMTK decodes the pixels
    set_max_voxels(19);
    expect_error_naming([&] { read_dicom_series({series[0]}, "d"); }, series[0], "over the limit of 19");
    set_max_voxels(default_max_voxels);
}

} // namespace

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_nrrd_round_trip),
        cmocka_unit_test(test_nrrd_bad_inputs),
        cmocka_unit_test(test_raw_round_trip_and_size),
        cmocka_unit_test(test_nvol_round_trip_and_damage),
        cmocka_unit_test(test_stack_png_order_by_name),
        cmocka_unit_test(test_stack_tiff_u16_and_subimages),
        cmocka_unit_test(test_stack_bad_inputs),
        cmocka_unit_test(test_natural_order),
        cmocka_unit_test(test_dicom_order_by_position),
        cmocka_unit_test(test_dicom_order_by_name_and_unsigned),
        cmocka_unit_test(test_dicom_bad_inputs),
        cmocka_unit_test(test_load_volume_dispatch),
        cmocka_unit_test(test_limits_and_lying_sizes),
        cmocka_unit_test(test_axis_limit_before_reading),
        cmocka_unit_test(test_directions_scaled),
        cmocka_unit_test(test_missing_slices),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
