// cmd_render.hpp - `vsh render VOLUME|SCENE -o OUT.png`: options, and the render (or comparison) it runs.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "io/nvol_io.hpp"
#include "render/render_run.hpp"
#include "scene/transfer_text.hpp"

namespace vsh {

struct RenderOptions {
    std::vector<std::string> inputs; // VOLUME (one name, or several slice files) or SCENE.json (scene_json.hpp)
    std::string output;
    std::string method = "table";
    std::string compare;             // "A,B": render both, write A | B | heat map
    std::string light = "auto";
    std::string view = "auto", up;
    std::string size = "512";
    std::string preset = "auto";
    TransferText transfer;           // --opacity, --gradient-opacity, --color, --colormap, --window (docs/transfer.md)
    std::string gradient_filter;     // --gradient-filter central|sobel (empty: the scene's, else central)
    std::string supersample;         // --supersample N: values interpolated N x along the principal axis (empty: the scene's, else 1)
    bool strict = false;             // --strict: exit 2 when nothing is visible
    bool two_sided = false;
    double ert = 0.95;
    int gain = 32;
    std::string dims, type, endian = "little", aspect, shared_dir;
    std::string header_bytes;        // raw: --header-bytes N
    std::string orient;              // --orient XYZ (orientation.hpp); empty: the file's axes, else the raw default
    std::string write_vshn;
    uint32_t slab = 0;               // --slab N: stream a raw volume N slices at a time (0: whole volume)
    bool no_progress = false;
    std::string renderer = "runs";   // runs (rle.h) or slices (render.h's every-voxel path)
    uint32_t frames = 0;             // --frames N: N frames of an orbit (0: one render)
    std::string orbit = "light";     // what goes round: light or view
    bool orbit_given = false;        // --orbit was on the command line (set by the parser; no CLI
                                     // look-up after parsing, which cannot fail cleanly on no memory)
    // The subcommand, to tell an option given on the command line (it overrides a scene file's
    // value) from its default; null: none counts as given.
    CLI::App *app = nullptr;
};

// The options `vsh render` and `vsh view` share (the volume or scene, method, light, view, size,
// preset, raw layout, ...); sets options.app to command.
void add_render_options(CLI::App *command, RenderOptions &options);
CLI::App *add_render_command(CLI::App &app, RenderOptions &options);
void run_render(const RenderOptions &options);

// A volume or scene read, and the settings `vsh render` would render it with.
struct PreparedRender {
    RenderScene scene;
    std::array<double, 3> aspect{1, 1, 1}; // the spacing rendered, for --write-vshn
    std::optional<RenderInput> streamed, held;
    RenderSettings settings;
    RenderInput &input() { return streamed ? *streamed : *held; }
};

// Checks the shared options, reads the volume (or scene) and resolves the settings into p,
// printing what it read after "<command>: "; throws Error(option or file, ...).
void prepare_render(const RenderOptions &options, PreparedRender &p, const std::string &command);

// What --write-vshn writes: the input's normalized voxels with the spacing the render used.
NormalizedVolume vshn_of_render(RenderInput &input, const std::array<double, 3> &aspect);

} // namespace vsh
