// frames_run.hpp - the two orbits of one volume timed frame by frame, VolPack and both volshade shadings interleaved.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "frames_volpack.hpp"
#include "frames_volshade.hpp"
#include "image/render_png.hpp"

namespace vsh::bench {

// Median, min and max of a set of per-frame times, in milliseconds.
struct FrameSpread {
    double median = 0, min = 0, max = 0;
    size_t count = 0;
};
FrameSpread frame_spread(std::vector<double> ms);

// One renderer over one orbit: total per frame, and its two parts.
struct RendererTimes {
    FrameSpread total, setup, render;   // CPU (thread) time; setup = light or view change, render = the frame
    FrameSpread wall;                   // wall time of the total, for the record
};

struct FrameRow {
    std::string volume, scenario; // "light_orbit" or "view_orbit"
    uint32_t width = 0, height = 0;
    RendererTimes volpack, plan, table;
    FrameSplit plan_split, table_split; // medians over the orbit of a separate diagnostic pass
    // volshade counts per frame (identical for plan and table: same kept voxels and opacities), medians over the orbit
    double visited = 0, shaded = 0, samples = 0, skipped = 0;
    double visited_min = 0, visited_max = 0, shaded_min = 0, shaded_max = 0, samples_min = 0, samples_max = 0;
    size_t rle_bytes = 0, volpack_bytes = 0, kept = 0, voxels = 0;
    size_t rle_bytes_all = 0; // all three run copies (VSH_RLE_ALL); rle_bytes: the copies the cameras use
    std::string rle_copies;   // which those are
    int rounds = 0;
};

// What one volume produced: its two rows, and the frames to look at.
struct VolumeFrames {
    std::vector<FrameRow> rows;
    std::vector<RgbImage> pictures;       // plan, table, VolPack of the light orbit's frame 4, then plan, VolPack of the view orbit's frame 9
    std::vector<std::string> captions;
    std::vector<std::string> image_notes; // mean |volshade - VolPack| per picture pair
    double volpack_classify_s = 0, rle_build_s = 0;
    size_t volpack_raw_bytes = 0;
};

// Warm-up frame, then `rounds` passes over the 36 frames; within a frame the three renderers run
// one after another, in an order that rotates from frame to frame.
// two_copies: build VSH_RLE_BOTH, not the copies the cameras' axes read.
VolumeFrames run_volume_frames(const FrameVolume &v, const LayoutTables &tables, int rounds, bool two_copies = false);

} // namespace vsh::bench
