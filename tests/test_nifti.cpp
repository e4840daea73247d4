// test_nifti.cpp - the NIfTI reader on files this test writes with the NIfTI library: types, scaling, spacing, sform/qform to LPS, .nii.gz, NIfTI-2, bad files; and --header-bytes for raw.
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

// Before cmocka.h, whose fail() macro would break CLI11's headers.
#include "cli/cmd_render.hpp"

#include "support/tool_test.hpp"

#include <nifti2_io.h>

#include "base/error.hpp"
#include "support/tool_errors.hpp"
#include "io/nifti_io.hpp"
#include "io/raw_io.hpp"
#include "render/render_source.hpp"

using namespace vsh;
using vsh_test::TempDir;

using vsh_test::error_of;
using vsh_test::expect_error;

namespace {

constexpr int64_t NX = 6, NY = 5, NZ = 4;

// What a written test file holds.
struct Spec {
    int datatype = DT_UINT8;
    int nifti_type = NIFTI_FTYPE_NIFTI1_1;
    int64_t nt = 1;
    std::array<double, 3> spacing{0.9, 0.8, 1.5};
    double slope = 0.0, inter = 0.0;
    int sform_code = 0, qform_code = 0;
    std::array<std::array<double, 3>, 3> ras{}; // column a: RAS direction of index axis a (unit)
    std::function<double(size_t)> value = [](size_t i) { return double(i % 200); };
};

// Writes `spec` as path (.nii or .nii.gz) through nifti2_io.
void write_nifti(const std::string &path, const Spec &spec)
{
    const int64_t dims[8] = {spec.nt > 1 ? 4 : 3, NX, NY, NZ, spec.nt, 1, 1, 1};
    nifti_image *im = nifti_make_new_nim(dims, spec.datatype, 1);
    assert_non_null(im);
    for (int a = 0; a < 3; ++a)
        im->pixdim[a + 1] = spec.spacing[static_cast<size_t>(a)];
    im->dx = spec.spacing[0];
    im->dy = spec.spacing[1];
    im->dz = spec.spacing[2];
    im->xyz_units = NIFTI_UNITS_MM;
    im->scl_slope = spec.slope;
    im->scl_inter = spec.inter;
    nifti_dmat44 m{};
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            m.m[r][c] = spec.ras[static_cast<size_t>(c)][static_cast<size_t>(r)] * spec.spacing[static_cast<size_t>(c)];
    m.m[3][3] = 1.0;
    im->sform_code = spec.sform_code;
    if (spec.sform_code)
        im->sto_xyz = m;
    im->qform_code = spec.qform_code;
    if (spec.qform_code) {
        double dx, dy, dz, qfac;
        nifti_dmat44_to_quatern(m, &im->quatern_b, &im->quatern_c, &im->quatern_d, &im->qoffset_x, &im->qoffset_y,
                                &im->qoffset_z, &dx, &dy, &dz, &qfac);
        im->qfac = qfac;
    }
    const size_t n = static_cast<size_t>(im->nvox);
    for (size_t i = 0; i < n; ++i) {
        const double v = spec.value(i);
        switch (spec.datatype) {
        case DT_UINT8: static_cast<uint8_t *>(im->data)[i] = static_cast<uint8_t>(v); break;
        case DT_INT16: static_cast<int16_t *>(im->data)[i] = static_cast<int16_t>(v); break;
        case DT_UINT16: static_cast<uint16_t *>(im->data)[i] = static_cast<uint16_t>(v); break;
        case DT_FLOAT32: static_cast<float *>(im->data)[i] = static_cast<float>(v); break;
        case DT_INT32: static_cast<int32_t *>(im->data)[i] = static_cast<int32_t>(v); break;
        default: break;
        }
    }
    assert_int_equal(nifti_set_filenames(im, path.c_str(), 0, 1), 0);
    if (spec.nifti_type == NIFTI_FTYPE_NIFTI2_1) {
        // nifti_image_write of this library writes no NIfTI-2 header: the header from the
        // library's converter, then 4 zero extension bytes, then the data, by hand.
        nifti_2_header h2;
        im->nifti_type = NIFTI_FTYPE_NIFTI2_1;
        assert_int_equal(nifti_convert_nim2n2hdr(im, &h2), 0);
        h2.vox_offset = 544;
        std::memcpy(h2.magic, "n+2\0\r\n\032\n", 8);
        std::ofstream out(path, std::ios::binary);
        out.write(reinterpret_cast<const char *>(&h2), sizeof h2);
        out.write("\0\0\0\0", 4);
        out.write(static_cast<const char *>(im->data), static_cast<std::streamsize>(im->nvox * im->nbyper));
    } else {
        nifti_image_write(im);
    }
    nifti_image_free(im);
    assert_true(std::filesystem::exists(path));
}

void near3(const std::array<double, 3> &got, const std::array<double, 3> &want)
{
    for (size_t a = 0; a < 3; ++a)
        if (std::fabs(got[a] - want[a]) > 1e-5) {
            std::printf("  got %g %g %g, want %g %g %g\n", got[0], got[1], got[2], want[0], want[1], want[2]);
            fail();
        }
}

std::array<double, 3> column(const std::array<std::array<double, 3>, 3> &m, size_t a) { return {m[0][a], m[1][a], m[2][a]}; }

const std::array<std::array<double, 3>, 3> identity{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};

void test_u8_spacing_and_sform(void **)
{
    TempDir dir("nifti");
    Spec s;
    s.sform_code = NIFTI_XFORM_SCANNER_ANAT;
    s.ras = identity; // index axes along R, A, S
    write_nifti(dir.file("a.nii"), s);
    const NiftiVolume n = read_nifti(dir.file("a.nii"));
    assert_string_equal(n.format.c_str(), "NIfTI-1");
    assert_true(n.note.empty());
    assert_int_equal(n.volume.type, VSH_SCALAR_U8);
    assert_int_equal(n.volume.nx, NX);
    assert_int_equal(n.volume.ny, NY);
    assert_int_equal(n.volume.nz, NZ);
    near3(n.volume.aspect, {0.9, 0.8, 1.5});
    for (size_t i = 0; i < n.volume.voxels(); ++i)
        assert_int_equal(n.volume.get(i), int(i % 200));
    assert_true(n.volume.patient_axes.has_value());
    // RAS +x (right) is LPS -x; RAS +y (anterior) is LPS -y; superior stays.
    near3(column(*n.volume.patient_axes, 0), {-1, 0, 0});
    near3(column(*n.volume.patient_axes, 1), {0, -1, 0});
    near3(column(*n.volume.patient_axes, 2), {0, 0, 1});

    // No sform, no qform: orientation unknown.
    Spec bare;
    write_nifti(dir.file("bare.nii"), bare);
    assert_false(read_nifti(dir.file("bare.nii")).volume.patient_axes.has_value());
}

void test_qform_rotation_gz(void **)
{
    TempDir dir("nifti");
    Spec s;
    s.qform_code = NIFTI_XFORM_SCANNER_ANAT;
    // Stored in LPS order: i to the left, j posterior, k superior (a DICOM-like file) ...
    s.ras = {{{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}}};
    write_nifti(dir.file("lps.nii.gz"), s);
    const NiftiVolume n = read_nifti(dir.file("lps.nii.gz"));
    assert_true(n.volume.patient_axes.has_value());
    near3(column(*n.volume.patient_axes, 0), {1, 0, 0});
    near3(column(*n.volume.patient_axes, 1), {0, 1, 0});
    near3(column(*n.volume.patient_axes, 2), {0, 0, 1});
    for (size_t i = 0; i < n.volume.voxels(); ++i)
        assert_int_equal(n.volume.get(i), int(i % 200));
    near3(n.volume.aspect, {0.9, 0.8, 1.5});

    // ... and one turned: i superior, j right, k anterior (sform wins over a different qform).
    Spec t = s;
    t.sform_code = NIFTI_XFORM_ALIGNED_ANAT;
    t.ras = {{{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}};
    write_nifti(dir.file("turned.nii.gz"), t);
    const NiftiVolume u = read_nifti(dir.file("turned.nii.gz"));
    near3(column(*u.volume.patient_axes, 0), {0, 0, 1});
    near3(column(*u.volume.patient_axes, 1), {-1, 0, 0});
    near3(column(*u.volume.patient_axes, 2), {0, -1, 0});
}

void test_scaling(void **)
{
    TempDir dir("nifti");
    // CT stored as u16 with intercept -1024: HU -1024 .. 2071, exact in s16.
    Spec ct;
    ct.datatype = DT_UINT16;
    ct.slope = 1.0;
    ct.inter = -1024.0;
    ct.value = [](size_t i) { return double((i * 37) % 3096); };
    write_nifti(dir.file("ct.nii.gz"), ct);
    const NiftiVolume c = read_nifti(dir.file("ct.nii.gz"));
    assert_int_equal(c.volume.type, VSH_SCALAR_S16);
    for (size_t i = 0; i < c.volume.voxels(); ++i)
        assert_int_equal(c.volume.get(i), int((i * 37) % 3096) - 1024);
    assert_true(c.note.find("integers") != std::string::npos);

    // Slope 0.5 over a span of hundreds: rounded to the nearest integer, within half a unit.
    Spec half;
    half.datatype = DT_INT16;
    half.slope = 0.5;
    half.inter = 10.0;
    half.value = [](size_t i) { return double(i) * 7.0; };
    write_nifti(dir.file("half.nii"), half);
    const NiftiVolume h = read_nifti(dir.file("half.nii"));
    for (size_t i = 0; i < h.volume.voxels(); ++i)
        assert_true(std::fabs(h.volume.get(i) - (0.5 * double(i) * 7.0 + 10.0)) <= 0.5);
    assert_true(h.note.find("rounded") != std::string::npos);

    // Float 0 .. 1: too small a span to round, mapped onto u16 0 .. 65535.
    Spec unit;
    unit.datatype = DT_FLOAT32;
    unit.value = [](size_t i) { return double(i) / double(NX * NY * NZ - 1); };
    write_nifti(dir.file("unit.nii"), unit);
    const NiftiVolume f = read_nifti(dir.file("unit.nii"));
    assert_int_equal(f.volume.type, VSH_SCALAR_U16);
    assert_int_equal(f.volume.get(0), 0);
    assert_int_equal(f.volume.get(f.volume.voxels() - 1), 65535);
    assert_true(std::abs(f.volume.get(60) - int(std::lround(60.0 / double(NX * NY * NZ - 1) * 65535.0))) <= 1);
    assert_true(f.note.find("mapped linearly") != std::string::npos);

    // int32 holding small integers: held as u8.
    Spec wide;
    wide.datatype = DT_INT32;
    write_nifti(dir.file("wide.nii"), wide);
    assert_int_equal(read_nifti(dir.file("wide.nii")).volume.type, VSH_SCALAR_U8);
}

void test_nifti2_and_dispatch(void **)
{
    TempDir dir("nifti");
    Spec s;
    s.nifti_type = NIFTI_FTYPE_NIFTI2_1;
    s.datatype = DT_INT16;
    s.value = [](size_t i) { return double(i) - 60.0; };
    write_nifti(dir.file("two.nii"), s);
    const NiftiVolume n = read_nifti(dir.file("two.nii"));
    assert_string_equal(n.format.c_str(), "NIfTI-2");
    assert_int_equal(std::filesystem::file_size(dir.file("two.nii")), 544 + NX * NY * NZ * 2); // the 540-byte header, 4 extension bytes
    assert_int_equal(n.volume.get(0), -60);

    VolumeArgs a;
    a.inputs = {dir.file("two.nii")};
    const LoadedVolume lv = load_volume(a);
    assert_string_equal(lv.kind.c_str(), "NIfTI-2");
    near3(lv.aspect, {0.9, 0.8, 1.5});

    // vsh render reads it by name.
    RenderOptions o;
    o.inputs = {dir.file("two.nii")};
    o.output = dir.file("two.png");
    o.size = "32";
    o.no_progress = true;
    run_render(o);
    assert_true(std::filesystem::exists(dir.file("two.png")));
}

void test_bad_files(void **)
{
    TempDir dir("nifti");
    Spec four;
    four.nt = 2;
    write_nifti(dir.file("four.nii"), four);
    expect_error([&] { read_nifti(dir.file("four.nii")); }, "only a 3-D volume");

    Spec good;
    write_nifti(dir.file("good.nii"), good);
    const auto size = std::filesystem::file_size(dir.file("good.nii"));
    std::filesystem::copy_file(dir.file("good.nii"), dir.file("short.nii"));
    std::filesystem::resize_file(dir.file("short.nii"), size - 10);
    expect_error([&] { read_nifti(dir.file("short.nii")); }, "short.nii: cannot read the voxel data");

    std::ofstream(dir.file("text.nii")) << "this is not a NIfTI file at all, it is a sentence of text";
    expect_error([&] { read_nifti(dir.file("text.nii")); }, "not a NIfTI-1 or NIfTI-2 file");
    expect_error([&] { read_nifti(dir.file("missing.nii")); }, "missing.nii");

    std::ofstream(dir.file("broken.nii.gz")) << "\x1f\x8b not really gzip";
    expect_error([&] { read_nifti(dir.file("broken.nii.gz")); }, "broken.nii.gz");
}

void test_raw_header_bytes(void **)
{
    TempDir dir("nifti");
    // A raw file with a 62-byte header, as some MRI exports have.
    std::vector<uint8_t> bytes(62, 0xAB);
    for (int i = 0; i < 4 * 4 * 3; ++i)
        bytes.push_back(static_cast<uint8_t>(i * 5));
    std::ofstream(dir.file("h.raw"), std::ios::binary).write(reinterpret_cast<const char *>(bytes.data()),
                                                              static_cast<std::streamsize>(bytes.size()));
    VolumeArgs a;
    a.inputs = {dir.file("h.raw")};
    a.dims = "4x4x3";
    a.type = "u8";
    a.header_bytes = "62";
    const LoadedVolume lv = load_volume(a);
    for (size_t i = 0; i < lv.volume->voxels(); ++i)
        assert_int_equal(lv.volume->get(i), int(i * 5));
    a.header_bytes = "61";
    expect_error([&] { load_volume(a); }, "after a 61-byte header needs exactly 109 bytes");
    a.header_bytes = "-3";
    expect_error([&] { load_volume(a); }, "--header-bytes");
    a.header_bytes = "62";
    a.dims.clear();
    a.type.clear();
    expect_error([&] { load_volume(a); }, "--header-bytes");
}

} // namespace

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_u8_spacing_and_sform),
        cmocka_unit_test(test_qform_rotation_gz),
        cmocka_unit_test(test_scaling),
        cmocka_unit_test(test_nifti2_and_dispatch),
        cmocka_unit_test(test_bad_files),
        cmocka_unit_test(test_raw_header_bytes),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
