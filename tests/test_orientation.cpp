// test_orientation.cpp - patient axes end to end: an asymmetric head phantom written as NRRD, NIfTI and DICOM in several orientations, read back, rendered from every named view, and checked from the picture; plus the codes, the degenerate-axes errors and the raw default.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <utility>
#include <vector>

// Before cmocka.h, whose fail() macro would break CLI11's headers.
#include "cli/cmd_render.hpp"

#include "support/tool_test.hpp"

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcuid.h>
#include <nifti2_io.h>
#include <teem/nrrd.h>

#include "base/error.hpp"
#include "base/orientation.hpp"
#include "io/dicom_io.hpp"
#include "io/nifti_io.hpp"
#include "io/nrrd_io.hpp"
#include "render/anatomical_view.hpp"
#include "render/render_run.hpp"

using namespace vsh;
using vsh_test::TempDir;

namespace {

// ---- the phantom ---------------------------------------------------------------------------
// In patient space (LPS, mm, centred on 0): a head ellipsoid (value 100), a nose on its anterior
// side (180), a marker on top (240) and an ear on the patient's left (200), each a ball half
// sunk into the head, so each is seen only from its own side.  Values are exact (no soft edge):
// the classification below gives each one colour.
constexpr int head_value = 100, nose_value = 180, ear_value = 200, marker_value = 240;
const glm::dvec3 head_radii(20, 24, 26);              // L-R, A-P, S-I semi-axes
const glm::dvec3 nose_centre(0, -24, 0), ear_centre(20, 0, 0), marker_centre(0, 0, 26);
constexpr double nose_radius = 6, ear_radius = 5, marker_radius = 5;
const glm::dvec3 half_box(27, 32, 33);                // what must be inside the volume, per LPS axis
constexpr double step = 2.0;                          // voxel spacing, mm

int phantom_value(const glm::dvec3 &p)
{
    if (glm::length(p - marker_centre) <= marker_radius) return marker_value;
    if (glm::length(p - nose_centre) <= nose_radius) return nose_value;
    if (glm::length(p - ear_centre) <= ear_radius) return ear_value;
    if (glm::length(p / head_radii) <= 1.0) return head_value;
    return 0;
}

// The phantom sampled on a grid whose index axes point along `axes` (columns, LPS): voxel i is at
// axes * step * (i - centre).  Enough voxels per axis to hold the box in any rotation.
struct Grid {
    PatientAxes axes{};
    std::array<uint32_t, 3> n{};
    Volume volume;
};

glm::dvec3 column(const PatientAxes &m, size_t a) { return {m[0][a], m[1][a], m[2][a]}; }

glm::dvec3 patient_point(const Grid &g, const std::array<uint32_t, 3> &i)
{
    glm::dvec3 p(0.0);
    for (size_t a = 0; a < 3; ++a)
        p += column(g.axes, a) * (step * (double(i[a]) - (g.n[a] - 1) / 2.0));
    return p;
}

Grid make_grid(const PatientAxes &axes)
{
    Grid g;
    g.axes = axes;
    for (size_t a = 0; a < 3; ++a) {
        const glm::dvec3 c = glm::abs(column(axes, a));
        g.n[a] = 2u * static_cast<uint32_t>(std::ceil(glm::dot(c, half_box) / step)) + 1u;
    }
    g.volume = Volume("phantom", g.n[0], g.n[1], g.n[2], VSH_SCALAR_U8, {step, step, step});
    for (uint32_t z = 0; z < g.n[2]; ++z)
        for (uint32_t y = 0; y < g.n[1]; ++y)
            for (uint32_t x = 0; x < g.n[0]; ++x)
                g.volume.set(g.volume.index(x, y, z), phantom_value(patient_point(g, {x, y, z})));
    return g;
}

// ---- writers (each through its own library, not through the tool) --------------------------

// NRRD in the given space: "left-posterior-superior" or "right-anterior-superior".
void write_nrrd_file(const std::string &path, const Grid &g, int space)
{
    std::vector<uint8_t> data = g.volume.bytes;
    Nrrd *n = nrrdNew();
    assert_int_equal(nrrdWrap_va(n, data.data(), nrrdTypeUChar, 3u, size_t(g.n[0]), size_t(g.n[1]), size_t(g.n[2])), 0);
    assert_int_equal(nrrdSpaceSet(n, space), 0);
    const double flip = space == nrrdSpaceRightAnteriorSuperior ? -1.0 : 1.0; // x and y of RAS
    double dirs[NRRD_DIM_MAX][NRRD_SPACE_DIM_MAX] = {};
    for (size_t a = 0; a < 3; ++a) {
        dirs[a][0] = flip * g.axes[0][a] * step;
        dirs[a][1] = flip * g.axes[1][a] * step;
        dirs[a][2] = g.axes[2][a] * step;
    }
    nrrdAxisInfoSet_nva(n, nrrdAxisInfoSpaceDirection, dirs);
    int centers[3] = {nrrdCenterCell, nrrdCenterCell, nrrdCenterCell};
    nrrdAxisInfoSet_nva(n, nrrdAxisInfoCenter, centers);
    const int status = nrrdSave(path.c_str(), n, nullptr);
    if (status)
        std::printf("  teem: %s\n", biffGetDone(NRRD));
    assert_int_equal(status, 0);
    nrrdNix(n);
}

// NIfTI-1 with the axes in the sform (RAS, as NIfTI stores them), qform unset.
void write_nifti_file(const std::string &path, const Grid &g)
{
    const int64_t dims[8] = {3, g.n[0], g.n[1], g.n[2], 1, 1, 1, 1};
    nifti_image *im = nifti_make_new_nim(dims, DT_UINT8, 1);
    assert_non_null(im);
    im->pixdim[1] = im->pixdim[2] = im->pixdim[3] = step;
    im->dx = im->dy = im->dz = step;
    im->xyz_units = NIFTI_UNITS_MM;
    nifti_dmat44 m{};
    for (size_t a = 0; a < 3; ++a) {
        m.m[0][a] = -g.axes[0][a] * step;
        m.m[1][a] = -g.axes[1][a] * step;
        m.m[2][a] = g.axes[2][a] * step;
    }
    m.m[3][3] = 1.0;
    im->sform_code = NIFTI_XFORM_SCANNER_ANAT;
    im->sto_xyz = m;
    std::copy(g.volume.bytes.begin(), g.volume.bytes.end(), static_cast<uint8_t *>(im->data));
    assert_int_equal(nifti_set_filenames(im, path.c_str(), 0, 1), 0);
    nifti_image_write(im);
    nifti_image_free(im);
}

std::string ds_numbers(std::initializer_list<double> v)
{
    std::string s;
    char buf[32];
    for (double x : v) {
        std::snprintf(buf, sizeof buf, "%.6f", x + 0.0);
        s += (s.empty() ? "" : "\\") + std::string(buf);
    }
    return s;
}

// A DICOM series, one 8-bit file per z slice, files named in reverse slice order (the reader
// must order them by position).  The slice direction is the grid's z axis, whichever way the
// normal row x column points.
std::vector<std::string> write_dicom_series(const TempDir &dir, const std::string &stem, const Grid &g)
{
    std::vector<std::string> files;
    const glm::dvec3 x = column(g.axes, 0), y = column(g.axes, 1);
    for (uint32_t z = 0; z < g.n[2]; ++z) {
        DcmFileFormat ff;
        DcmDataset *ds = ff.getDataset();
        char uid[100];
        const std::pair<DcmTagKey, std::string> text[] = {
            {DCM_SOPClassUID, UID_MRImageStorage},
            {DCM_SOPInstanceUID, dcmGenerateUniqueIdentifier(uid, SITE_INSTANCE_UID_ROOT)},
            {DCM_Modality, "MR"},
            {DCM_PhotometricInterpretation, "MONOCHROME2"}};
        for (const auto &t : text)
            assert_true(ds->putAndInsertString(t.first, t.second.c_str()).good());
        // An 8-bit unsigned monochrome image of n[0] columns (x) by n[1] rows (y).
        const std::pair<DcmTagKey, uint32_t> numbers[] = {
            {DCM_Rows, g.n[1]}, {DCM_Columns, g.n[0]}, {DCM_SamplesPerPixel, 1}, {DCM_BitsAllocated, 8},
            {DCM_BitsStored, 8}, {DCM_HighBit, 7},   {DCM_PixelRepresentation, 0}};
        for (const auto &t : numbers)
            assert_true(ds->putAndInsertUint16(t.first, static_cast<Uint16>(t.second)).good());
        ds->putAndInsertString(DCM_PixelSpacing, ds_numbers({step, step}).c_str());
        const glm::dvec3 p = patient_point(g, {0, 0, z});
        ds->putAndInsertString(DCM_ImagePositionPatient, ds_numbers({p.x, p.y, p.z}).c_str());
        ds->putAndInsertString(DCM_ImageOrientationPatient, ds_numbers({x.x, x.y, x.z, y.x, y.y, y.z}).c_str());
        const size_t plane = size_t(g.n[0]) * g.n[1];
        assert_true(ds->putAndInsertUint8Array(DCM_PixelData, g.volume.bytes.data() + z * plane,
                                               static_cast<unsigned long>(plane)).good());
        const std::string file = dir.file(stem + "_" + std::to_string(1000 - z) + ".dcm");
        assert_true(ff.saveFile(file.c_str(), EXS_LittleEndianExplicit).good());
        files.push_back(file);
    }
    return files;
}

// ---- render and look -----------------------------------------------------------------------

// Each feature in one colour, the head white; everything else air.
RenderScene phantom_scene(const Volume &v)
{
    RenderScene s = make_render_scene(v, "value");
    for (RenderMaterial &m : s.materials)
        m.a = 0;
    auto paint = [&](int value, uint8_t r, uint8_t g, uint8_t b) {
        RenderMaterial &m = s.materials[static_cast<size_t>(value)];
        m.r = r, m.g = g, m.b = b, m.a = 255;
        m.ka = 0.4, m.kd = 0.6; // lit enough from any side to keep the hue
    };
    paint(head_value, 255, 255, 255);
    paint(nose_value, 255, 0, 0);
    paint(ear_value, 0, 0, 255);
    paint(marker_value, 0, 255, 0);
    return s;
}

struct Blob {
    size_t count = 0;
    double x = 0, y = 0; // centroid, image pixels (y down)
};

struct Look {
    Blob head, nose, ear, marker;
};

Look look_at(const RgbImage &im)
{
    Look l;
    for (uint32_t y = 0; y < im.height; ++y)
        for (uint32_t x = 0; x < im.width; ++x) {
            const uint8_t *p = im.at(x, y);
            const int r = p[0], g = p[1], b = p[2];
            Blob *blob = nullptr;
            if (r > 30 && r > 2 * g && r > 2 * b) blob = &l.nose;
            else if (g > 30 && g > 2 * r && g > 2 * b) blob = &l.marker;
            else if (b > 30 && b > 2 * r && b > 2 * g) blob = &l.ear;
            else if (r > 30 && std::abs(r - g) < 12 && std::abs(r - b) < 12) blob = &l.head;
            if (blob) {
                blob->count++;
                blob->x += x;
                blob->y += y;
            }
        }
    for (Blob *b : {&l.head, &l.nose, &l.ear, &l.marker})
        if (b->count) {
            b->x /= double(b->count);
            b->y /= double(b->count);
        }
    return l;
}

// Where a feature must be relative to the head's centroid: "hidden", or two characters for x
// and y: '-' left / up, '+' right / down, '0' within 3 pixels, '?' either.
bool place_ok(const Blob &head, const Blob &f, const std::string &want, std::string &why)
{
    char buf[160];
    if (want == "hidden") {
        std::snprintf(buf, sizeof buf, "%zu pixels, want hidden", f.count);
        why = buf;
        return f.count <= 3;
    }
    std::snprintf(buf, sizeof buf, "%zu pixels at (%+.1f, %+.1f) from the head's centre, want %s", f.count,
                  f.x - head.x, f.y - head.y, want.c_str());
    why = buf;
    if (f.count < 6)
        return false;
    const double d[2] = {f.x - head.x, f.y - head.y};
    for (int k = 0; k < 2; ++k) {
        const char w = want[static_cast<size_t>(k)];
        if ((w == '-' && !(d[k] < -3)) || (w == '+' && !(d[k] > 3)) || (w == '0' && !(std::fabs(d[k]) <= 3)))
            return false;
    }
    return true;
}

// What each named view must show (anatomical: docs/orientation.md).
struct Expect {
    const char *view, *nose, *marker, *ear;
};
const Expect expected[] = {
    {"front", "00", "0-", "+0"},      {"back", "hidden", "0-", "-0"},   {"left", "-0", "0-", "00"},
    {"right", "+0", "0-", "hidden"}, {"top", "0-", "00", "-0"},      {"bottom", "0-", "hidden", "+0"},
    {"oblique", "-?", "?-", "+?"},
};

// Renders every named view of v (64x64) with `o`; returns the failures, one line each.
std::vector<std::string> check_views(const Volume &v, const Orientation &o, const std::string &label,
                                     std::vector<std::array<double, 7>> *front_views = nullptr,
                                     bool drop_mirror = false)
{
    std::vector<std::string> failures;
    RenderInput input(v, phantom_scene(v));
    for (const Expect &e : expected) {
        RenderSettings s;
        s.view = oriented_view(e.view, "", "value", o);
        if (drop_mirror)
            s.view.mirror = false;
        s.light = resolve_light("auto", s.view);
        s.width = s.height = 64;
        s.progress = false;
        if (front_views && std::string(e.view) == "front")
            front_views->push_back({s.view.dir[0], s.view.dir[1], s.view.dir[2], s.view.up[0], s.view.up[1], s.view.up[2],
                                    s.view.mirror ? 1.0 : 0.0});
        const Look l = look_at(render_volume(input, s).image);
        if (l.head.count < 300) {
            failures.push_back(label + " " + e.view + ": the head covers only " + std::to_string(l.head.count) + " pixels");
            continue;
        }
        const std::pair<const char *, std::pair<const Blob *, const char *>> parts[] = {
            {"nose", {&l.nose, e.nose}}, {"marker", {&l.marker, e.marker}}, {"ear", {&l.ear, e.ear}}};
        for (const auto &p : parts) {
            std::string why;
            if (!place_ok(l.head, *p.second.first, p.second.second, why))
                failures.push_back(label + " " + e.view + ": the " + p.first + ": " + why);
        }
    }
    return failures;
}

void expect_no_failures(const std::vector<std::string> &failures)
{
    for (const std::string &f : failures)
        std::printf("  FAIL %s\n", f.c_str());
    assert_int_equal(failures.size(), 0);
}

// The orientations every format is written in: LPS, RAS, a left-handed LAS, the raw default
// RPI, two permutations with flips (SAL, IRP), and for NRRD also an oblique one.
const char *const codes[] = {"LPS", "RAS", "LAS", "RPI", "SAL", "IRP"};

void expect_axes(const Volume &v, const Grid &g, const std::string &label)
{
    assert_true(v.patient_axes.has_value());
    for (size_t r = 0; r < 3; ++r)
        for (size_t a = 0; a < 3; ++a)
            if (std::fabs((*v.patient_axes)[r][a] - g.axes[r][a]) > 1e-5) {
                std::printf("  %s: axes[%zu][%zu] = %f, want %f\n", label.c_str(), r, a, (*v.patient_axes)[r][a], g.axes[r][a]);
                fail();
            }
}

PatientAxes rotated_lps(double degrees_about_s, double degrees_about_l)
{
    const double a = degrees_about_s * M_PI / 180.0, b = degrees_about_l * M_PI / 180.0;
    const glm::dmat3 rz(std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a), 0, 0, 0, 1); // columns
    const glm::dmat3 rx(1, 0, 0, 0, std::cos(b), std::sin(b), 0, -std::sin(b), std::cos(b));
    const glm::dmat3 m = rz * rx;
    PatientAxes out{};
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            out[static_cast<size_t>(r)][static_cast<size_t>(c)] = m[c][r];
    return out;
}

