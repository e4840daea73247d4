// frames_report.hpp - the frame benchmark's table and targets on stdout, and results.json's frames[] (merged in place).
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "frames_run.hpp"

namespace vsh::bench {

struct FramesInfo {
    std::string machine; // CPU model, load average, date
    std::string clock;
    std::string volpack_setup, volshade_setup, orbits;
    std::vector<std::string> volume_notes; // per volume: source, ramps, classify / build times, image comparison
};

void print_frames_report(std::ostream &out, const std::vector<FrameRow> &rows, const FramesInfo &info);

// Reads `path` if it holds a JSON object (the per-voxel bench's results), sets its "frames" and
// "frames_setup" and writes it back atomically; a missing file is started afresh.
void merge_frames_json(const std::filesystem::path &path, const std::vector<FrameRow> &rows, const FramesInfo &info);

} // namespace vsh::bench
