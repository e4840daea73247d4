// layout_tables.hpp - the N.L tables of every layout, built once with vsh_tables_build and shared by all volumes.
#pragma once

#include <array>
#include <vector>

#include "base/vsh_api.hpp"

namespace vsh {

class LayoutTables {
public:
    // Builds every layout VSH_LAYOUT_FIRST .. VSH_LAYOUT_LAST; throws Error on a library failure.
    LayoutTables();

    static std::vector<vsh_layout> layouts();
    const vsh_q14 *data(vsh_layout layout) const;
    size_t bytes(vsh_layout layout) const;

private:
    static size_t slot(vsh_layout layout);
    std::array<std::vector<vsh_q14>, VSH_LAYOUT_LAST - VSH_LAYOUT_FIRST + 1> tables_;
    std::array<size_t, VSH_LAYOUT_LAST - VSH_LAYOUT_FIRST + 1> bytes_{};
};

} // namespace vsh
