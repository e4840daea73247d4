// render_run.cpp - the slice callbacks (table kernel or shading plan, the double-precision trad shading, trad_fixed) and vsh_render.
#include "render/render_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

#include <glm/glm.hpp>

#include "base/error.hpp"
#include "base/fixed_point.hpp"
#include "base/parse.hpp"
#include "base/vsh_api.hpp"
#include "io/raw_slab_reader.hpp"
#include "render/render_progress.hpp"
#include "shading/reference.hpp"

namespace vsh {
namespace {

glm::dvec3 vec(const std::array<double, 3> &a) { return {a[0], a[1], a[2]}; }

// Integer vector for render.h (components within +-VSH_RENDER_VEC_MAX), same direction.
void to_render_vector(const std::array<double, 3> &v, int32_t out[3])
{
    const double m = std::max({std::fabs(v[0]), std::fabs(v[1]), std::fabs(v[2])});
    for (int a = 0; a < 3; ++a)
        out[a] = m > 0.0 ? static_cast<int32_t>(std::lround(v[static_cast<size_t>(a)] / m * VSH_RENDER_VEC_MAX)) : 0;
}

// The tables of one layout, built once per process.
const std::vector<vsh_q14> &layout_tables(vsh_layout layout)
{
    static std::map<int, std::vector<vsh_q14>> cache;
    auto it = cache.find(layout);
    if (it != cache.end())
        return it->second;
    const size_t bytes = vsh::size_of(vsh_tables_size, "vsh_tables_size", layout);
    std::vector<vsh_q14> t(bytes / sizeof(vsh_q14));
    check(vsh_tables_build(layout, t.data(), bytes), "vsh_tables_build", vsh_layout_name(layout));
    return cache.emplace(layout, std::move(t)).first->second;
}

vsh_layout layout_of(RenderMethod m)
{
    switch (m) {
    case RenderMethod::paper768: return VSH_LAYOUT_PAPER768;
    case RenderMethod::paper128: return VSH_LAYOUT_PAPER128;
    default: return VSH_LAYOUT_QUARTER; // quarter, and the LUT's source tables
    }
}

// The lights a render uses: the scene's, else one white light of intensity 1.
std::vector<vsh_scene_light> lights_of(const RenderSettings &s)
{
    if (!s.lights.empty())
        return s.lights;
    vsh_scene_light l{};
    for (int a = 0; a < 3; ++a) {
        l.dir[a] = s.light.integer[static_cast<size_t>(a)];
        l.colour[a] = VSH_UQ15_ONE;
    }
    l.intensity = VSH_UQ15_ONE;
    return {l};
}

bool depth_cued(const RenderSettings &s)
{
    return (s.effects & VSH_EFFECT_DEPTH_CUE) && (s.depth_front != VSH_UQ15_ONE || s.depth_back != VSH_UQ15_ONE);
}

bool specular_used(const RenderScene &scene, const RenderSettings &s)
{
    return (s.effects & VSH_EFFECT_SPECULAR)
        && std::any_of(scene.materials.begin(), scene.materials.end(), [](const RenderMaterial &m) { return m.ks > 0.0; });
}

// Slice k along `axis` of an x-fastest volume, i fastest then j (render.h's order).
template <class V>
void gather(const std::vector<V> &volume, const std::array<uint32_t, 3> &n, vsh_axis axis, uint32_t k, std::vector<V> &out)
{
    const size_t nx = n[0], ny = n[1], nz = n[2], plane = nx * ny;
    switch (axis) {
    case VSH_AXIS_Z:
        out.assign(volume.begin() + static_cast<std::ptrdiff_t>(k * plane),
                   volume.begin() + static_cast<std::ptrdiff_t>((k + 1) * plane));
        return;
    case VSH_AXIS_Y:
        out.resize(nx * nz);
        for (size_t z = 0; z < nz; ++z)
            std::copy_n(volume.begin() + static_cast<std::ptrdiff_t>(z * plane + k * nx), nx,
                        out.begin() + static_cast<std::ptrdiff_t>(z * nx));
        return;
    case VSH_AXIS_X:
        out.resize(ny * nz);
        for (size_t z = 0; z < nz; ++z)
            for (size_t y = 0; y < ny; ++y)
                out[z * ny + y] = volume[z * plane + y * nx + k];
        return;
    }
}

// The direction the tables see for a vector: its codes' direction (light.h), and its codes.
glm::dvec3 grid_direction(const int32_t v[3], vsh_light *codes, const std::string &what)
{
    vsh_light l{};
    check(vsh_light_from_vector(v[0], v[1], v[2], &l), "vsh_light_from_vector", what);
    if (codes)
        *codes = l;
    return code_direction(l.phi, l.theta);
}

// The traditional shading, in double: plan.h's model with each voxel's exact float normal,
//   c = min(255, round(Ka A col + sum_l I_l c_l (Kd col n.l + Ks 255 (n.h)^shininess))),
// l and h the directions the tables use (the light's codes; h from the codes of L + V as the
// plan forms it), sides applied to n.l and n.h, and alpha by the opacity rule.
struct TradLight {
    glm::dvec3 l, h;
    double weight[3]; // I c_l per channel
};

struct TradContext {
    const RenderScene *scene = nullptr;
    std::array<uint32_t, 3> dims{};
    vsh_sides sides = VSH_ONE_SIDED;
    double ambient = 1.0;
    bool specular = false;
    std::vector<TradLight> lights;
    const std::vector<vsh_float_voxel> *voxels = nullptr;
    std::vector<vsh_float_voxel> slice;
    // trad_fixed
    const std::vector<vsh_trad_voxel> *q15_voxels = nullptr;
    const vsh_trad_shader *q15_shader = nullptr;
    std::vector<vsh_trad_voxel> q15_slice;
};

double sided(double x, vsh_sides sides) { return std::min(1.0, sides == VSH_TWO_SIDED ? std::fabs(x) : std::max(0.0, x)); }

uint32_t trad_shade(const TradContext &c, const vsh_float_voxel &v)
{
    const RenderScene &scene = *c.scene;
    const uint32_t a = scene.alpha(v.material, v.magnitude);
    if (a == 0)
        return 0;
    const RenderMaterial &m = scene.materials[v.material];
    const glm::dvec3 n(v.n[0], v.n[1], v.n[2]);
    const bool zero = n == glm::dvec3(0.0);
    const double col[3] = {double(m.r), double(m.g), double(m.b)};
    double out[3];
    for (int ch = 0; ch < 3; ++ch)
        out[ch] = m.ka * c.ambient * col[ch];
    for (const TradLight &l : c.lights) {
        const double nl = zero ? 0.0 : sided(glm::dot(n, l.l), c.sides);
        double spec = 0.0;
        if (c.specular && m.ks > 0.0 && !zero)
            spec = m.ks * 255.0 * std::pow(sided(glm::dot(n, l.h), c.sides), double(m.shininess));
        for (int ch = 0; ch < 3; ++ch)
            out[ch] += l.weight[ch] * (m.kd * col[ch] * nl + spec);
    }
    uint32_t rgb[3];
    for (int ch = 0; ch < 3; ++ch)
        rgb[ch] = static_cast<uint32_t>(std::lround(std::min(255.0, out[ch])));
    return vsh_rgba_pack(rgb[0], rgb[1], rgb[2], a);
}

vsh_status trad_slice(void *ctx, vsh_axis axis, uint32_t k, uint32_t *rgba)
{
    TradContext &c = *static_cast<TradContext *>(ctx);
    if (c.voxels) {
        gather(*c.voxels, c.dims, axis, k, c.slice);
        for (size_t i = 0; i < c.slice.size(); ++i)
            rgba[i] = c.slice[i].material < c.scene->materials.size() ? trad_shade(c, c.slice[i]) : 0u;
        return VSH_OK;
    }
    gather(*c.q15_voxels, c.dims, axis, k, c.q15_slice);
    const vsh_status st = vsh_shade_trad_fixed(c.q15_shader, c.q15_slice.data(), rgba, c.q15_slice.size());
    if (st == VSH_OK && c.scene->has_ramp())
        for (size_t i = 0; i < c.q15_slice.size(); ++i) {
            const uint32_t a = c.scene->alpha(c.q15_slice[i].material, c.q15_slice[i].magnitude);
            rgba[i] = a == 0 ? 0u : (rgba[i] & 0x00FFFFFFu) | a << 24;
        }
    return st;
}

vsh_status plan_span(const void *plan, const uint32_t *voxels, uint32_t *rgba, size_t n)
{
    return vsh_plan_shade(static_cast<const vsh_plan *>(plan), voxels, rgba, n);
}

// Around any slice callback: the progress bar, and the depth cue (plan.h: linear from the front
// slice to the back one, UQ1.15, applied to R, G and B of each shaded word).
struct Wrapped {
    vsh_render_slice_fn inner = nullptr;
    void *ctx = nullptr;
    ProgressBar *bar = nullptr;
    const vsh_plan *depth_plan = nullptr; // the table method's plan, for vsh_plan_depth_factor
    bool depth = false;
    double depth_front = 1.0, depth_back = 1.0; // the trad method's, in double
    uint32_t k_first = 0, nk = 1, slice_words = 0;
    int32_t k_step = 1;
};

// The depth cue of plan.h on n shaded words of slice k: the plan's factor (table methods) or the
// double one (trad), applied to R, G and B.
void apply_depth(const Wrapped &w, uint32_t k, uint32_t *rgba, size_t n)
{
    const uint32_t index = static_cast<uint32_t>((static_cast<int64_t>(k) - w.k_first) * w.k_step);
    for (size_t i = 0; i < n; ++i) {
        uint32_t c[3] = {vsh_rgba_r(rgba[i]), vsh_rgba_g(rgba[i]), vsh_rgba_b(rgba[i])};
        if (w.depth_plan) {
            const uint32_t f = vsh_plan_depth_factor(w.depth_plan, index, w.nk);
            for (uint32_t &x : c)
                x = (x * f + (1u << 14)) >> 15;
        } else {
            const double t = w.nk > 1 ? double(index) / double(w.nk - 1) : 0.0;
            const double f = w.depth_front + (w.depth_back - w.depth_front) * t;
            for (uint32_t &x : c)
                x = static_cast<uint32_t>(std::lround(x * f));
        }
        rgba[i] = vsh_rgba_pack(c[0], c[1], c[2], vsh_rgba_a(rgba[i]));
    }
}

vsh_status wrapped_slice(void *ctx, vsh_axis axis, uint32_t k, uint32_t *rgba)
{
    Wrapped &w = *static_cast<Wrapped *>(ctx);
    const vsh_status st = w.inner(w.ctx, axis, k, rgba);
    if (st == VSH_OK && w.depth)
        apply_depth(w, k, rgba, w.slice_words);
    if (w.bar)
        w.bar->step();
    return st;
}

// The run-length path's span function (rle.h): the table kernel or the plan of a render_source,
// then the depth cue of slice k, as the slice path applies it.
struct RunSpan {
    const vsh_render_source *source = nullptr;
    const Wrapped *wrapped = nullptr;
};

vsh_status run_span(void *ctx, uint32_t k, const uint32_t *voxels, uint32_t *rgba, size_t n)
{
    const RunSpan &r = *static_cast<const RunSpan *>(ctx);
    const vsh_status st = r.source->span ? r.source->span(r.source->span_ctx, voxels, rgba, n)
                                         : vsh_shade(r.source->shader, voxels, rgba, n);
    if (st == VSH_OK && r.wrapped->depth)
        apply_depth(*r.wrapped, k, rgba, n);
    return st;
}

// The classification as rle.h takes it: alpha by material row and magnitude code, by the scene's
// own opacity rule (the one the shading gives every voxel, so the runs drop exactly the voxels
// shaded with alpha 0).
std::vector<uint8_t> opacity_table(const RenderScene &scene)
{
    const uint32_t rows = static_cast<uint32_t>(scene.materials.size());
    std::vector<uint8_t> t(static_cast<size_t>(rows) * 256u);
    for (uint32_t m = 0; m < rows; ++m)
        for (uint32_t g = 0; g < 256u; ++g)
            t[static_cast<size_t>(m) * 256u + g] = scene.alpha(m, g);
    return t;
}

// ---- streaming slabs (--slab) ---------------------------------------------------------------

// Normalizes slabs of a raw file: slices z0 .. z1-1 from a window holding them and their halo.
class SlabNormalizer {
public:
    SlabNormalizer(const SlabInput &in, const vsh_normalize_params &params, vsh_gradient_filter filter)
        : in_(in), params_(params), filter_(filter), reader_(in.path, in.dims, in.type, in.order)
    {
    }
    uint32_t nz() const { return in_.dims[2]; }
    size_t plane() const { return static_cast<size_t>(in_.dims[0]) * in_.dims[1]; }

