// anatomical_view.hpp - the named views (front, left, top, ...) as anatomical directions, mapped to index-space view and up vectors through a volume's patient axes.
#pragma once

#include <string>

#include "base/orientation.hpp"
#include "render/render_run.hpp"

namespace vsh {

// parse_view through the patient axes: front, back, left, right, top, bottom and oblique are
// anatomical (table in docs/orientation.md) and become index-space view and up vectors by the
// inverse of the axes, so any permutation, flip or oblique set works; "auto" is front when the
// file gave its axes, else parse_view's choice; "down" and X,Y,Z vectors (and --up) stay in index
// space.  With the raw default the vectors are exactly parse_view's.
ViewSpec oriented_view(const std::string &view_text, const std::string &up_text, const std::string &preset,
                       const Orientation &orientation);

} // namespace vsh