void test_nrrd_orientations(void **)
{
    TempDir dir("orient_nrrd");
    std::vector<std::string> failures;
    std::vector<std::array<double, 7>> fronts;
    for (const char *code : codes) {
        const Grid g = make_grid(axes_of_code(code, "test"));
        // LPS-flavoured codes in LPS space, the others in RAS space: both conversions are used.
        const int space = code[1] == 'P' || code[0] == 'S' ? nrrdSpaceLeftPosteriorSuperior : nrrdSpaceRightAnteriorSuperior;
        const std::string path = dir.file(std::string(code) + ".nrrd");
        write_nrrd_file(path, g, space);
        if (const char *keep = std::getenv("VSH_ORIENT_SAMPLES")) // for docs/orientation.md's pictures
            write_nrrd_file(std::string(keep) + "/phantom_" + code + ".nrrd", g, space);
        const Volume v = read_nrrd(path);
        expect_axes(v, g, path);
        const Orientation o = resolve_orientation(v.patient_axes, "NRRD", "");
        assert_string_equal(o.code.c_str(), code);
        assert_true(o.from_file);
        assert_int_equal(o.line().rfind(std::string(code) + " (from NRRD space directions)", 0), 0);
        assert_true(o.left_handed() == (std::string(code) == "LAS"));
        const auto f = check_views(v, o, path, &fronts);
        failures.insert(failures.end(), f.begin(), f.end());
    }
    // Oblique: turned 25 degrees about S and 15 about L.
    const Grid g = make_grid(rotated_lps(25, 15));
    write_nrrd_file(dir.file("oblique.nrrd"), g, nrrdSpaceLeftPosteriorSuperior);
    const Volume v = read_nrrd(dir.file("oblique.nrrd"));
    expect_axes(v, g, "oblique.nrrd");
    const Orientation o = resolve_orientation(v.patient_axes, "NRRD", "");
    assert_true(o.oblique);
    assert_string_equal(o.code.c_str(), "LPS");
    const auto f = check_views(v, o, "oblique.nrrd");
    failures.insert(failures.end(), f.begin(), f.end());
    expect_no_failures(failures);
    // The index-space front view (direction, up, mirror) differs between every two orientations
    // (LPS: +y up +z, RPI: +y up -z, RAS: -y up +z, LAS: the same mirrored, ...).
    for (size_t i = 0; i < fronts.size(); ++i)
        for (size_t j = i + 1; j < fronts.size(); ++j)
            assert_true(fronts[i] != fronts[j]);
}

