// view_state.hpp - what `vsh view` shows (method, difference view, light, view, size, zoom), and how drags, the wheel and keys change it.
#pragma once

#include <cstdint>
#include <string>

#include "render/render_run.hpp"

namespace vsh {

// The light and the view are kept as the texts `vsh render --light --view --up` takes (after a
// drag, "X,Y,Z" with 17 significant digits, which read back to the same doubles), so a frame is
// reproduced by `vsh render` given the same texts, bit for bit.
struct ViewState {
    RenderMethod method = RenderMethod::quarter;
    bool difference = false;       // show |method - trad| as a heat map
    std::string light = "auto";    // --light
    std::string view, up;          // --view, --up
    uint32_t width = 512, height = 512; // the window
    int zoom_steps = 0;            // the wheel: the frame is rendered at the window size x 1.1^zoom_steps
};

// The state the viewer starts in, and returns to on `r`: the prepared settings' method, view
// and size; light_text as given on the command line.
ViewState initial_view_state(const RenderSettings &settings, const std::string &light_text);

// The settings of a frame: base (the prepared settings) with the state's method, view, light
// and size.  preset: the scene's (parse_view's "auto").  Throws Error on a degenerate view.
RenderSettings frame_settings_of(const ViewState &state, const RenderSettings &base, const std::string &preset);

// The rendered size at the state's zoom, each side 16 .. VSH_RENDER_DIM_MAX.
uint32_t zoomed(uint32_t side, int zoom_steps);

// A left drag of (dx, dy) pixels: the light turns about the screen's up axis (dx) and its right
// axis (dy), half a turn per window width.  current: the frame's settings.
void drag_light(ViewState &state, const RenderSettings &current, int dx, int dy);

// A right or shift drag: the eye turns the same way round the volume; the light stays where it
// is in the volume (an "auto" light is pinned first).
void rotate_view(ViewState &state, const RenderSettings &current, int dx, int dy);

// m: table (quarter) -> lut -> trad -> table; any other method goes to table.
RenderMethod next_method(RenderMethod method);

// "X,Y,Z" with 17 significant digits per component.
std::string vector_text(double x, double y, double z);

} // namespace vsh
