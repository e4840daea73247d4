// fuzz_scene.cpp - libFuzzer target: the input as scene JSON text through parse_scene (nlohmann-json) and the classification map.
//
// Every failure must be a vsh::Error on one line naming the file at fault; an accepted scene must
// hold what scene_json.hpp promises (1 .. 256 materials, up to 8 unit lights, a classify map).
#include <cmath>

#include "base/error.hpp"
#include "fuzz_support.hpp"
#include "scene/scene_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const std::string text(reinterpret_cast<const char *>(data), size);
    // Relative volume paths resolve inside the private folder, which holds nothing else.
    const std::filesystem::path file = fuzz::temp_dir() / "scene.json";
    try {
        const vsh::SceneFile s = vsh::parse_scene(text, file);
        if (s.materials.empty() || s.materials.size() > 256 || s.material_names.size() != s.materials.size())
            fuzz::violated("parse_scene accepted a material count out of 1 .. 256");
        if (s.lights.size() > 8 || s.lights.size() != s.light_directions.size())
            fuzz::violated("parse_scene accepted more than 8 lights");
        for (const glm::dvec3 &d : s.light_directions)
            if (!(std::fabs(glm::length(d) - 1.0) < 1e-9))
                fuzz::violated("parse_scene kept a light direction that is not a unit vector");
        if (s.default_material >= s.materials.size())
            fuzz::violated("parse_scene accepted a default material out of range");
        for (const vsh::ClassRange &r : s.ranges)
            if (r.material >= s.materials.size() || r.from > r.to)
                fuzz::violated("parse_scene accepted a bad classification range");
        const std::vector<uint8_t> map = s.classify_map();
        for (uint8_t m : map)
            if (m >= s.materials.size())
                fuzz::violated("the classification map names a material that does not exist");
    } catch (const vsh::Error &e) {
        const std::string line = e.subject() + ": " + e.what();
        if (line.find('\n') != std::string::npos || e.subject().empty())
            fuzz::violated("a scene error is not one line naming what is at fault");
    }
    return 0;
}