void test_nifti_orientations(void **)
{
    TempDir dir("orient_nifti");
    std::vector<std::string> failures;
    for (const char *code : codes) {
        const Grid g = make_grid(axes_of_code(code, "test"));
        const std::string path = dir.file(std::string(code) + ".nii");
        write_nifti_file(path, g);
        const NiftiVolume n = read_nifti(path);
        expect_axes(n.volume, g, path);
        const Orientation o = resolve_orientation(n.volume.patient_axes, n.format, "");
        assert_string_equal(o.code.c_str(), code);
        assert_string_equal(o.source.c_str(), "from the NIfTI-1 sform/qform");
        const auto f = check_views(n.volume, o, path);
        failures.insert(failures.end(), f.begin(), f.end());
    }
    expect_no_failures(failures);
}

void test_dicom_orientations(void **)
{
    TempDir dir("orient_dicom");
    std::vector<std::string> failures;
    for (const char *code : codes) {
        const Grid g = make_grid(axes_of_code(code, "test"));
        const std::vector<std::string> files = write_dicom_series(dir, code, g);
        const Volume v = read_dicom_series(files, code);
        // The reader stacks slices along the normal row x column: for a left-handed grid (LAS)
        // that is the grid's -z, and the slices come in reverse.
        Grid as_read = g;
        const glm::dvec3 normal = glm::cross(column(g.axes, 0), column(g.axes, 1));
        const bool reversed = glm::dot(normal, column(g.axes, 2)) < 0;
        if (reversed)
            for (size_t r = 0; r < 3; ++r)
                as_read.axes[r][2] = -g.axes[r][2];
        expect_axes(v, as_read, code);
        assert_int_equal(v.nz, g.n[2]);
        const size_t plane = size_t(g.n[0]) * g.n[1];
        const size_t probe = (g.n[2] / 2 + 3) * plane + plane / 2; // a slice off the middle
        const size_t mirrored = reversed ? (g.n[2] - 1 - (g.n[2] / 2 + 3)) * plane + plane / 2 : probe;
        assert_int_equal(v.get(mirrored), g.volume.get(probe));
        const Orientation o = resolve_orientation(v.patient_axes, "DICOM series", "");
        assert_string_equal(o.source.c_str(), "from DICOM Image Orientation/Position (Patient)");
        const auto f = check_views(v, o, std::string(code) + " DICOM");
        failures.insert(failures.end(), f.begin(), f.end());
    }
    expect_no_failures(failures);
}

