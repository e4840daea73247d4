// figures.hpp - the paper's figures 3, 5 and 6, as `make demo` writes them (and `vsh tables` writes fig. 3).
#pragma once

#include <filesystem>
#include <ostream>
#include <string>

#include "image/heatmap.hpp"

namespace vsh {

// Fig. 3: the F and G tables (paper768 layout, the library's own entries) as grey images,
// 256 columns of delta-theta (0 .. 2 pi, left to right) by 768 rows of delta-phi / sigma-phi
// (-pi at the top .. 2 pi at the bottom), -1 black .. +1 white, side by side with labels.
void write_tables_figure(const std::string &path, std::ostream &out);

// The pass mark the issue sets for fig. 5: at most 2 levels apart on >= 99 % of the pixels
// and a PSNR of at least 40 dB.
bool sphere_figure_passes(const ImageDiff &d);

struct FigureSet {
    std::filesystem::path out_dir;
    std::string shared_dir; // for the CT head; empty: $VSH_SHARED_DIR, else ../shared
    bool progress = false;  // progress bars on stderr
};

// Writes fig3_tables.png, fig5_sphere.png (trad left, table right), fig5_sphere_difference.png
// (the heat map), and fig6_cthead.png (or fig6_phantom.png without the CT head), printing a
// report with PSNR and agreement figures to out.  Returns whether fig. 5 passes.
bool write_figures(const FigureSet &set, std::ostream &out);

} // namespace vsh
