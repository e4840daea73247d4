// cmd_view.hpp - `vsh view VOLUME|SCENE`: the interactive SDL2 viewer's options, and the command that runs it.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "cli/cmd_render.hpp"

namespace vsh {

struct ViewOptions {
    RenderOptions render;              // the options shared with `vsh render` (add_render_options)
    std::string script;                // --script FILE: events replayed through SDL's queue (view_script.hpp)
    std::string shots = "vsh-view-";   // key s writes <shots>NNN.png
    int gain = 32;                     // the difference view's amplification (levels x gain)
};

CLI::App *add_view_command(CLI::App &app, ViewOptions &options);
void run_view(ViewOptions &options);

} // namespace vsh