// The negative control: the same files with their axes ignored (the raw default in their place)
// must fail the picture checks - the checks can see a wrong orientation.
void test_ignoring_the_axes_is_caught(void **)
{
    for (const char *code : {"RAS", "SAL", "LPS"}) {
        const Grid g = make_grid(axes_of_code(code, "test"));
        const Orientation ignored = resolve_orientation(std::nullopt, "NRRD", "");
        assert_string_equal(ignored.code.c_str(), raw_default_orientation);
        const std::vector<std::string> f = check_views(g.volume, ignored, std::string(code) + " ignored");
        std::printf("  %s with its axes ignored: %zu failed checks (e.g. %s)\n", code, f.size(),
                    f.empty() ? "none" : f.front().c_str());
        assert_true(f.size() >= 3);
        // And with its axes, the same volume passes.
        assert_int_equal(check_views(g.volume, resolve_orientation(g.axes, "NRRD", ""), code).size(), 0);
    }
    // A left-handed grid rendered without the mirror shows the patient's mirror image: caught too.
    const Grid las = make_grid(axes_of_code("LAS", "test"));
    const Orientation with_axes = resolve_orientation(las.axes, "NRRD", "");
    assert_true(with_axes.left_handed());
    const std::vector<std::string> unmirrored = check_views(las.volume, with_axes, "LAS unmirrored", nullptr, true);
    std::printf("  LAS without the mirror: %zu failed checks\n", unmirrored.size());
    assert_true(unmirrored.size() >= 3);
    // The raw default is the grid itself: an RPI raw volume passes with no axes given.
    const Grid rpi = make_grid(axes_of_code("RPI", "test"));
    assert_int_equal(check_views(rpi.volume, resolve_orientation(std::nullopt, "raw", ""), "RPI raw").size(), 0);
}

