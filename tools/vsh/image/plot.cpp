// plot.cpp - the plot rasterizer: panel layout, nice ticks, anti-aliased polylines and markers, OIIO text, atomic PNG write.
#include "image/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <tuple>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "base/atomic_file.hpp"
#include "base/error.hpp"

namespace vsh {
namespace {

const Rgb black{0.0f, 0.0f, 0.0f};
const Rgb frame_gray{0.25f, 0.25f, 0.25f};
const Rgb grid_gray{0.88f, 0.88f, 0.88f};
const Rgb text_gray{0.15f, 0.15f, 0.15f};

constexpr int title_size = 22, panel_title_size = 17, label_size = 15, tick_size = 13, legend_size = 14, note_size = 12;
constexpr int margin_left = 74, margin_right = 22, margin_top = 34, margin_bottom = 58;
constexpr double line_half_width = 1.25, marker_radius = 3.2, dash_on = 9.0, dash_period = 15.0;

struct Text {
    int x, y;
    std::string text;
    int size;
    OIIO::ImageBufAlgo::TextAlignX ax;
    OIIO::ImageBufAlgo::TextAlignY ay;
    Rgb color;
    bool vertical; // reads bottom to top, centred on (x, y)
};

class Canvas {
public:
    Canvas(int w, int h) : w_(w), h_(h), rgb_(size_t(w) * size_t(h) * 3, 1.0f), cover_(size_t(w) * size_t(h), 0.0f) {}
    int width() const { return w_; }
    int height() const { return h_; }
    const std::vector<float> &pixels() const { return rgb_; }

    void blend(int x, int y, const Rgb &c, float a)
    {
        if (x < 0 || y < 0 || x >= w_ || y >= h_ || a <= 0.0f)
            return;
        float *p = &rgb_[(size_t(y) * size_t(w_) + size_t(x)) * 3];
        for (int k = 0; k < 3; ++k)
            p[k] = p[k] * (1.0f - a) + c[size_t(k)] * a;
    }

    void fill_rect(int x0, int y0, int x1, int y1, const Rgb &c)
    {
        for (int y = std::max(0, y0); y < std::min(h_, y1); ++y)
            for (int x = std::max(0, x0); x < std::min(w_, x1); ++x)
                blend(x, y, c, 1.0f);
    }

    // Crisp one-pixel horizontal and vertical lines (frames, grids, ticks).
    void hline(int x0, int x1, int y, const Rgb &c) { fill_rect(std::min(x0, x1), y, std::max(x0, x1) + 1, y + 1, c); }
    void vline(int x, int y0, int y1, const Rgb &c) { fill_rect(x, std::min(y0, y1), x + 1, std::max(y0, y1) + 1, c); }

    // An anti-aliased polyline; each pixel takes the polyline's largest coverage once, so joints
    // do not darken.  Dashes follow the arc length.
    void polyline(const std::vector<std::array<double, 2>> &pts, const Rgb &c, bool dashed, double half_width)
    {
        std::vector<size_t> touched;
        double arc = 0.0;
        for (size_t i = 0; i + 1 < pts.size(); ++i) {
            const double ax = pts[i][0], ay = pts[i][1], bx = pts[i + 1][0], by = pts[i + 1][1];
            const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy, len = std::sqrt(len2);
            const int x0 = int(std::floor(std::min(ax, bx) - half_width - 1)), x1 = int(std::ceil(std::max(ax, bx) + half_width + 1));
            const int y0 = int(std::floor(std::min(ay, by) - half_width - 1)), y1 = int(std::ceil(std::max(ay, by) + half_width + 1));
            for (int y = std::max(0, y0); y <= std::min(h_ - 1, y1); ++y)
                for (int x = std::max(0, x0); x <= std::min(w_ - 1, x1); ++x) {
                    const double px = x + 0.5, py = y + 0.5;
                    const double t = len2 > 0.0 ? std::clamp(((px - ax) * dx + (py - ay) * dy) / len2, 0.0, 1.0) : 0.0;
                    if (dashed && std::fmod(arc + t * len, dash_period) > dash_on)
                        continue;
                    const double ex = ax + t * dx - px, ey = ay + t * dy - py;
                    const float a = float(std::clamp(half_width + 0.5 - std::sqrt(ex * ex + ey * ey), 0.0, 1.0));
                    float &cv = cover_[size_t(y) * size_t(w_) + size_t(x)];
                    if (a > cv) {
                        if (cv == 0.0f)
                            touched.push_back(size_t(y) * size_t(w_) + size_t(x));
                        cv = a;
                    }
                }
            arc += len;
        }
        for (size_t idx : touched) {
            blend(int(idx % size_t(w_)), int(idx / size_t(w_)), c, cover_[idx]);
            cover_[idx] = 0.0f;
        }
    }