    // The normalized words of slices z0 .. z1-1 into words (resized), bit-identical to vsh_normalize.
    void normalize(uint32_t z0, uint32_t z1, std::vector<uint32_t> &words)
    {
        const uint32_t w0 = z0 > 0 ? z0 - 1 : 0, w1 = std::min(nz(), z1 + 1);
        reader_.read(w0, w1, raw_);
        vsh_volume v{};
        v.data = raw_.data();
        v.type = in_.type;
        v.nx = in_.dims[0];
        v.ny = in_.dims[1];
        v.nz = w1 - w0;
        words.resize(plane() * (z1 - z0));
        check(vsh_normalize_slab_filtered(&v, &params_, filter_, z0 - w0, z1 - w0, words.data(), words.size()),
              "vsh_normalize_slab", in_.path);
    }

private:
    const SlabInput &in_;
    vsh_normalize_params params_;
    vsh_gradient_filter filter_;
    RawSlabReader reader_;
    std::vector<uint8_t> raw_;
};

// The slice callback of a streamed render.  z axis: the slab holding slice k is normalized when
// the renderer first asks for one of its slices (slices come in order, so each slab once); x, y:
// the words were written slice by slice to a scratch file, and slice k is read from it.
class SlabStream {
public:
    SlabStream(const SlabInput &in, const vsh_normalize_params &params, vsh_gradient_filter filter,
               const vsh_render_view &view, const vsh_render_source &shading, bool progress)
        : in_(in), norm_(in, params, filter), view_(view), shading_(shading)
    {
        if (view.axis != VSH_AXIS_Z)
            write_scratch(progress);
    }
    ~SlabStream()
    {
        if (fd_ >= 0)
            ::close(fd_);
    }
    SlabStream(const SlabStream &) = delete;
    SlabStream &operator=(const SlabStream &) = delete;

