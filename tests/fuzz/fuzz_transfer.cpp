// fuzz_transfer.cpp - libFuzzer target: the transfer-function parsers (--opacity, --gradient-opacity, --color, --colormap, --window) and their application.
//
// The input is up to six lines: the first byte of the first picks the scalar type, the rest of
// it and the next five lines are the five flags' text.  Every failure must be a vsh::Error on one
// line naming the flag; an accepted spec applied to a scene must give 1 .. 256 materials and a
// map whose every entry names one of them.
#include <sstream>

#include "base/error.hpp"
#include "fuzz_support.hpp"
#include "scene/render_scene.hpp"
#include "scene/transfer_cli.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size == 0)
        return 0;
    const vsh_scalar types[4] = {VSH_SCALAR_U8, VSH_SCALAR_S8, VSH_SCALAR_U16, VSH_SCALAR_S16};
    const vsh_scalar type = types[data[0] % 4];
    std::istringstream in(std::string(reinterpret_cast<const char *>(data + 1), size - 1));
    vsh::TransferText t;
    std::string *fields[5] = {&t.opacity, &t.gradient_opacity, &t.colour, &t.colormap, &t.window};
    for (std::string *f : fields)
        if (!std::getline(in, *f))
            break;
    try {
        const vsh::TransferSpec spec = vsh::parse_transfer(t);
        vsh::RenderScene s = vsh::make_render_scene(type, {1, 1, 1}, "value", "fuzz");
        vsh::apply_transfer(s, type, spec);
        if (s.materials.empty() || s.materials.size() > 256)
            fuzz::violated("apply_transfer left a material count out of 1 .. 256");
        size_t map_length = 0;
        if (vsh_classify_map_length(type, s.classify_shift, &map_length) != VSH_OK || s.classify.size() != map_length)
            fuzz::violated("apply_transfer left a classification map of the wrong length");
        for (uint8_t m : s.classify)
            if (m >= s.materials.size())
                fuzz::violated("the classification map names a material that does not exist");
        for (const vsh::RenderMaterial &m : s.materials)
            if (m.mag_lo > m.mag_hi)
                fuzz::violated("apply_transfer made a gradient ramp with mag_lo above mag_hi");
    } catch (const vsh::Error &e) {
        const std::string line = e.subject() + ": " + e.what();
        if (line.find('\n') != std::string::npos || e.subject().rfind("--", 0) != 0)
            fuzz::violated("a transfer-function error is not one line naming the flag");
    }
    return 0;
}