    void disc(double cx, double cy, double r, const Rgb &c)
    {
        for (int y = int(std::floor(cy - r - 1)); y <= int(std::ceil(cy + r + 1)); ++y)
            for (int x = int(std::floor(cx - r - 1)); x <= int(std::ceil(cx + r + 1)); ++x) {
                const double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
                blend(x, y, c, float(std::clamp(r + 0.5 - d, 0.0, 1.0)));
            }
    }

private:
    int w_, h_;
    std::vector<float> rgb_;
    std::vector<float> cover_;
};

// The first font OIIO can load: by name, then by the Debian path.
std::string find_font()
{
    for (const char *f : {"DejaVuSans", "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"}) {
        const OIIO::ROI r = OIIO::ImageBufAlgo::text_size("Mg", 12, f);
        if (r.defined() && r.width() > 0)
            return f;
    }
    return {};
}

int text_width(const std::string &font, const std::string &s, int size)
{
    if (!font.empty()) {
        const OIIO::ROI r = OIIO::ImageBufAlgo::text_size(s, size, font);
        if (r.defined())
            return r.width();
    }
    return int(s.size()) * size * 6 / 10;
}

std::string tick_text(double v, double step)
{
    const int decimals = step >= 1.0 ? 0 : std::min(6, int(std::ceil(-std::log10(step) - 1e-9)));
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

std::vector<std::string> lines_of(const std::string &s)
{
    std::vector<std::string> out(1);
    for (char c : s) {
        if (c == '\n')
            out.emplace_back();
        else
            out.back() += c;
    }
    return out;
}

// Words of `s` flowed into lines no wider than `max_width` pixels; '\n' always breaks.
std::vector<std::string> wrap(const std::string &font, const std::string &s, int size, int max_width)
{
    std::vector<std::string> out;
    for (const std::string &para : lines_of(s)) {
        std::string line, word;
        auto flush_word = [&] {
            if (word.empty())
                return;
            const std::string candidate = line.empty() ? word : line + " " + word;
            if (!line.empty() && text_width(font, candidate, size) > max_width) {
                out.push_back(line);
                line = word;
            } else {
                line = candidate;
            }
            word.clear();
        };
        for (char c : para) {
            if (c == ' ')
                flush_word();
            else
                word += c;
        }
        flush_word();
        out.push_back(line);
    }
    return out;
}

} // namespace

double nice_step(double max, int ticks)
{
    if (!(max > 0.0) || ticks < 1)
        return 1.0;
    const double raw = max / ticks;
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * p >= raw * (1.0 - 1e-9))
            return m * p;
    return 10.0 * p;
}

void write_plot_png(const std::string &path, const PlotSpec &spec)
{
    if (spec.panels.empty())
        throw Error(path, "nothing to plot");
    const std::string font = find_font();
    if (font.empty())
        std::cerr << "[vsh] warning: " << path << ": no TrueType font found (install fonts-dejavu-core): the plot has no text\n";

    std::vector<PlotLegendEntry> legend = spec.legend;
    if (legend.empty()) {
        std::map<std::tuple<std::string, float, float, float, bool>, bool> seen;
        for (const PlotPanel &p : spec.panels)
            for (const PlotSeries &s : p.series) {
                auto key = std::make_tuple(s.label, s.color[0], s.color[1], s.color[2], s.dashed);
                if (!s.label.empty() && !seen[key]) {
                    seen[key] = true;
                    legend.push_back({s.label, s.color, s.dashed});
                }
            }
    }

    const int columns = std::max(1, std::min(spec.columns, int(spec.panels.size())));
    const int rows = (int(spec.panels.size()) + columns - 1) / columns;
    const int width = columns * spec.panel_width;
    const std::vector<std::string> title_lines =
        spec.title.empty() ? std::vector<std::string>{} : wrap(font, spec.title, title_size, width - 40);
    const int top = 8 + int(title_lines.size()) * (title_size + 8) + (title_lines.empty() ? 0 : 6);

    // Legend entries flow left to right, wrapping at the figure width.
    struct Placed {
        int x, y;
        const PlotLegendEntry *entry;
    };
    std::vector<Placed> placed;
    const int legend_top = top + rows * spec.panel_height + 6, row_h = 24, swatch = 34;
    int lx = 20, ly = legend_top;
    for (const PlotLegendEntry &e : legend) {
        const int w = swatch + 8 + text_width(font, e.label, legend_size) + 26;
        if (lx + w > width - 10 && lx > 20) {
            lx = 20;
            ly += row_h;
        }
        placed.push_back({lx, ly, &e});
        lx += w;
    }
    const int legend_bottom = legend.empty() ? legend_top : ly + row_h;
    const std::vector<std::string> notes =
        spec.footnote.empty() ? std::vector<std::string>{} : wrap(font, spec.footnote, note_size, width - 40);
    const int height = legend_bottom + int(notes.size()) * (note_size + 6) + 10;

    Canvas canvas(width, height);
    std::vector<Text> texts;
    using AX = OIIO::ImageBufAlgo::TextAlignX;
    using AY = OIIO::ImageBufAlgo::TextAlignY;
    for (size_t i = 0; i < title_lines.size(); ++i)
        texts.push_back({width / 2, 14 + int(i) * (title_size + 8), title_lines[i], title_size, AX::Center, AY::Top, black, false});

    // One x range for every panel.
    auto xpos = [&](double x) { return spec.log2_x ? std::log2(x) : x; };
    double xmin = 1e300, xmax = -1e300;
    for (const PlotPanel &p : spec.panels)
        for (const PlotSeries &s : p.series)
            for (const auto &pt : s.points) {
                xmin = std::min(xmin, xpos(pt[0]));
                xmax = std::max(xmax, xpos(pt[0]));
            }
    for (const auto &t : spec.x_ticks) {
        xmin = std::min(xmin, xpos(t.first));
        xmax = std::max(xmax, xpos(t.first));
    }
    if (!(xmax >= xmin)) {
        xmin = 0.0;
        xmax = 1.0;
    }
    const double xpad = spec.log2_x ? 0.35 : 0.05 * std::max(xmax - xmin, 1e-9);
    xmin -= xpad;
    xmax += xpad;

    for (size_t pi = 0; pi < spec.panels.size(); ++pi) {
        const PlotPanel &panel = spec.panels[pi];
        const int ox = int(pi % size_t(columns)) * spec.panel_width, oy = top + int(pi / size_t(columns)) * spec.panel_height;
        const int px0 = ox + margin_left, px1 = ox + spec.panel_width - margin_right;
        const int py0 = oy + margin_top, py1 = oy + spec.panel_height - margin_bottom;

        double ymax = 0.0;
        for (const PlotSeries &s : panel.series)
            for (const auto &pt : s.points)
                ymax = std::max(ymax, pt[1]);
        const double step = nice_step(ymax > 0.0 ? ymax : 1.0, 5);
        const double ytop = std::max(step, std::ceil(ymax / step - 1e-9) * step);
        auto sx = [&](double x) { return px0 + (xpos(x) - xmin) / (xmax - xmin) * (px1 - px0); };
        auto sy = [&](double y) { return py1 - y / ytop * (py1 - py0); };

        for (double y = 0.0; y <= ytop * (1.0 + 1e-9); y += step) {
            const int yy = int(std::lround(sy(y)));
            canvas.hline(px0, px1, yy, grid_gray);
            canvas.hline(px0 - 5, px0, yy, frame_gray);
            texts.push_back({px0 - 8, yy, tick_text(y, step), tick_size, AX::Right, AY::Center, text_gray, false});
        }
        for (const auto &t : spec.x_ticks) {
            const int xx = int(std::lround(sx(t.first)));
            canvas.vline(xx, py0, py1, grid_gray);
            canvas.vline(xx, py1, py1 + 5, frame_gray);
            texts.push_back({xx, py1 + 9, t.second, tick_size, AX::Center, AY::Top, text_gray, false});
        }
        canvas.hline(px0, px1, py0, frame_gray);
        canvas.hline(px0, px1, py1, frame_gray);
        canvas.vline(px0, py0, py1, frame_gray);
        canvas.vline(px1, py0, py1, frame_gray);

        for (const PlotSeries &s : panel.series) {
            std::vector<std::array<double, 2>> pts;
            for (const auto &pt : s.points)
                pts.push_back({sx(pt[0]), sy(pt[1])});
            canvas.polyline(pts, s.color, s.dashed, line_half_width);
            for (const auto &pt : pts)
                if (s.dashed)
                    canvas.disc(pt[0], pt[1], marker_radius - 0.8, s.color);
                else
                    canvas.disc(pt[0], pt[1], marker_radius, s.color);
        }

        texts.push_back({(px0 + px1) / 2, oy + 9, panel.title, panel_title_size, AX::Center, AY::Top, black, false});
        texts.push_back({(px0 + px1) / 2, py1 + 32, spec.x_label, label_size, AX::Center, AY::Top, black, false});
        texts.push_back({ox + 18, (py0 + py1) / 2, spec.y_label, label_size, AX::Center, AY::Center, black, true});
    }

    for (const Placed &p : placed) {
        const int cy = p.y + row_h / 2;
        canvas.polyline({{double(p.x), cy + 0.5}, {double(p.x + swatch), cy + 0.5}}, p.entry->color, p.entry->dashed,
                        line_half_width);
        canvas.disc(p.x + swatch / 2.0, cy + 0.5, p.entry->dashed ? marker_radius - 0.8 : marker_radius, p.entry->color);
        texts.push_back({p.x + swatch + 8, cy, p.entry->label, legend_size, AX::Left, AY::Center, black, false});
    }
    for (size_t i = 0; i < notes.size(); ++i)
        texts.push_back({20, legend_bottom + int(i) * (note_size + 6), notes[i], note_size, AX::Left, AY::Top, text_gray, false});

    OIIO::ImageBuf image(OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::FLOAT));
    if (!image.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, canvas.pixels().data()))
        throw Error(path, "cannot fill the image buffer: " + image.geterror());
    if (!font.empty()) {
        for (const Text &t : texts) {
            if (t.text.empty())
                continue;
            const float color[3] = {t.color[0], t.color[1], t.color[2]};
            if (!t.vertical) {
                OIIO::ImageBufAlgo::render_text(image, t.x, t.y, t.text, t.size, font, color, t.ax, t.ay);
                continue;
            }
            // Rendered horizontally on white, turned a quarter to the left, pasted centred.
            const int tw = text_width(font, t.text, t.size) + 8, th = t.size * 3 / 2 + 4;
            OIIO::ImageBuf strip(OIIO::ImageSpec(tw, th, 3, OIIO::TypeDesc::FLOAT));
            const float white[3] = {1.0f, 1.0f, 1.0f};
            OIIO::ImageBufAlgo::fill(strip, white);
            OIIO::ImageBufAlgo::render_text(strip, tw / 2, th / 2, t.text, t.size, font, color, AX::Center, AY::Center);
            const OIIO::ImageBuf turned = OIIO::ImageBufAlgo::rotate270(strip);
            OIIO::ImageBufAlgo::paste(image, t.x - th / 2, t.y - tw / 2, 0, 0, turned);
        }
    }

    AtomicFile file(path);
    image.set_write_format(OIIO::TypeDesc::UINT8);
    if (!image.write(file.temp_path().string()))
        throw Error(path, "cannot write " + file.temp_path().string() + ": " + image.geterror());
    file.commit();
}

} // namespace vsh
