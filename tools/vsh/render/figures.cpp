// figures.cpp - drawing fig. 3 from the library's tables, and rendering figs. 5 and 6 through render_volume.
#include "render/figures.hpp"

#include <algorithm>
#include <cmath>
#include <system_error>

#include "base/error.hpp"
#include "base/progress.hpp"
#include "base/text_table.hpp"
#include "base/vsh_api.hpp"
#include "image/render_png.hpp"
#include "io/generate.hpp"
#include "io/shared_data.hpp"
#include "render/render_run.hpp"
#include "scene/render_scene.hpp"

namespace vsh {
namespace {

constexpr uint32_t table_cols = VSH_PAPER768_COLS, table_rows = VSH_PAPER768_ROWS;

// -1 .. +1 (Q1.14) to 0 .. 255.
uint8_t grey_of(vsh_q14 e)
{
    const long g = std::lround((static_cast<double>(e) / VSH_Q14_ONE + 1.0) * 127.5);
    return static_cast<uint8_t>(std::clamp(g, 0L, 255L));
}

RgbImage table_image(const vsh_q14 *t)
{
    RgbImage img(table_cols, table_rows);
    for (uint32_t r = 0; r < table_rows; ++r)
        for (uint32_t c = 0; c < table_cols; ++c) {
            const uint8_t g = grey_of(t[static_cast<size_t>(r) * table_cols + c]);
            uint8_t *p = img.at(c, r);
            p[0] = p[1] = p[2] = g;
        }
    return img;
}

void hline(RgbImage &img, uint32_t x0, uint32_t x1, uint32_t y, std::array<uint8_t, 3> c)
{
    for (uint32_t x = x0; x < x1 && x < img.width && y < img.height; ++x)
        std::copy(c.begin(), c.end(), img.at(x, y));
}

void vline(RgbImage &img, uint32_t x, uint32_t y0, uint32_t y1, std::array<uint8_t, 3> c)
{
    for (uint32_t y = y0; y < y1 && y < img.height && x < img.width; ++y)
        std::copy(c.begin(), c.end(), img.at(x, y));
}

std::string diff_line(const std::string &what, const ImageDiff &d)
{
    return what + ": PSNR " + d.psnr_string() + ", max difference " + std::to_string(d.max_diff) + " levels, within 2 levels on "
         + fixed(d.within2_percent(), 3) + "% of " + std::to_string(d.pixels) + " pixels ("
         + fixed(d.foreground_within2_percent(), 3) + "% of the " + std::to_string(d.foreground) + " not black)";
}

} // namespace

void write_tables_figure(const std::string &path, std::ostream &out)
{
    std::vector<vsh_q14> t(VSH_PAPER768_ENTRIES);
    check(vsh_tables_build(VSH_LAYOUT_PAPER768, t.data(), VSH_PAPER768_BYTES), "vsh_tables_build", "paper768");
    // The layout stores E(k, d) = F; G(k, d) = E(k, d + 128) follows it (tables.h): spot-check both.
    for (int32_t k : {-256, -1, 0, 77, 255, 511})
        for (int32_t d : {0, 1, 64, 128, 200, 255})
            if (t[static_cast<size_t>(k + 256) * table_cols + static_cast<size_t>(d)] != vsh_table_entry(k, d)
                || t[static_cast<size_t>(table_rows + k + 256) * table_cols + static_cast<size_t>(d)] != vsh_table_entry(k, d + 128))
                throw Error(path, "the paper768 tables disagree with vsh_table_entry");
    const RgbImage f = table_image(t.data());
    const RgbImage g = table_image(t.data() + static_cast<size_t>(table_rows) * table_cols);

    const uint32_t left = 64, top = 56, gap = 96, bottom = 96, right = 24;
    const std::array<uint8_t, 3> bg{24, 24, 24}, ink{230, 230, 230}, tick{160, 160, 160};
    RgbImage fig(left + 2 * table_cols + gap + right, top + table_rows + bottom, bg);
    bool text = true;
    for (int panel = 0; panel < 2; ++panel) {
        const uint32_t x0 = left + static_cast<uint32_t>(panel) * (table_cols + gap);
        paste(fig, panel == 0 ? f : g, x0, top);
        text = draw_text(fig, static_cast<int>(x0), 8, panel == 0 ? "F(dphi, dtheta)" : "G(sphi, dtheta)", 18, ink) && text;
        draw_text(fig, static_cast<int>(x0), 30,
                  panel == 0 ? "= 1/2 cos(dphi) (1 + cos dtheta)" : "= 1/2 cos(sphi) (1 - cos dtheta)", 13, ink);
        // delta-theta ticks along the bottom: 0, pi, 2 pi
        const char *tlabels[3] = {"0", "pi", "2pi"};
        const uint32_t tcols[3] = {0, 128, 255};
        for (int i = 0; i < 3; ++i) {
            vline(fig, x0 + tcols[i], top + table_rows, top + table_rows + 6, tick);
            draw_text(fig, static_cast<int>(x0 + tcols[i]) - (i == 0 ? 0 : i == 1 ? 6 : 22), static_cast<int>(top + table_rows + 8),
                      tlabels[i], 13, ink);
        }
        draw_text(fig, static_cast<int>(x0) + 40, static_cast<int>(top + table_rows + 28), "dtheta = thetaL - thetaN", 13, ink);
        // phi ticks along the left: -pi, 0, pi, 2 pi at rows 0, 256, 512, 767
        const char *plabels[4] = {"-pi", "0", "pi", "2pi"};
        const uint32_t prows[4] = {0, 256, 512, 767};
        for (int i = 0; i < 4; ++i) {
            hline(fig, x0 - 6, x0, top + prows[i], tick);
            draw_text(fig, static_cast<int>(x0) - 36, static_cast<int>(top + prows[i]) - 7, plabels[i], 13, ink);
        }
    }
    draw_text(fig, static_cast<int>(left), static_cast<int>(top + table_rows + 48),
              "rows: dphi = phiL - phiN (F), sphi = phiL + phiN (G), -pi at the top .. 2pi at the bottom", 12, ink);
    // the grey scale: -1 black .. +1 white
    const uint32_t bar_x = left + 28, bar_y = top + table_rows + 68;
    for (uint32_t x = 0; x < 256; ++x)
        for (uint32_t y = 0; y < 12; ++y) {
            uint8_t *p = fig.at(bar_x + x, bar_y + y);
            p[0] = p[1] = p[2] = static_cast<uint8_t>(x);
        }
    draw_text(fig, static_cast<int>(left), static_cast<int>(bar_y) - 1, "-1", 12, ink);
    draw_text(fig, static_cast<int>(bar_x) + 262, static_cast<int>(bar_y) - 1, "+1  (Q1.14 entries / 16384)", 12, ink);
    write_png(fig, path);
    out << "fig. 3: " << path << ": F and G (paper768, " << VSH_PAPER768_BYTES << " bytes), " << table_cols
        << " delta-theta columns by " << table_rows << " phi rows each" << (text ? "" : " (no font found: unlabelled)")
        << "\n";
}

bool sphere_figure_passes(const ImageDiff &d) { return d.within2_percent() >= 99.0 && d.psnr >= 40.0; }

bool write_figures(const FigureSet &set, std::ostream &out)
{
    std::error_code ec;
    std::filesystem::create_directories(set.out_dir, ec);
    if (ec)
        throw Error(set.out_dir.string(), "cannot create the output folder: " + ec.message());
    auto path = [&](const std::string &name) { return (set.out_dir / name).string(); };

    out << "== the paper's figures, in " << set.out_dir.string() << "\n";
    progress("fig. 3: the F and G tables");
    write_tables_figure(path("fig3_tables.png"), out);

    // Fig. 5: the 128^3 sphere, traditional (exact float normals) left, table method right.
    progress("fig. 5: the sphere, trad and table");
    RenderSettings s;
    s.view = parse_view("down", "", "value");
    s.light = resolve_light("-0.5,0.5,0.7", s.view);
    s.width = s.height = 384;
    s.progress = set.progress;
    Volume sphere = make_sphere();
    RenderScene sphere_scene = make_render_scene(sphere, "value");
    RenderInput sphere_in(std::move(sphere), sphere_scene);
    s.method = RenderMethod::trad;
    const RenderResult trad = render_volume(sphere_in, s);
    s.method = RenderMethod::quarter;
    const RenderResult table = render_volume(sphere_in, s);
    const ImageDiff d = compare_images(trad.image, table.image, path("fig5_sphere.png"));
    write_png(side_by_side({&trad.image, &table.image},
                           {"traditional: exact float normals", "proposed: F + G tables (quarter)"}),
              path("fig5_sphere.png"));
    const int gain = 32;
    const RgbImage heat = heat_map(trad.image, table.image, gain);
    RgbImage legend = heat_legend(heat.width, 12);
    RgbImage heat_panel(heat.width, heat.height + 34, {32, 32, 32});
    paste(heat_panel, heat, 0, 0);
    paste(heat_panel, legend, 0, heat.height + 4);
    draw_text(heat_panel, 2, static_cast<int>(heat.height) + 18, "0", 12);
    draw_text(heat_panel, static_cast<int>(heat.width) - 70, static_cast<int>(heat.height) + 18,
              fixed(255.0 / gain, 1) + " levels", 12);
    write_png(side_by_side({&heat_panel}, {"|trad - table| x " + std::to_string(gain)}), path("fig5_sphere_difference.png"));
    const bool pass = sphere_figure_passes(d);
    out << "fig. 5: " << path("fig5_sphere.png") << ": sphere " << trad.image.width << "x" << trad.image.height
        << " per panel, light codes phi " << int(s.light.light.phi) << ", theta " << int(s.light.light.theta) << "\n";
    out << "   " << diff_line("trad vs table", d) << "\n";
    out << "   check: within 2 levels on >= 99% of the pixels and PSNR >= 40 dB: " << (pass ? "yes" : "NO") << "\n";
    out << "   difference heat map: " << path("fig5_sphere_difference.png") << "\n";

    // Fig. 6: the CT head with the table method (spacing 1:1:2), else the phantom.
    const std::filesystem::path ct = cthead_path(shared_dir(set.shared_dir));
    const bool have_ct = std::filesystem::exists(ct, ec);
    progress(have_ct ? "fig. 6: the CT head, table method" : "fig. 6: no CT head; the phantom, table method");
    Volume head = have_ct ? read_cthead(ct) : make_phantom();
    RenderScene head_scene = make_render_scene(head, "cthead");
    RenderInput head_in(std::move(head), head_scene);
    RenderSettings h;
    h.view = parse_view("oblique", "", "cthead");
    h.light = resolve_light("auto", h.view);
    h.width = h.height = 512;
    h.progress = set.progress;
    h.method = RenderMethod::quarter;
    const RenderResult head_table = render_volume(head_in, h);
    const std::string fig6 = path(have_ct ? "fig6_cthead.png" : "fig6_phantom.png");
    write_png(head_table.image, fig6);
    h.method = RenderMethod::trad;
    const RenderResult head_trad = render_volume(head_in, h);
    const ImageDiff hd = compare_images(head_trad.image, head_table.image, fig6);
    out << "fig. 6: " << fig6 << ": " << (have_ct ? "CT head (" + ct.string() + ")" : std::string("phantom (CT head not found)"))
        << ", 256x256x113, spacing 1:1:2, table method (quarter tables through a shading plan), oblique view, "
        << head_table.stats.samples << " samples, " << fixed(head_table.seconds, 3) << " s\n";
    out << "   " << diff_line("the same view with trad", hd) << "\n\n";
    out.flush();
    return pass;
}

} // namespace vsh
