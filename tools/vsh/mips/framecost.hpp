// framecost.hpp - the R3000 frame's cost: qemu traces of the frame runners, instructions and modelled cycles by part.
//
// tools/crosscheck/frame_runner.c renders two frames of the light orbit (frame_scene.h) and runs one
// of them between the trace markers.  Each run is traced with qemu `-d in_asm,exec,nochain`,
// filtered to the objects a frame executes (kFrameObjects), and costed by the R3000 model
// (r3000_model.hpp) in execution order.  Every function the trace names is put in one part by its
// name (part_of): traversal, shading, compositing or warp; a name in no part is an error, so no
// executed instruction goes unaccounted.  Two builds are traced: "production" (the firmware library
// as it is: compositing inlined into the traversal loops) and "out-of-line" (render_rle.c and
// render_warp.c again with every function kept out of line, framecost.mk), which names each part.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "mips/mips_trace.hpp"
#include "mips/r3000_model.hpp"

namespace vsh {

enum class FramePart { traversal, shading, compositing, warp };
constexpr size_t kFrameParts = 4;
const char *part_name(FramePart p);

// The part a traced function belongs to ("next_open.constprop.0" is next_open's); false if none.
bool part_of(const std::string &function, FramePart &part);

struct PartCost {
    uint64_t instructions = 0, cycles = 0, multiplies = 0;
    std::vector<std::string> functions; // the functions counted here, as the trace names them
};

// The builds traced: the library as it is, and every frame function out of line.
constexpr const char *kProductionBuild = "production";
constexpr const char *kOutOfLineBuild = "out-of-line";

// One traced frame of one build.
struct FrameTrace {
    std::string build;                  // one of the names above
    uint32_t frame = 0;                 // 0: the first frame, 1: after a light move
    TraceCounts counts;                 // the whole frame
    std::array<PartCost, kFrameParts> parts;
    std::map<std::string, std::string> report; // the runner's "xc" lines
};

// What the host library renders for the same scene, to check the runner against.
struct FrameReference {
    uint32_t sphere_fnv = 0, words_fnv = 0, rle_bytes = 0, kept = 0;
    uint32_t inter_w = 0, inter_h = 0;
    uint32_t image_fnv[2] = {0, 0};                          // per frame
    uint32_t slices[2] = {0, 0}, visited[2] = {0, 0}, shaded[2] = {0, 0}, samples[2] = {0, 0}, skipped[2] = {0, 0};
};

// The scene of frame_scene.h on the host library; also checks that its integer sphere is make_sphere's.
FrameReference render_frame_reference();

struct FrameCostConfig {
    std::filesystem::path build = "build";
    std::string qemu = "qemu-mips";
    r3000::CostModel model;
    int jobs = 2;
};

// Traces frames 0 and 1 of the production and out-of-line builds (four qemu runs, `jobs` at a
// time).  Throws Error when a runner is missing, fails, or reports other results than the host's
// reference.
std::vector<FrameTrace> trace_frames(const FrameCostConfig &config, const FrameReference &reference);

} // namespace vsh