// ---- codes, errors, defaults ---------------------------------------------------------------

void expect_error(const std::function<void()> &f, const char *subject, const char *part)
{
    try {
        f();
    } catch (const Error &e) {
        if (e.subject() != subject || std::string(e.what()).find(part) == std::string::npos) {
            std::printf("  got '%s: %s', want subject '%s' and '%s'\n", e.subject().c_str(), e.what(), subject, part);
            fail();
        }
        return;
    }
    std::printf("  no error, want '%s'\n", part);
    fail();
}

void test_codes(void **)
{
    const PatientAxes ras = axes_of_code("ras", "--orient");
    assert_true(ras[0][0] == -1 && ras[1][1] == -1 && ras[2][2] == 1);
    for (const char *c : {"RAS", "LPS", "LPI", "RPI", "SAL", "IRP", "ASR", "PIL"}) {
        bool oblique = true;
        assert_string_equal(code_of_axes(axes_of_code(c, "--orient"), oblique).c_str(), c);
        assert_false(oblique);
    }
    for (const char *bad : {"", "RA", "RASX", "RAR", "RLS", "XYZ", "R A"})
        expect_error([&] { axes_of_code(bad, "--orient"); }, "--orient", "one each of R/L, A/P and S/I");
    expect_error([] { axes_of_code("SPS", "--orient"); }, "--orient", "names the I/S direction twice");
}

