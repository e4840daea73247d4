// transfer_text.hpp - the transfer-function settings as written (flags or a scene file's "transfer" object), before parsing.
#pragma once

#include <string>

namespace vsh {

// The text of the transfer-function flags (--opacity, --gradient-opacity, --color, --colormap,
// --window) or of a scene file's "transfer" object, with the name of each for its errors.
struct TransferText {
    std::string opacity, gradient_opacity, colour, colormap, window;
    std::string opacity_subject = "--opacity", gradient_subject = "--gradient-opacity", colour_subject = "--color",
                colormap_subject = "--colormap", window_subject = "--window";
    bool empty() const;
};

} // namespace vsh
