// frames_volpack.cpp - VolPack set up for the frame benchmark: fields, classifier ramps, lookup shader, view matrix.
//
// Shading side: vpShadeTable lights a normal's "exterior" side with max(0, N.L) and picks the
// side from N.V, V the viewpoint (0, 0, 1) of world space taken into object space by the inverse
// model matrix only.  The model matrix is translate(0, 0, 1), so that viewpoint is (0, 0, 0) in
// object space, N.V = 0 for every normal and every voxel is lit one-sided, max(0, N.L), as in
// volshade (the same trick as volpack_method.cpp).  The view itself is all in VP_VIEW, which
// vpShadeTable never reads: object space is world space for the light.
//
// Geometry: VolPack's full transform is viewport * projection * view * model * prematrix, the
// prematrix taking voxel indices into the unit cube (1 / max dimension, centred) and the viewport
// clip space [-1, 1] into pixels (y up, z negated).  With projection = identity, VP_VIEW is
// solved so that the product is exactly render.h's screen map (frames_view.hpp) for the camera.
#include "frames_volpack.hpp"

#include <volpack.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstring>

#include "base/error.hpp"
#include "progress_line.hpp"

namespace vsh::bench {

struct VolpackFrames::Voxel {
    uint16_t normal;  // vpNormalIndex of the exact unit normal; 0 for a zero gradient
    uint8_t value;    // the 8-bit sample (= volshade's material)
    uint8_t gradient; // volshade's magnitude code
};

namespace {

constexpr int normal_field = 0, value_field = 1, gradient_field = 2;
constexpr int value_param = 0, gradient_param = 1;

vpContext *ctx(void *p) { return static_cast<vpContext *>(p); }

void vp_check(vpResult r, const char *call)
{
    if (r != VP_OK) {
        const char *what = vpGetErrorString(r);
        throw Error(call, std::string("VolPack error ") + std::to_string(r) + ": " + (what ? what : "?"));
    }
}

using Mat4 = std::array<std::array<double, 4>, 4>;

Mat4 identity()
{
    Mat4 m{};
    for (int i = 0; i < 4; ++i)
        m[size_t(i)][size_t(i)] = 1.0;
    return m;
}

Mat4 mul(const Mat4 &a, const Mat4 &b)
{
    Mat4 c{};
    for (size_t i = 0; i < 4; ++i)
        for (size_t j = 0; j < 4; ++j)
            for (size_t k = 0; k < 4; ++k)
                c[i][j] += a[i][k] * b[k][j];
    return c;
}

} // namespace

VolpackFrames::VolpackFrames(const FrameVolume &v) : v_(v)
{
    static_assert(sizeof(Voxel) == 4, "VolPack voxel must be 4 bytes, one word of raw_");
    vpc_ = vpCreateContext();
    if (!vpc_)
        throw Error("vpCreateContext", "returned NULL");
    const Volume &vol = v.volume;
    const size_t n = vol.voxels();
    raw_.resize(n);
    Voxel *vox = reinterpret_cast<Voxel *>(raw_.data());
    for (size_t i = 0; i < n; ++i) {
        const auto &nv = v.normals[i];
        vox[i].value = uint8_t(vsh_voxel_material(v.packed[i]));
        vox[i].gradient = uint8_t(vsh_voxel_magnitude(v.packed[i]));
        vox[i].normal = (nv[0] == 0 && nv[1] == 0 && nv[2] == 0)
                            ? 0
                            : uint16_t(vpNormalIndex(nv[0], nv[1], nv[2]));
    }
    vpContext *c = ctx(vpc_);
    const int stride = int(sizeof(Voxel));
    vp_check(vpSetVolumeSize(c, int(vol.nx), int(vol.ny), int(vol.nz)), "vpSetVolumeSize");
    vp_check(vpSetVoxelSize(c, stride, 3, 1, 2), "vpSetVoxelSize");
    vp_check(vpSetVoxelField(c, normal_field, 2, int(offsetof(Voxel, normal)), VP_NORM_MAX), "vpSetVoxelField");
    vp_check(vpSetVoxelField(c, value_field, 1, int(offsetof(Voxel, value)), 255), "vpSetVoxelField");
    vp_check(vpSetVoxelField(c, gradient_field, 1, int(offsetof(Voxel, gradient)), 255), "vpSetVoxelField");
    vp_check(vpSetRawVoxels(c, raw_.data(), int(n * sizeof(Voxel)), stride, stride * int(vol.nx),
                            stride * int(vol.nx) * int(vol.ny)),
             "vpSetRawVoxels");

    // Classification: the same ramps as volshade's table, as VolPack's two classifier tables.
    value_table_.resize(256);
    grad_table_.resize(256);
    for (uint32_t i = 0; i < 256; ++i) {
        value_table_[i] = float(v.value_alpha(i) / 255.0);
        grad_table_[i] = float(v.grad_ramp(i));
    }
    vp_check(vpSetClassifierTable(c, value_param, value_field, value_table_.data(), int(256 * sizeof(float))),
             "vpSetClassifierTable");
    vp_check(vpSetClassifierTable(c, gradient_param, gradient_field, grad_table_.data(), int(256 * sizeof(float))),
             "vpSetClassifierTable");
    vp_check(vpSetd(c, VP_MIN_VOXEL_OPACITY, frames_min_opacity), "vpSetd");
    progress_line(v.label + ": vpClassifyVolume (three run-length copies)");
    const auto t0 = std::chrono::steady_clock::now();
    vp_check(vpClassifyVolume(c), "vpClassifyVolume");
    classify_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    // Shading: one material, RGB lookup table float[codes][3].
    shade_table_.assign(size_t(VP_NORM_MAX + 1) * 3, 0.0f);
    vp_check(vpSetLookupShader(c, 3, 1, normal_field, shade_table_.data(), int(shade_table_.size() * sizeof(float)), 0,
                               nullptr, 0),
             "vpSetLookupShader");
    // VolPack's coefficients are fractions of 255: Ka colour / 255 and Kd colour / 255 per channel.
    const double r = frame_colour[0] / 255.0, g = frame_colour[1] / 255.0, b = frame_colour[2] / 255.0;
    vp_check(vpSetMaterial(c, VP_MATERIAL0, VP_AMBIENT, VP_BOTH_SIDES, frame_ka * r, frame_ka * g, frame_ka * b),
             "vpSetMaterial");
    vp_check(vpSetMaterial(c, VP_MATERIAL0, VP_DIFFUSE, VP_BOTH_SIDES, frame_kd * r, frame_kd * g, frame_kd * b),
             "vpSetMaterial");
    vp_check(vpSetMaterial(c, VP_MATERIAL0, VP_SPECULAR, VP_BOTH_SIDES, 0.0, 0.0, 0.0), "vpSetMaterial");
    vp_check(vpSetLight(c, VP_LIGHT0, VP_COLOR, 1.0, 1.0, 1.0), "vpSetLight");
    vp_check(vpEnable(c, VP_LIGHT0, 1), "vpEnable");
    vp_check(vpSetd(c, VP_MAX_RAY_OPACITY, frames_max_ray_opacity), "vpSetd");

    vp_check(vpCurrentMatrix(c, VP_PROJECT), "vpCurrentMatrix");
    vp_check(vpIdentityMatrix(c), "vpIdentityMatrix");
    vp_check(vpCurrentMatrix(c, VP_MODEL), "vpCurrentMatrix");
    vp_check(vpIdentityMatrix(c), "vpIdentityMatrix");
    vp_check(vpTranslate(c, 0.0, 0.0, 1.0), "vpTranslate");

    image_.assign(size_t(v.width) * v.height * 3, 0);
    vp_check(vpSetImage(c, image_.data(), int(v.width), int(v.height), int(v.width) * 3, VP_RGB), "vpSetImage");
}

VolpackFrames::~VolpackFrames() { vpDestroyContext(ctx(vpc_)); }

void VolpackFrames::set_camera(const FrameCamera &cam)
{
    const ScreenMap s = screen_map(v_, cam);
    const Volume &vol = v_.volume;
    // Wanted: voxel index -> (image x, image y up, image z).  VolPack's image z grows towards the
    // eye: given +depth it composites the slices in the reverse order and shows the volume's far
    // side (seen on the sphere's pictures, lit from behind), so z = -depth.
    Mat4 want = identity();
    for (size_t r = 0; r < 3; ++r)
        want[r] = s.rows[r];
    for (size_t c = 0; c < 4; ++c)
        want[2][c] = -want[2][c];
    // Inverse viewport: x_clip = (x - W/2) / (W/2), y likewise, z_clip = 1 - 2 z.
    Mat4 inv_viewport = identity();
    inv_viewport[0][0] = 2.0 / v_.width;
    inv_viewport[0][3] = -1.0;
    inv_viewport[1][1] = 2.0 / v_.height;
    inv_viewport[1][3] = -1.0;
    inv_viewport[2][2] = -2.0;
    inv_viewport[2][3] = 1.0;
    // Inverse prematrix: index = object * maxdim + n / 2.
    const double maxdim = std::max({vol.nx, vol.ny, vol.nz});
    Mat4 inv_pre = identity();
    inv_pre[0][0] = inv_pre[1][1] = inv_pre[2][2] = maxdim;
    inv_pre[0][3] = 0.5 * vol.nx;
    inv_pre[1][3] = 0.5 * vol.ny;
    inv_pre[2][3] = 0.5 * vol.nz;
    // Inverse model matrix: translate(0, 0, -1).
    Mat4 inv_model = identity();
    inv_model[2][3] = -1.0;
    const Mat4 view = mul(mul(mul(inv_viewport, want), inv_pre), inv_model);
    vpMatrix4 m;
    for (size_t i = 0; i < 4; ++i)
        for (size_t j = 0; j < 4; ++j)
            m[i][j] = view[i][j];
    vpContext *c = ctx(vpc_);
    vp_check(vpCurrentMatrix(c, VP_VIEW), "vpCurrentMatrix");
    vp_check(vpSetMatrix(c, m), "vpSetMatrix");
    vp_check(vpCurrentMatrix(c, VP_MODEL), "vpCurrentMatrix");
}

void VolpackFrames::set_light(const LightSetup &l)
{
    vp_check(vpSetLight(ctx(vpc_), VP_LIGHT0, VP_DIRECTION, l.grid.x, l.grid.y, l.grid.z), "vpSetLight");
}

void VolpackFrames::shade_table() { vp_check(vpShadeTable(ctx(vpc_)), "vpShadeTable"); }

void VolpackFrames::render() { vp_check(vpRenderClassifiedVolume(ctx(vpc_)), "vpRenderClassifiedVolume"); }

RgbImage VolpackFrames::image() const
{
    RgbImage out(v_.width, v_.height);
    const size_t row = size_t(v_.width) * 3;
    for (uint32_t y = 0; y < v_.height; ++y)
        std::memcpy(out.at(0, y), &image_[size_t(v_.height - 1 - y) * row], row);
    return out;
}

size_t VolpackFrames::classified_bytes() const
{
    size_t total = 0;
    for (int option : {VP_VIEW_X_SIZE, VP_VIEW_Y_SIZE, VP_VIEW_Z_SIZE}) {
        int bytes = 0;
        vp_check(vpGeti(ctx(vpc_), option, &bytes), "vpGeti");
        total += size_t(bytes);
    }
    return total;
}

std::string VolpackFrames::setup_note()
{
    return "VolPack raw voxel {uint16 normal = vpNormalIndex(exact unit normal), uint8 value, uint8 volshade magnitude "
           "code}, 1 shade field, 2 classify fields; vpSetClassifierTable(value -> value ramp), (gradient code -> "
           "gradient ramp); VP_MIN_VOXEL_OPACITY 0.05; vpClassifyVolume once (3 run-length copies); VP_MAX_RAY_OPACITY "
           "0.95; lookup shader, 1 material RGB, Ka 0.15 Kd 0.85 x colour (255, 236, 200), white light; per frame "
           "vpSetLight/VP_VIEW matrix, vpShadeTable, vpRenderClassifiedVolume into a VP_RGB image; model matrix "
           "translate(0,0,1) so every voxel is lit one-sided max(0, N.L)";
}

} // namespace vsh::bench