void test_degenerate_axes(void **)
{
    using D = std::array<std::array<double, 3>, 3>;
    expect_error([] { checked_axes(D{{{1, 0, 0}, {0, 0, 0}, {0, 0, 1}}}, "f.nrrd", "space directions"); }, "f.nrrd",
                 "space directions: the direction of axis 1 is the zero vector");
    expect_error([] { checked_axes(D{{{1, 0, 0}, {0, 1, 0}, {NAN, 0, 1}}}, "f.nrrd", "space directions"); }, "f.nrrd",
                 "axis 2 is not a finite vector");
    expect_error([] { checked_axes(D{{{1, 0, 0}, {2, 0, 0}, {0, 0, 1}}}, "f.nii", "sform"); }, "f.nii",
                 "sform: the three axis directions are (nearly) parallel");
    expect_error([] { checked_axes(D{{{1, 0, 0}, {0, 1, 0}, {1, 1, 0}}}, "f.dcm", "Image Orientation"); }, "f.dcm",
                 "in one plane");
    const PatientAxes unit = checked_axes(D{{{0, 3, 0}, {0, 0, -0.5}, {2, 0, 0}}}, "f", "x");
    bool oblique = true;
    assert_string_equal(code_of_axes(unit, oblique).c_str(), "PIL");
    assert_false(oblique);

    // Through the readers: a NRRD with parallel space directions, a NIfTI with a zero sform column,
    // a DICOM series whose row and column directions are the same.
    TempDir dir("orient_bad");
    Grid g = make_grid(axes_of_code("LPS", "test"));
    Grid flat = g;
    for (size_t r = 0; r < 3; ++r)
        flat.axes[r][1] = g.axes[r][0];
    write_nrrd_file(dir.file("parallel.nrrd"), flat, nrrdSpaceLeftPosteriorSuperior);
    expect_error([&] { read_nrrd(dir.file("parallel.nrrd")); }, dir.file("parallel.nrrd").c_str(),
                 "space directions: the three axis directions are (nearly) parallel");
    Grid zero = g;
    for (size_t r = 0; r < 3; ++r)
        zero.axes[r][2] = 0.0;
    write_nifti_file(dir.file("zero.nii"), zero);
    expect_error([&] { read_nifti(dir.file("zero.nii")); }, dir.file("zero.nii").c_str(),
                 "sform: the direction of axis 2 is the zero vector");
    flat.n[2] = 2; // two slices are enough
    const std::vector<std::string> files = write_dicom_series(dir, "same", flat);
    expect_error([&] { read_dicom_series(files, "same"); }, files.front().c_str(),
                 "Image Orientation (Patient): the row and column directions are zero or parallel");
}