    static vsh_status slice(void *ctx, vsh_axis axis, uint32_t k, uint32_t *rgba)
    {
        return static_cast<SlabStream *>(ctx)->shade(axis, k, rgba);
    }
    uint32_t slabs_normalized() const { return slabs_; }
    std::string error; // set when a callback failed (an Error cannot cross the C renderer)

private:
    vsh_status shade(vsh_axis axis, uint32_t k, uint32_t *rgba)
    {
        try {
            vsh_render_source src = shading_;
            if (axis == VSH_AXIS_Z) {
                if (!(k >= z0_ && k < z1_)) {
                    z0_ = k / in_.slab * in_.slab;
                    z1_ = std::min(norm_.nz(), z0_ + in_.slab);
                    norm_.normalize(z0_, z1_, words_);
                    ++slabs_;
                }
                src.voxels = words_.data();
                src.nx = in_.dims[0];
                src.ny = in_.dims[1];
                src.nz = z1_ - z0_;
                return vsh_render_shade_voxels(&src, VSH_AXIS_Z, k - z0_, rgba);
            }
            const size_t n = static_cast<size_t>(view_.ni) * view_.nj;
            words_.resize(n);
            read_at(static_cast<uint64_t>(k) * n, words_.data(), n);
            src.voxels = words_.data();
            src.nx = view_.ni;
            src.ny = view_.nj;
            src.nz = 1;
            return vsh_render_shade_voxels(&src, VSH_AXIS_Z, 0, rgba);
        } catch (const Error &e) {
            error = e.subject() + ": " + e.what();
        } catch (const std::exception &e) {
            error = in_.path + ": " + e.what();
        }
        return VSH_ERR_RANGE;
    }

