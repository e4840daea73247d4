// frames_volshade.hpp - volshade's frame: vsh_rle_build once, then per frame the light or view set-up and vsh_render_rle.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "frames_view.hpp"
#include "frames_volume.hpp"
#include "image/render_png.hpp"
#include "shading/layout_tables.hpp"

namespace vsh::bench {

// How volshade shades what it composites (docs/frames.md):
//   plan   material = value (256 materials, alpha = value ramp, the gradient ramp as the plan's
//          mag_lo / mag_hi): the plan's opacity rule is VolPack's value x gradient product, so
//          the shaded alpha matches; a light move rebuilds the plan (vsh_plan_build, lane tables).
//   table  material = the classified opacity itself (0 .. 255, written into each voxel's material
//          byte once, like VolPack's classified voxel holds its opacity), the paper128 table
//          kernel; a light move is vsh_shader_set_light (index offsets, no table).
enum class FrameShading { plan, table };

// Where one frame's time goes (a diagnostic pass, apart from the timed frames).
struct FrameSplit {
    double composite_ms = 0, warp_ms = 0; // vsh_render_rle_composite, then vsh_render_warp: the two halves of vsh_render_rle
    double span_calls = 0;                // calls of the span function per frame
    double span_ms = 0;                   // the frame's span calls replayed alone (same voxels, same n), best of 3
    double span_bulk_ms = 0;              // the same voxels shaded in one call, best of 3
};

class VolshadeFrames {
public:
    // Builds `copies` (rle.h's flags), or when 0 the run copies the cameras' principal axes read
    // (rle.h: the one whose lines are adjacent for each axis).
    VolshadeFrames(const FrameVolume &v, FrameShading shading, const LayoutTables &tables,
                   const std::vector<FrameCamera> &cameras, uint32_t copies = 0);

    void set_camera(const FrameCamera &c); // vsh_render_view_init (workspace grown if this view needs more)
    void set_light(const LightSetup &l);   // plan: vsh_plan_build; table: vsh_shader_set_light
    void render();                         // vsh_render_rle with the plan's or the shader's span function
    FrameSplit split();                    // the current frame again: composite and warp timed apart, span calls recorded and replayed

    const vsh_rle_stats &stats() const { return stats_; }
    RgbImage image() const;
    size_t rle_bytes() const { return rle_.bytes; }
    size_t all_copies_bytes() const { return all_copies_bytes_; } // VSH_RLE_ALL: VolPack's three copies
    uint32_t copies() const { return copies_; }
    uint32_t kept() const { return rle_.kept; }
    double build_seconds() const { return build_s_; }
    const char *name() const { return shading_ == FrameShading::plan ? "plan" : "table"; }

private:
    vsh_render_params params_for(const FrameCamera &c) const;
    uint32_t copies_for(const std::vector<FrameCamera> &cameras) const;
    void build_plan_scene();
    void build_table_shader(const LayoutTables &tables);

    const FrameVolume &v_;
    FrameShading shading_;
    std::vector<uint32_t> words_;         // the packed voxels given to vsh_rle_build
    std::vector<uint8_t> opacity_;        // 256 x 256 classification table
    std::vector<uint32_t> rle_memory_;
    vsh_rle_volume rle_{};
    uint32_t copies_ = 0;
    size_t all_copies_bytes_ = 0;
    double build_s_ = 0;

    // plan
    const vsh_q14 *tables_ = nullptr;
    size_t table_bytes_ = 0;
    std::vector<vsh_scene_material> plan_materials_;
    vsh_scene_light plan_light_{};
    vsh_scene scene_{};
    std::vector<uint32_t> plan_workspace_;
    vsh_plan plan_{};
    // table
    std::vector<uint32_t> material_table_;
    vsh_shader shader_{};

    vsh_render_view view_{};
    std::vector<uint32_t> workspace_;
    std::vector<uint8_t> image_;
    vsh_rle_stats stats_{};
};

} // namespace vsh::bench