void test_raw_default_keeps_every_view(void **)
{
    // With the raw default every named view is exactly the index-space view it always was.
    const Orientation raw = resolve_orientation(std::nullopt, "raw", "");
    assert_string_equal(raw.line().c_str(), "RPI (raw default; --orient to set)");
    assert_false(raw.from_file);
    for (const char *view : {"front", "back", "left", "right", "top", "bottom", "oblique", "down", "auto", "0.3,-1,0.2"})
        for (const char *preset : {"cthead", "value"}) {
            const ViewSpec a = parse_view(view, "", preset), b = oriented_view(view, "", preset, raw);
            assert_true(a.dir == b.dir);
            assert_true(a.up == b.up);
            assert_string_equal(a.name.c_str(), b.name.c_str());
            assert_false(b.mirror);
        }
    const Orientation builtin = resolve_orientation(std::nullopt, "built-in", "");
    assert_string_equal(builtin.code.c_str(), "RPI");
    // --orient overrides the file's axes, and says so; an --up is kept in index space.
    const Orientation forced = resolve_orientation(axes_of_code("RAS", "t"), "NRRD", "lps");
    assert_string_equal(forced.line().c_str(), "LPS (--orient; the file's own axes, RAS, are not used)");
    const ViewSpec up = oriented_view("front", "1,0,0", "value", forced);
    assert_true(up.up == (std::array<double, 3>{1, 0, 0}));
    expect_error([&] { oriented_view("front", "0,1,0", "value", forced); }, "--up", "parallel");
    // auto is front when the file gave its axes.
    const Orientation file = resolve_orientation(axes_of_code("RAS", "t"), "NIfTI-1", "");
    assert_string_equal(oriented_view("auto", "", "value", file).name.c_str(), "front");
}

} // namespace

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_codes),
        cmocka_unit_test(test_degenerate_axes),
        cmocka_unit_test(test_raw_default_keeps_every_view),
        cmocka_unit_test(test_nrrd_orientations),
        cmocka_unit_test(test_nifti_orientations),
        cmocka_unit_test(test_dicom_orientations),
        cmocka_unit_test(test_ignoring_the_axes_is_caught),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