    // Normalizes slab by slab and scatters each slab into slice order for the view's axis:
    // slice k of axis x holds (y, z) with y fastest, of axis y (x, z) with x fastest; a slab
    // z0 .. z1-1 is one contiguous run of (z1 - z0) * ni words in every slice.
    void write_scratch(bool progress)
    {
        const std::string name = in_.temp_folder + "/.vsh-slab-" + std::to_string(static_cast<long>(::getpid())) + ".words";
        fd_ = ::open(name.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
        if (fd_ < 0)
            throw Error(name, std::string("cannot create the scratch file for --slab: ") + std::strerror(errno));
        ::unlink(name.c_str()); // anonymous from here on: nothing is left behind, whatever ends the process
        const uint32_t nx = in_.dims[0], ny = in_.dims[1], nz = in_.dims[2];
        const size_t plane = norm_.plane();
        std::unique_ptr<ProgressBar> bar;
        if (progress)
            bar = std::make_unique<ProgressBar>("normalize " + in_.name + " in slabs of " + std::to_string(in_.slab),
                                                (nz + in_.slab - 1) / in_.slab);
        std::vector<uint32_t> run;
        for (uint32_t z0 = 0; z0 < nz; z0 += in_.slab) {
            const uint32_t z1 = std::min(nz, z0 + in_.slab), dz = z1 - z0;
            norm_.normalize(z0, z1, words_);
            ++slabs_;
            if (view_.axis == VSH_AXIS_X) {
                run.resize(static_cast<size_t>(dz) * ny);
                for (uint32_t x = 0; x < nx; ++x) {
                    for (uint32_t z = 0; z < dz; ++z)
                        for (uint32_t y = 0; y < ny; ++y)
                            run[static_cast<size_t>(z) * ny + y] = words_[z * plane + static_cast<size_t>(y) * nx + x];
                    write_at((static_cast<uint64_t>(x) * nz + z0) * ny, run.data(), run.size(), name);
                }
            } else {
                run.resize(static_cast<size_t>(dz) * nx);
                for (uint32_t y = 0; y < ny; ++y) {
                    for (uint32_t z = 0; z < dz; ++z)
                        std::copy_n(words_.begin() + static_cast<std::ptrdiff_t>(z * plane + static_cast<size_t>(y) * nx), nx,
                                    run.begin() + static_cast<std::ptrdiff_t>(static_cast<size_t>(z) * nx));
                    write_at((static_cast<uint64_t>(y) * nz + z0) * nx, run.data(), run.size(), name);
                }
            }
            if (bar)
                bar->step();
        }
        if (bar)
            bar->done();
        scratch_ = name;
    }

    void write_at(uint64_t word, const uint32_t *w, size_t n, const std::string &name)
    {
        const char *p = reinterpret_cast<const char *>(w);
        size_t done = 0, bytes = n * 4;
        while (done < bytes) {
            const ssize_t r = ::pwrite(fd_, p + done, bytes - done, static_cast<off_t>(word * 4 + done));
            if (r < 0 && errno == EINTR)
                continue;
            if (r <= 0)
                throw Error(name, std::string("scratch file write failed: ") + std::strerror(errno));
            done += static_cast<size_t>(r);
        }
    }

    void read_at(uint64_t word, uint32_t *w, size_t n)
    {
        char *p = reinterpret_cast<char *>(w);
        size_t done = 0, bytes = n * 4;
        while (done < bytes) {
            const ssize_t r = ::pread(fd_, p + done, bytes - done, static_cast<off_t>(word * 4 + done));
            if (r < 0 && errno == EINTR)
                continue;
            if (r <= 0)
                throw Error(scratch_, std::string("scratch file read failed: ")
                                          + (r < 0 ? std::strerror(errno) : "short read"));
            done += static_cast<size_t>(r);
        }
    }

    const SlabInput &in_;
    SlabNormalizer norm_;
    vsh_render_view view_;
    vsh_render_source shading_;
    std::vector<uint32_t> words_;
    uint32_t z0_ = 0, z1_ = 0, slabs_ = 0;
    int fd_ = -1;
    std::string scratch_;
};

// Reverses every row of the image (ViewSpec::mirror).
void mirror_left_right(RgbImage &image)
{
    for (uint32_t y = 0; y < image.height; ++y)
        for (uint32_t x = 0; x < image.width / 2; ++x)
            std::swap_ranges(image.at(x, y), image.at(x, y) + 3, image.at(image.width - 1 - x, y));
}

} // namespace

bool plain_lighting(const RenderScene &scene, const RenderSettings &s)
{
    const std::vector<vsh_scene_light> lights = lights_of(s);
    const bool white = lights.size() == 1 && lights[0].intensity == VSH_UQ15_ONE && lights[0].colour[0] == VSH_UQ15_ONE
                    && lights[0].colour[1] == VSH_UQ15_ONE && lights[0].colour[2] == VSH_UQ15_ONE;
    return white && (s.effects & VSH_EFFECT_DIFFUSE) && s.ambient == VSH_UQ15_ONE && !specular_used(scene, s)
        && !depth_cued(s);
}

RenderMethod parse_method(const std::string &t, const std::string &option)
{
    if (t == "trad" || t == "trad_float") return RenderMethod::trad;
    if (t == "trad_fixed") return RenderMethod::trad_fixed;
    if (t == "table" || t == "quarter") return RenderMethod::quarter;
    if (t == "paper768") return RenderMethod::paper768;
    if (t == "paper128") return RenderMethod::paper128;
    if (t == "lut") return RenderMethod::lut;
    throw Error(option, "unknown method '" + t + "' (known: trad, trad_fixed, table, paper768, paper128, quarter, lut)");
}

const char *method_name(RenderMethod m)
{
    switch (m) {
    case RenderMethod::trad: return "trad";
    case RenderMethod::trad_fixed: return "trad_fixed";
    case RenderMethod::paper768: return "paper768";
    case RenderMethod::paper128: return "paper128";
    case RenderMethod::quarter: return "quarter";
    case RenderMethod::lut: return "lut";
    }
    return "?";
}

bool is_trad_method(RenderMethod m) { return m == RenderMethod::trad || m == RenderMethod::trad_fixed; }

ViewSpec parse_view(const std::string &view, const std::string &up, const std::string &preset)
{
    ViewSpec v;
    v.name = view;
    const std::array<double, 3> head_up{0, 0, -1}; // the CT head's slice 0 is the top of the skull
    if (view == "auto")
        return parse_view(preset == "ct" || preset == "cthead" || preset == "ct-hu" ? "front" : "down", up, preset);
    if (view == "front") v.dir = {0, 1, 0}, v.up = head_up;
    else if (view == "back") v.dir = {0, -1, 0}, v.up = head_up;
    else if (view == "left") v.dir = {1, 0, 0}, v.up = head_up;
    else if (view == "right") v.dir = {-1, 0, 0}, v.up = head_up;
    else if (view == "top") v.dir = {0, 0, 1}, v.up = {0, -1, 0};
    else if (view == "bottom") v.dir = {0, 0, -1}, v.up = {0, -1, 0};
    else if (view == "oblique") v.dir = {0.55, 1, 0.4}, v.up = head_up;
    else if (view == "down") v.dir = {-0.25, -0.35, -1}, v.up = {0, 1, 0};
    else {
        if (view.find(',') == std::string::npos)
            throw Error("--view", "unknown view '" + view
                                      + "' (known: front, back, left, right, top, bottom, oblique, down, auto, or X,Y,Z)");
        v.dir = parse_vector(view, "--view"); // largest component +-1: its length cannot overflow
        const glm::dvec3 unit = glm::normalize(vec(v.dir));
        v.dir = {unit.x, unit.y, unit.z}; // views are printed as unit vectors
        v.up = std::fabs(v.dir[2]) > 0.9 * glm::length(vec(v.dir)) ? std::array<double, 3>{0, 1, 0} : head_up;
    }
    if (!up.empty())
        v.up = parse_vector(up, "--up");
    const glm::dvec3 d = glm::normalize(vec(v.dir)), u = vec(v.up);
    if (glm::length(glm::cross(d, u)) < 1e-3 * glm::length(u)) {
        if (up.empty()) // the view's own up is never parallel to it; kept so the line names the cause
            throw Error("--view", "'" + view + "' has no up vector of its own that is not parallel to it; give --up");
        throw Error("--up", "is parallel to the view direction; give another up vector");
    }
    return v;
}

LightSetup resolve_light(const std::string &text, const ViewSpec &view)
{
    if (text != "auto")
        return make_light(parse_vector(text, "--light"), "--light");
    const glm::dvec3 d = glm::normalize(vec(view.dir));
    const glm::dvec3 right = glm::normalize(glm::cross(d, vec(view.up)));
    const glm::dvec3 up = glm::cross(right, d);
    const glm::dvec3 l = glm::normalize(-d + 0.55 * up - 0.45 * right);
    return make_light({l.x, l.y, l.z}, "--light");
}

std::array<uint32_t, 2> parse_size(const std::string &text, const std::string &option)
{
    auto number = [&](const std::string &s) {
        if (s.empty() || s.size() > 5 || s.find_first_not_of("0123456789") != std::string::npos)
            throw Error(option, "expected N or WxH like 512 or 640x480, got '" + text + "'");
        const unsigned long v = std::stoul(s);
        if (v < 1 || v > VSH_RENDER_DIM_MAX)
            throw Error(option, "each side must be 1 .. " + std::to_string(VSH_RENDER_DIM_MAX) + ", got '" + text + "'");
        return static_cast<uint32_t>(v);
    };
    const size_t x = text.find('x');
    if (x == std::string::npos) {
        const uint32_t n = number(text);
        return {n, n};
    }
    return {number(text.substr(0, x)), number(text.substr(x + 1))};
}

RenderInput::RenderInput(Volume volume, RenderScene scene)
    : name_(volume.name), dims_{volume.nx, volume.ny, volume.nz}, scene_(std::move(scene)), volume_(std::move(volume))
{
}

RenderInput::RenderInput(SlabInput slab, RenderScene scene)
    : name_(slab.name), dims_(slab.dims), scene_(std::move(scene)), slab_(std::move(slab))
{
    if (slab_->slab < 1 || slab_->slab > dims_[2])
        throw Error("--slab", "must be 1 .. " + std::to_string(dims_[2]) + " (the volume's slices), got "
                                  + std::to_string(slab_->slab));
}

RenderInput::RenderInput(NormalizedVolume words, RenderScene scene)
    : name_(words.name), dims_{words.nx, words.ny, words.nz}, scene_(std::move(scene)), packed_(std::move(words.words))
{
}

const Volume &RenderInput::volume() const
{
    if (slab_)
        throw Error(name_, "streamed with --slab: neither the samples nor the normalized words are held whole; "
                           "the traditional methods (and --write-vshn) need them - use a table method, or no --slab");
    if (!volume_)
        throw Error(name_, "only the normalized voxels are known (a .vshn file): the traditional methods need the "
                           "scalar volume; use a table method");
    return *volume_;
}

const std::vector<uint32_t> &RenderInput::packed()
{
    if (packed_.empty()) {
        const Volume &v = volume();
        const vsh_volume view = v.view();
        const vsh_normalize_params p = scene_.params();
        packed_.resize(v.voxels());
        const auto start = std::chrono::steady_clock::now();
        check(vsh_normalize_filtered(&view, &p, scene_.gradient_filter, packed_.data(), packed_.size()), "vsh_normalize",
              name_);
        normalize_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    return packed_;
}

const vsh_rle_volume &RenderInput::runs(const std::vector<uint8_t> &opacity, uint32_t rows, double &seconds)
{
    seconds = 0.0;
    if (rle_.flags != 0 && opacity == rle_opacity_)
        return rle_;
    const std::vector<uint32_t> &words = packed();
    const auto start = std::chrono::steady_clock::now();
    size_t bytes = 0;
    check(vsh_rle_measure(words.data(), words.size(), dims_[0], dims_[1], dims_[2], opacity.data(), rows, VSH_RLE_ALL,
                          &bytes), "vsh_rle_measure", name_);
    rle_memory_.assign(bytes / 4 + 1, 0u);
    check(vsh_rle_build(&rle_, words.data(), words.size(), dims_[0], dims_[1], dims_[2], opacity.data(), rows,
                        VSH_RLE_ALL, rle_memory_.data(), rle_memory_.size() * 4), "vsh_rle_build", name_);
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    rle_opacity_ = opacity;
    return rle_;
}

const std::vector<vsh_float_voxel> &RenderInput::float_voxels()
{
    if (float_.empty()) {
        const Volume &v = volume();
        const vsh_volume view = v.view();
        const vsh_normalize_params p = scene_.params();
        float_.resize(v.voxels());
        check(vsh_trad_voxels_float(&view, &p, float_.data(), float_.size()), "vsh_trad_voxels_float", name_);
    }
    return float_;
}

const std::vector<vsh_trad_voxel> &RenderInput::q15_voxels()
{
    if (q15_.empty()) {
        const Volume &v = volume();
        const vsh_volume view = v.view();
        const vsh_normalize_params p = scene_.params();
        q15_.resize(v.voxels());
        check(vsh_trad_voxels_q15(&view, &p, q15_.data(), q15_.size()), "vsh_trad_voxels_q15", name_);
    }
    return q15_;
}

RenderResult render_volume(RenderInput &input, const RenderSettings &s)
{
    // Without the opacity effect a material's alpha is its own at every magnitude (plan.h).
    RenderScene scene = input.scene();
    if (!(s.effects & VSH_EFFECT_OPACITY)) {
        for (RenderMaterial &m : scene.materials)
            m.mag_lo = m.mag_hi = 0;
        scene.gradient_table.clear();
    }
    const std::string label = input.name() + " " + method_name(s.method);
    const auto dims = input.dims();
    if (s.lights.size() > VSH_PLAN_MAX_LIGHTS)
        throw Error(label, "at most " + std::to_string(VSH_PLAN_MAX_LIGHTS) + " lights");

    vsh_render_params params{};
    params.nx = dims[0];
    params.ny = dims[1];
    params.nz = dims[2];
    for (int a = 0; a < 3; ++a)
        params.spacing[a] = scene.spacing[static_cast<size_t>(a)];
    to_render_vector(s.view.dir, params.dir);
    to_render_vector(s.view.up, params.up);
    params.width = s.width;
    params.height = s.height;
    params.ert_threshold = s.ert_threshold;
    for (int a = 0; a < 3; ++a)
        if (dims[static_cast<size_t>(a)] > VSH_RENDER_DIM_MAX) // readers refuse it first where vsh render sets max_axis
            throw Error(input.name(), "axis " + std::string(1, "xyz"[a]) + " is "
                                          + std::to_string(dims[static_cast<size_t>(a)])
                                          + " voxels long, over the renderer's limit of "
                                          + std::to_string(VSH_RENDER_DIM_MAX) + " per axis");
    RenderResult result;
    check(vsh_render_view_init(&result.view, &params), "vsh_render_view_init", label);
    size_t ws_bytes = 0, image_bytes = 0;
    check(vsh_render_workspace_size(&result.view, &ws_bytes), "vsh_render_workspace_size", label);
    check(vsh_render_image_size(&result.view, &image_bytes), "vsh_render_image_size", label);
    std::vector<uint32_t> workspace(ws_bytes / 4 + 1);
    result.image = RgbImage(s.width, s.height);

    const std::vector<vsh_material> mats = scene.library_materials();
    const uint32_t nm = static_cast<uint32_t>(mats.size());
    const std::vector<vsh_scene_light> lights = lights_of(s);
    const bool plain = plain_lighting(scene, s);
    const bool depth = depth_cued(s);

    // Everything a callback reads lives here until vsh_render returns.
    vsh_render_slice_fn fn = nullptr;
    void *ctx = nullptr;
    TradContext trad;
    std::vector<vsh_trad_material> q15_mats;
    vsh_trad_shader q15_shader{};
    std::vector<uint32_t> material_table;
    std::vector<vsh_q14> lut;
    vsh_shader shader{};
    std::vector<vsh_scene_material> plan_mats;
    std::vector<uint32_t> plan_ws;
    vsh_plan plan{};
    bool have_plan = false;
    vsh_render_source source{};
    std::unique_ptr<SlabStream> stream;

    if (s.method == RenderMethod::trad) {
        trad.scene = &scene;
        trad.dims = dims;
        trad.sides = s.sides;
        trad.ambient = s.ambient / double(VSH_UQ15_ONE);
        trad.specular = specular_used(scene, s);
        trad.voxels = &input.float_voxels();
        int16_t vq[3] = {0, 0, 0};
        if (trad.specular) { // V = -view, snapped as the plan snaps it
            const int32_t to_eye[3] = {-params.dir[0], -params.dir[1], -params.dir[2]};
            vsh_light v{};
            grid_direction(to_eye, &v, label);
            check(vsh_light_vector_q14(&v, vq), "vsh_light_vector_q14", label);
        }
        if (s.effects & VSH_EFFECT_DIFFUSE || trad.specular)
            for (const vsh_scene_light &l : lights) {
                if (l.intensity == 0)
                    continue;
                TradLight t{};
                vsh_light codes{};
                t.l = grid_direction(l.dir, &codes, label);
                if (!(s.effects & VSH_EFFECT_DIFFUSE))
                    t.l = glm::dvec3(0.0); // n.l = 0: no diffuse term
                if (trad.specular) {
                    int16_t lq[3];
                    check(vsh_light_vector_q14(&codes, lq), "vsh_light_vector_q14", label);
                    const int32_t h[3] = {lq[0] + vq[0], lq[1] + vq[1], lq[2] + vq[2]};
                    t.h = grid_direction(h, nullptr, label);
                }
                for (int ch = 0; ch < 3; ++ch)
                    t.weight[ch] = (l.intensity / double(VSH_UQ15_ONE)) * (l.colour[ch] / double(VSH_UQ15_ONE));
                trad.lights.push_back(t);
            }
        result.shading = "trad: exact float normals, lighting in double";
        fn = trad_slice;
        ctx = &trad;
    } else if (s.method == RenderMethod::trad_fixed) {
        if (!plain)
            throw Error("--method", "trad_fixed shades one white light of intensity 1 without specular or depth cue; "
                                    "this scene has more: use trad");
        trad.scene = &scene;
        trad.dims = dims;
        trad.q15_voxels = &input.q15_voxels();
        const size_t bytes = vsh::size_of(vsh_trad_materials_size, "vsh_trad_materials_size", nm);
        q15_mats.resize(bytes / sizeof(vsh_trad_material) + 1);
        check(vsh_trad_materials_build(mats.data(), nm, q15_mats.data(), bytes), "vsh_trad_materials_build", label);
        check(vsh_trad_shader_init(&q15_shader, &s.light.light, s.sides, q15_mats.data(), bytes, nm),
              "vsh_trad_shader_init", label);
        trad.q15_shader = &q15_shader;
        result.shading = "trad_fixed: Q15 normals, 6 multiplications";
        fn = trad_slice;
        ctx = &trad;
    } else {
        const vsh_layout layout = layout_of(s.method);
        const std::vector<vsh_q14> &tables = layout_tables(layout);
        source.voxels = input.streamed() ? nullptr : input.packed().data();
        source.nx = dims[0];
        source.ny = dims[1];
        source.nz = dims[2];
        if (plain && !scene.has_ramp()) {
            const size_t bytes = vsh::size_of(vsh_material_table_size, "vsh_material_table_size", nm);
            material_table.resize(bytes / 4 + 1);
            check(vsh_material_table_build(mats.data(), nm, material_table.data(), bytes), "vsh_material_table_build", label);
            vsh_shader_config c{};
            c.kernel = s.method == RenderMethod::lut ? VSH_KERNEL_LUT
                     : s.method == RenderMethod::paper768 ? VSH_KERNEL_PAPER768
                     : s.method == RenderMethod::paper128 ? VSH_KERNEL_PAPER128 : VSH_KERNEL_QUARTER;
            c.layout = layout;
            c.tables = tables.data();
            c.table_bytes = tables.size() * sizeof(vsh_q14);
            if (s.method == RenderMethod::lut) {
                lut.resize(VSH_LUT_ENTRIES);
                c.lut = lut.data();
                c.lut_bytes = VSH_LUT_BYTES;
            }
            c.materials = material_table.data();
            c.material_bytes = bytes;
            c.n_materials = nm;
            c.sides = s.sides;
            check(vsh_shader_init(&shader, &c), "vsh_shader_init", label);
            vsh_light light = s.light.light;
            if (!s.lights.empty())
                grid_direction(s.lights[0].dir, &light, label);
            check(vsh_shader_set_light(&shader, light), "vsh_shader_set_light", label);
            source.shader = &shader;
            result.shading = std::string(method_name(s.method)) + " table kernel (shade.h)";
        } else {
            if (s.method == RenderMethod::lut)
                throw Error("--method", "lut shades one white light without an opacity ramp, specular or depth cue, and "
                                        "this scene (" + scene.preset + ") has more; use paper768, paper128 or quarter");
            for (const RenderMaterial &m : scene.materials) {
                vsh_scene_material x{};
                x.ka = to_uq15(m.ka);
                x.kd = to_uq15(m.kd);
                x.ks = to_uq15(m.ks);
                x.shininess = std::max<uint8_t>(1, m.shininess);
                x.r = m.r;
                x.g = m.g;
                x.b = m.b;
                x.a = m.a;
                x.mag_lo = m.mag_lo;
                x.mag_hi = m.mag_hi;
                if (!scene.gradient_table.empty()) // a ramp that turns the opacity effect on; its table replaced below
                    x.mag_lo = 0, x.mag_hi = 1;
                plan_mats.push_back(x);
            }
            vsh_scene sc{};
            sc.layout = layout;
            sc.tables = tables.data();
            sc.table_bytes = tables.size() * sizeof(vsh_q14);
            sc.lights = lights.data();
            sc.n_lights = static_cast<uint32_t>(lights.size());
            sc.materials = plan_mats.data();
            sc.n_materials = nm;
            sc.view[0] = params.dir[0];
            sc.view[1] = params.dir[1];
            sc.view[2] = params.dir[2];
            sc.ambient = s.ambient;
            sc.sides = s.sides;
            sc.effects = s.effects;
            sc.depth_front = s.depth_front;
            sc.depth_back = s.depth_back;
            size_t bytes = 0;
            const vsh_status st = vsh_plan_workspace_size(&sc, &bytes);
            if (st != VSH_OK)
                throw Error(label, std::string("the shading plan rejects this scene (vsh_plan_workspace_size: ")
                                       + vsh_status_name(st) + ")");
            plan_ws.resize(bytes / 4 + 1);
            check(vsh_plan_build(&plan, &sc, plan_ws.data(), bytes), "vsh_plan_build", label);
            if (!scene.gradient_table.empty())
                check(vsh_plan_set_opacity(&plan, scene.gradient_table.data(), scene.gradient_table.size()),
                      "vsh_plan_set_opacity", label);
            have_plan = true;
            source.span = plan_span;
            source.span_ctx = &plan;
            result.shading = std::string(method_name(s.method)) + " tables through a shading plan (plan.h, "
                           + std::to_string(lights.size()) + " light" + (lights.size() == 1 ? "" : "s")
                           + (specular_used(scene, s) ? ", specular" : "") + (scene.has_ramp() ? ", opacity ramp" : "")
                           + (depth ? ", depth cue" : "") + ")";
        }
        fn = vsh_render_shade_voxels;
        ctx = &source;
        if (input.streamed()) {
            stream = std::make_unique<SlabStream>(input.slab(), scene.params(), scene.gradient_filter, result.view, source,
                                                  s.progress);
            fn = SlabStream::slice;
            ctx = stream.get();
            result.shading += ", streamed in slabs of " + std::to_string(input.slab().slab) + " slices"
                            + (result.view.axis == VSH_AXIS_Z ? "" : " through a slice-ordered scratch file");
        }
    }

    const bool use_runs = s.runs && !is_trad_method(s.method) && !input.streamed();
    std::unique_ptr<ProgressBar> bar;
    if (s.progress && !use_runs) // a run-length frame takes milliseconds
        bar = std::make_unique<ProgressBar>("render " + label, result.view.nk);
    Wrapped w;
    w.inner = fn;
    w.ctx = ctx;
    w.bar = bar.get();
    w.depth = depth;
    w.depth_plan = have_plan ? &plan : nullptr;
    w.depth_front = s.depth_front / double(VSH_UQ15_ONE);
    w.depth_back = s.depth_back / double(VSH_UQ15_ONE);
    w.k_first = result.view.k_first;
    w.k_step = result.view.k_step;
    w.nk = result.view.nk;
    w.slice_words = result.view.ni * result.view.nj;
    if (depth && !is_trad_method(s.method) && !have_plan)
        throw Error(label, "internal: a depth cue without a plan");
    if (use_runs) {
        const std::vector<uint8_t> opacity = opacity_table(scene);
        const vsh_rle_volume &rle = input.runs(opacity, nm, result.rle_build_seconds);
        size_t rle_ws = 0;
        check(vsh_render_rle_workspace_size(&result.view, &rle_ws), "vsh_render_rle_workspace_size", label);
        workspace.assign(rle_ws / 4 + 1, 0u);
        RunSpan span;
        span.source = &source;
        span.wrapped = &w;
        const auto start = std::chrono::steady_clock::now();
        check(vsh_render_rle(&result.view, &rle, run_span, &span, workspace.data(), rle_ws, result.image.rgb.data(),
                             image_bytes, &result.rle_stats),
              "vsh_render_rle", label);
        result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        result.runs = true;
        result.rle_bytes = rle.bytes;
        result.rle_kept = rle.kept;
        result.stats.slices = result.rle_stats.slices;
        result.stats.samples = result.rle_stats.samples;
        result.shading += ", run-length volume (rle.h)";
    } else {
        const auto start = std::chrono::steady_clock::now();
        const vsh_status rendered = vsh_render(&result.view, wrapped_slice, &w, workspace.data(), ws_bytes,
                                               result.image.rgb.data(), image_bytes, &result.stats);
        if (rendered != VSH_OK && stream && !stream->error.empty())
            throw Error(label, stream->error);
        check(rendered, "vsh_render", label);
        result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (bar)
            bar->done();
    }
    if (depth)
        result.shading += ", depth cue applied per slice (tool)";
    if (s.view.mirror)
        mirror_left_right(result.image);
    return result;
}

} // namespace vsh
