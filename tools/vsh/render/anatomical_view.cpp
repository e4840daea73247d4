// anatomical_view.cpp - named views in patient space, turned into index-space vectors by the inverse of the patient axes.
#include "render/anatomical_view.hpp"

#include <glm/glm.hpp>

#include "base/error.hpp"

namespace vsh {
namespace {

// A named view in patient space (LPS): direction from the eye into the patient, and screen up.
struct AnatomicalView {
    const char *name;
    glm::dvec3 dir, up;
};

// front: the eye in front of the face, looking posterior, superior up; left: the eye at the
// patient's left side, looking towards the right; top: the eye above, looking inferior, anterior
// up; oblique: the eye anterior, left and above.  With the raw default (RPI) these are exactly
// the index-space vectors the views have always had.
const AnatomicalView anatomical_views[] = {
    {"front", {0, 1, 0}, {0, 0, 1}},   {"back", {0, -1, 0}, {0, 0, 1}},  {"left", {-1, 0, 0}, {0, 0, 1}},
    {"right", {1, 0, 0}, {0, 0, 1}},   {"top", {0, 0, -1}, {0, -1, 0}}, {"bottom", {0, 0, 1}, {0, -1, 0}},
    {"oblique", {-0.55, 1, -0.4}, {0, 0, 1}},
};

glm::dmat3 matrix_of(const PatientAxes &a)
{
    glm::dmat3 m; // glm: m[column][row]
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            m[c][r] = a[static_cast<size_t>(r)][static_cast<size_t>(c)];
    return m;
}

std::array<double, 3> array_of(const glm::dvec3 &v) { return {v.x + 0.0, v.y + 0.0, v.z + 0.0}; } // + 0.0: no -0

} // namespace

ViewSpec oriented_view(const std::string &view_text, const std::string &up_text, const std::string &preset,
                       const Orientation &o)
{
    ViewSpec v = parse_view(view_text == "auto" && o.from_file ? "front" : view_text, up_text, preset);
    v.mirror = o.left_handed();
    for (const AnatomicalView &a : anatomical_views) {
        if (v.name != a.name)
            continue;
        const glm::dmat3 to_index = glm::inverse(matrix_of(o.axes));
        const glm::dvec3 dir = to_index * a.dir;
        v.dir = array_of(dir);
        if (up_text.empty()) {
            v.up = array_of(to_index * a.up);
        } else {
            const glm::dvec3 up(v.up[0], v.up[1], v.up[2]);
            if (glm::length(glm::cross(glm::normalize(dir), up)) < 1e-3 * glm::length(up))
                throw Error("--up", "is parallel to the view direction; give another up vector");
        }
        break;
    }
    return v;
}

} // namespace vsh
