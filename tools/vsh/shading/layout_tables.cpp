// layout_tables.cpp - building and holding the tables of every layout.
#include "shading/layout_tables.hpp"

#include "base/error.hpp"

namespace vsh {

std::vector<vsh_layout> LayoutTables::layouts()
{
    std::vector<vsh_layout> out;
    for (int l = VSH_LAYOUT_FIRST; l <= VSH_LAYOUT_LAST; ++l)
        out.push_back(static_cast<vsh_layout>(l));
    return out;
}

size_t LayoutTables::slot(vsh_layout layout)
{
    if (layout < VSH_LAYOUT_FIRST || layout > VSH_LAYOUT_LAST)
        throw Error("tables", "unknown layout " + std::to_string(static_cast<int>(layout)));
    return static_cast<size_t>(layout - VSH_LAYOUT_FIRST);
}

LayoutTables::LayoutTables()
{
    for (vsh_layout layout : layouts()) {
        const char *name = vsh_layout_name(layout);
        const std::string label = name ? name : "layout " + std::to_string(static_cast<int>(layout));
        const size_t bytes = size_of(vsh_tables_size, "vsh_tables_size", layout);
        auto &table = tables_[slot(layout)];
        table.assign((bytes + sizeof(vsh_q14) - 1) / sizeof(vsh_q14), 0);
        check(vsh_tables_build(layout, table.data(), bytes), "vsh_tables_build", label);
        bytes_[slot(layout)] = bytes;
    }
}

const vsh_q14 *LayoutTables::data(vsh_layout layout) const { return tables_[slot(layout)].data(); }

size_t LayoutTables::bytes(vsh_layout layout) const { return bytes_[slot(layout)]; }

} // namespace vsh
