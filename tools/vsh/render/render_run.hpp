// render_run.hpp - one render of a volume with the library's shear-warp renderer: the traditional or a table shading per slice.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "base/byte_order.hpp"
#include "base/volume.hpp"
#include "image/render_png.hpp"
#include "io/nvol_io.hpp"
#include "scene/render_scene.hpp"
#include "shading/light_setup.hpp"

namespace vsh {

// trad: the traditional method in double precision: the exact float normal of each voxel's
// gradient (vsh_trad_voxels_float) dotted with each light (and half vector), the lighting model
// of plan.h evaluated directly; trad_fixed: the library's Q15 baseline (trad.h; one white light,
// no specular, no depth cue); paper768, paper128, quarter: the table method on that layout (the
// plain kernel of shade.h, or a shading plan when the scene needs more than one white diffuse
// light); lut: the per-light LUT (plain scenes only).
enum class RenderMethod { trad, trad_fixed, paper768, paper128, quarter, lut };

// "trad", "trad_fixed", "table" (= quarter), "paper768", "paper128", "quarter", "lut";
// throws Error(option, ...) for anything else.
RenderMethod parse_method(const std::string &text, const std::string &option);
const char *method_name(RenderMethod method);
bool is_trad_method(RenderMethod method);

// A view: direction from the eye into the volume, and up on the screen (volume index axes).
struct ViewSpec {
    std::array<double, 3> dir{0, 0, -1};
    std::array<double, 3> up{0, 1, 0};
    std::string name;
    // Flip the image left-right: set for left-handed patient axes (anatomical_view.hpp), whose
    // index-space picture is the patient's mirror image.
    bool mirror = false;
};
// "front" (+y, up -z: the CT head's face), "back", "left" (+x), "right", "top" (+z, up -y),
// "bottom", "oblique" (0.55, 1, 0.4; up -z), "auto" (front for the cthead and ct-hu presets, else a slightly
// oblique view down -z with up +y), or "X,Y,Z".  up_text: "" for the view's own up, else "X,Y,Z".
ViewSpec parse_view(const std::string &view_text, const std::string &up_text, const std::string &preset);

// "auto": towards the eye, up and to the left of it (a key light); "X,Y,Z": towards that direction.
LightSetup resolve_light(const std::string &light_text, const ViewSpec &view);

// "512" or "640x480".
std::array<uint32_t, 2> parse_size(const std::string &text, const std::string &option);

struct RenderSettings {
    RenderMethod method = RenderMethod::quarter;
    LightSetup light{};                    // the one white light, when `lights` is empty
    std::vector<vsh_scene_light> lights;   // a scene file's lights (plan.h), up to 8
    vsh_uq15 ambient = VSH_UQ15_ONE;       // ambient intensity
    uint32_t effects = VSH_EFFECTS_ALL;    // VSH_EFFECT_* switches
    vsh_uq15 depth_front = VSH_UQ15_ONE, depth_back = VSH_UQ15_ONE; // depth cue, first and last slice
    vsh_sides sides = VSH_ONE_SIDED;
    ViewSpec view;
    uint32_t width = 512, height = 512;
    uint32_t ert_threshold = VSH_RENDER_ERT_DEFAULT;
    bool progress = true; // a progress bar on stderr
    // The table methods composite the classified run-length volume (rle.h: transparent runs and
    // terminated pixels skipped, the same image bits); false: every voxel of every slice
    // (render.h's slice path).  The traditional methods and --slab always take the slice path.
    bool runs = true;
};

// A raw volume rendered slab by slab (vsh render --slab N), never held whole: slices are read
// `slab` at a time with one slice of halo on each side and normalized (normalize.h,
// "Streaming").  For a z principal axis each slab is shaded as the renderer reaches it; for x and
// y the normalized words are first written slab by slab, in the order the renderer asks for
// them, to an unlinked scratch file in temp_folder, and each slice is read back from it.
struct SlabInput {
    std::string path, name;
    std::array<uint32_t, 3> dims{};
    vsh_scalar type = VSH_SCALAR_U8;
    ByteOrder order = ByteOrder::little;
    uint32_t slab = 8;       // slices normalized at a time, 1 .. nz
    std::string temp_folder; // for the x / y scratch file
};

// A volume ready to render: the scalar samples (if known) or only the normalized words (.vshn),
// with the scene that classifies and colours them.  The per-method voxel data is computed on
// first use and kept.
class RenderInput {
public:
    RenderInput(Volume volume, RenderScene scene);
    RenderInput(NormalizedVolume words, RenderScene scene);
    RenderInput(SlabInput slab, RenderScene scene);

    const std::string &name() const { return name_; }
    std::array<uint32_t, 3> dims() const { return dims_; }
    const RenderScene &scene() const { return scene_; }
    bool has_scalar() const { return volume_.has_value(); }
    bool streamed() const { return slab_.has_value(); } // --slab: neither samples nor words are held
    const SlabInput &slab() const { return *slab_; }
    const Volume &volume() const; // throws when only words are known

    const std::vector<uint32_t> &packed();                 // vsh_normalize (integer encoder)
    double normalize_seconds() const { return normalize_seconds_; } // packed()'s vsh_normalize; 0 before it ran
    // The run-length volume of this classification (opacity: rows x 256 alphas, rle.h), built on
    // first use and again only when the classification changes; seconds: the build's time, 0
    // when the runs were kept.
    const vsh_rle_volume &runs(const std::vector<uint8_t> &opacity, uint32_t rows, double &seconds);
    const std::vector<vsh_float_voxel> &float_voxels();    // vsh_trad_voxels_float
    const std::vector<vsh_trad_voxel> &q15_voxels();       // vsh_trad_voxels_q15

private:
    std::string name_;
    std::array<uint32_t, 3> dims_{};
    RenderScene scene_;
    std::optional<Volume> volume_;
    std::optional<SlabInput> slab_;
    std::vector<uint32_t> packed_;
    double normalize_seconds_ = 0.0;
    std::vector<uint8_t> rle_opacity_;
    std::vector<uint32_t> rle_memory_;
    vsh_rle_volume rle_{};
    std::vector<vsh_float_voxel> float_;
    std::vector<vsh_trad_voxel> q15_;
};

struct RenderResult {
    RgbImage image;
    vsh_render_view view{};
    vsh_render_stats stats{};    // the slice path
    bool runs = false;           // composited from the run-length volume:
    vsh_rle_stats rle_stats{};   //   its counts,
    size_t rle_bytes = 0;        //   its memory,
    uint32_t rle_kept = 0;       //   the voxels the classification keeps,
    double rle_build_seconds = 0; //  and its build time when built for this render (0: kept)
    double seconds = 0.0; // shading and compositing and warp
    std::string shading;  // what shaded the slices, for the report
};

// Renders with settings.method; throws Error on a bad view, a method the scene's lighting does
// not allow (lut and trad_fixed: one white light of intensity 1, ambient 1, no specular, no
// depth cue, and for lut no opacity ramp), or a library failure.
RenderResult render_volume(RenderInput &input, const RenderSettings &settings);

// True when the scene and settings are one white diffuse light as material.h shades it (then a
// plain table kernel renders it; otherwise a shading plan).
bool plain_lighting(const RenderScene &scene, const RenderSettings &settings);

} // namespace vsh
