// plot.hpp - line plots rendered into an RGB buffer (anti-aliased lines, axes, ticks, legend) and written as PNG with OpenImageIO.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace vsh {

using Rgb = std::array<float, 3>; // 0..1

struct PlotSeries {
    std::string label; // for the legend (series with equal label, colour and dash share one entry)
    Rgb color{0.0f, 0.0f, 0.0f};
    bool dashed = false;
    std::vector<std::array<double, 2>> points; // (x, y), drawn in order
};

struct PlotPanel {
    std::string title;
    std::vector<PlotSeries> series;
};

struct PlotLegendEntry {
    std::string label;
    Rgb color{0.0f, 0.0f, 0.0f};
    bool dashed = false;
};

struct PlotSpec {
    std::string title;
    std::string x_label, y_label;
    bool log2_x = false;                                  // x positions are log2(x)
    std::vector<std::pair<double, std::string>> x_ticks; // at these x values (empty: automatic)
    std::vector<PlotPanel> panels;                        // laid out `columns` per row, one y scale each
    int columns = 2;
    std::vector<PlotLegendEntry> legend; // empty: one entry per distinct (label, colour, dash)
    std::string footnote;
    int panel_width = 600, panel_height = 420;
};

// Renders and writes the plot as an RGB8 PNG under a temporary name, renamed into place.  Throws
// Error(path, ...) on failure.  Text needs a TrueType font (DejaVu Sans, Debian fonts-dejavu-core);
// without one the plot is written without text and a warning goes to stderr.
void write_plot_png(const std::string &path, const PlotSpec &spec);

// A step of 1, 2 or 5 times a power of ten giving about `ticks` intervals up to `max`.
double nice_step(double max, int ticks);

} // namespace vsh
