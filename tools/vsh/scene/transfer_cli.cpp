// transfer_cli.cpp - the transfer-function flags' parsers, the colour maps, and their application through transfer.h.
#include "scene/transfer_cli.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "base/error.hpp"
#include "base/fixed_point.hpp"
#include "base/parse.hpp"
#include "base/text_table.hpp"

namespace vsh {
namespace {

// Values a ramp point may have: transfer.h's range, the union of the four scalar types'.
constexpr double lowest_value = VSH_TF_VALUE_MIN, highest_value = VSH_TF_VALUE_MAX;

// A finite decimal number making up all of `s`.
bool number(const std::string &s, double &out)
{
    if (s.empty() || std::isspace(static_cast<unsigned char>(s[0])))
        return false;
    errno = 0;
    char *end = nullptr;
    out = std::strtod(s.c_str(), &end);
    return end == s.c_str() + s.size() && errno == 0 && std::isfinite(out);
}

// "V:X" -> the value, with the text after the colon; checks the value.
double point_value(const std::string &item, const std::string &text, const std::string &subject, std::string &rest,
                   const char *example)
{
    const size_t colon = item.find(':');
    if (item.empty() || colon == std::string::npos)
        throw Error(subject, "expected points like " + std::string(example) + ", got '" + text + "'");
    double v = 0;
    if (!number(item.substr(0, colon), v))
        throw Error(subject, "'" + item.substr(0, colon) + "' is not a number (in '" + text + "')");
    if (v < lowest_value || v > highest_value)
        throw Error(subject, "value " + item.substr(0, colon) + " is outside " + std::to_string(VSH_TF_VALUE_MIN) + " .. "
                                 + std::to_string(VSH_TF_VALUE_MAX));
    rest = item.substr(colon + 1);
    return v;
}

void check_count_and_order(const std::vector<double> &values, const std::string &text, const std::string &subject)
{
    if (values.size() > VSH_TF_MAX_POINTS)
        throw Error(subject, "at most " + std::to_string(VSH_TF_MAX_POINTS) + " points, got " + std::to_string(values.size()));
    for (size_t i = 1; i < values.size(); ++i)
        if (values[i] < values[i - 1])
            throw Error(subject, "values must be in increasing order (equal values make a step), got '" + text + "'");
}

int hex_digit(char c)
{
    if (c >= '0' && c <= '9')
        return c - '0';
    if (c >= 'a' && c <= 'f')
        return c - 'a' + 10;
    if (c >= 'A' && c <= 'F')
        return c - 'A' + 10;
    return -1;
}

struct NamedMap {
    const char *name;
    std::vector<std::pair<double, std::array<uint8_t, 3>>> points; // position 0 .. 1, colour
};

// A few control points each, written for this tool: a grey ramp; bone (grey with a blue-white
// cast, as the classic map); hot (black, red, yellow, white); viridis-like (dark violet, blue,
// teal, green, yellow).
const std::vector<NamedMap> &maps()
{
    static const std::vector<NamedMap> m = {
        {"gray", {{0.0, {0, 0, 0}}, {1.0, {255, 255, 255}}}},
        {"bone", {{0.0, {0, 0, 0}}, {0.375, {84, 84, 116}}, {0.75, {169, 200, 200}}, {1.0, {255, 255, 255}}}},
        {"hot", {{0.0, {10, 0, 0}}, {0.375, {255, 0, 0}}, {0.75, {255, 255, 0}}, {1.0, {255, 255, 255}}}},
        {"viridis", {{0.0, {68, 1, 84}}, {0.25, {59, 82, 139}}, {0.5, {33, 145, 140}}, {0.75, {94, 201, 98}}, {1.0, {253, 231, 37}}}},
    };
    return m;
}

int32_t tf_value(double v) { return static_cast<int32_t>(std::clamp(std::lround(v), long(VSH_TF_VALUE_MIN), long(VSH_TF_VALUE_MAX))); }

std::string ramp_text(const std::vector<RampPoint> &r)
{
    std::string s;
    for (const RampPoint &p : r)
        s += (s.empty() ? "" : ",") + fixed(p.value, 1) + ":" + fixed(p.level, 3);
    return s;
}

// The gradient ramp as plan.h takes it: magnitude codes lo < hi and the alpha factor at hi.
struct CodeRamp {
    uint8_t lo = 0, hi = 0;
    double factor = 1.0;
};

// LO:0,HI:A with A above 0: plan.h's own one-segment ramp (each material's mag_lo, mag_hi).
bool one_segment(const std::vector<RampPoint> &g) { return g.size() == 2 && g[0].level == 0.0 && g[1].level > 0.0; }

CodeRamp code_ramp(const std::vector<RampPoint> &g, uint8_t mag_shift)
{
    const std::string subject = "--gradient-opacity";
    const double unit = std::ldexp(1.0, mag_shift);
    const long lo = std::lround(g[0].value / unit), hi = std::lround(g[1].value / unit);
    if (lo < 0 || hi > 255 || lo >= hi)
        throw Error(subject, "LO and HI must be 0 .. " + fixed(255 * unit, 0) + " (value units per voxel) and at least "
                             + fixed(unit, 0) + " apart (one magnitude code, mag_shift " + std::to_string(mag_shift)
                             + "), got " + ramp_text(g));
    CodeRamp c;
    c.lo = static_cast<uint8_t>(lo);
    c.hi = static_cast<uint8_t>(hi);
    c.factor = g[1].level;
    return c;
}

// Any other ramp: its points as magnitude codes round(M / 2^mag_shift), levels UQ1.15, for
// transfer.h's vsh_tf_opacity_table (two points on one code make a step).
std::vector<vsh_tf_point> code_points(const std::vector<RampPoint> &g, uint8_t mag_shift)
{
    const double unit = std::ldexp(1.0, mag_shift);
    std::vector<vsh_tf_point> out;
    for (const RampPoint &p : g) {
        const long code = std::lround(p.value / unit);
        if (code < 0 || code > 255)
            throw Error("--gradient-opacity", "magnitudes must be 0 .. " + fixed(255 * unit, 0)
                                                  + " value units per voxel (magnitude codes 0 .. 255, mag_shift "
                                                  + std::to_string(mag_shift) + "), got " + ramp_text(g));
        out.push_back({static_cast<int32_t>(code), to_uq15(p.level)});
    }
    return out;
}

} // namespace

bool TransferText::empty() const
{
    return opacity.empty() && gradient_opacity.empty() && colour.empty() && colormap.empty() && window.empty();
}

std::vector<RampPoint> parse_opacity_ramp(const std::string &text, const std::string &subject)
{
    std::vector<RampPoint> out;
    std::vector<double> values;
    for (const std::string &item : split_list(text, ',')) {
        std::string rest;
        RampPoint p;
        p.value = point_value(item, text, subject, rest, "-500:0,300:1");
        if (!number(rest, p.level))
            throw Error(subject, "alpha '" + rest + "' is not a number (in '" + text + "')");
        if (p.level < 0.0 || p.level > 1.0)
            throw Error(subject, "alpha must be 0 .. 1, got " + rest);
        out.push_back(p);
        values.push_back(p.value);
    }
    check_count_and_order(values, text, subject);
    return out;
}

std::vector<ColourPoint> parse_colour_ramp(const std::string &text, const std::string &subject)
{
    std::vector<ColourPoint> out;
    std::vector<double> values;
    for (const std::string &item : split_list(text, ',')) {
        std::string rest;
        ColourPoint p;
        p.value = point_value(item, text, subject, rest, "0:#000000,255:#FFE0C0");
        if (rest.size() != 7 || rest[0] != '#')
            throw Error(subject, "colour '" + rest + "' is not #RRGGBB (in '" + text + "')");
        for (int c = 0; c < 3; ++c) {
            const int hi = hex_digit(rest[1 + 2 * c]), lo = hex_digit(rest[2 + 2 * c]);
            if (hi < 0 || lo < 0)
                throw Error(subject, "colour '" + rest + "' is not #RRGGBB (hex digits 0-9, A-F)");
            p.rgb[c] = static_cast<uint8_t>(hi * 16 + lo);
        }
        out.push_back(p);
        values.push_back(p.value);
    }
    check_count_and_order(values, text, subject);
    return out;
}

std::array<double, 2> parse_window(const std::string &text, const std::string &subject)
{
    const auto parts = split_list(text, ',');
    std::array<double, 2> w{};
    if (parts.size() != 2)
        throw Error(subject, "expected CENTRE,WIDTH like 40,400, got '" + text + "'");
    for (size_t i = 0; i < 2; ++i)
        if (!number(parts[i], w[i]))
            throw Error(subject, "'" + parts[i] + "' is not a number (in '" + text + "')");
    if (!(w[1] > 0.0))
        throw Error(subject, "the width must be above 0, got " + parts[1]);
    if (w[0] < lowest_value || w[0] > highest_value || w[1] > highest_value - lowest_value)
        throw Error(subject, "centre and width must lie within the values " + std::to_string(VSH_TF_VALUE_MIN) + " .. "
                                 + std::to_string(VSH_TF_VALUE_MAX) + ", got '" + text + "'");
    return w;
}

TransferSpec parse_transfer(const TransferText &t)
{
    TransferSpec s;
    if (!t.opacity.empty())
        s.opacity = parse_opacity_ramp(t.opacity, t.opacity_subject);
    if (!t.gradient_opacity.empty())
        s.gradient = parse_opacity_ramp(t.gradient_opacity, t.gradient_subject);
    if (!t.colour.empty())
        s.colour = parse_colour_ramp(t.colour, t.colour_subject);
    if (!t.colormap.empty()) {
        const auto &n = colormap_names();
        if (std::find(n.begin(), n.end(), t.colormap) == n.end())
            throw Error(t.colormap_subject, "unknown colour map '" + t.colormap + "' (known: gray, bone, hot, viridis)");
        s.colormap = t.colormap;
    }
    if (!t.window.empty())
        s.window = parse_window(t.window, t.window_subject);
    if (!s.colour.empty() && !s.colormap.empty())
        throw Error(t.colormap_subject, "give a colour ramp (" + t.colour_subject + ") or a colour map, not both");
    if ((!s.colour.empty() || !s.colormap.empty()) && s.opacity.empty() && !s.window)
        throw Error(s.colour.empty() ? t.colormap_subject : t.colour_subject,
                    "needs " + t.opacity_subject + " or " + t.window_subject + " to say which values are visible");
    return s;
}

const std::vector<std::string> &colormap_names()
{
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const NamedMap &m : maps())
            n.push_back(m.name);
        return n;
    }();
    return names;
}

std::vector<ColourPoint> colormap_over(const std::string &name, double lo, double hi)
{
    for (const NamedMap &m : maps())
        if (name == m.name) {
            std::vector<ColourPoint> out;
            for (const auto &p : m.points)
                out.push_back({lo + p.first * (hi - lo), p.second});
            return out;
        }
    throw Error("--colormap", "unknown colour map '" + name + "'");
}

void apply_transfer(RenderScene &scene, vsh_scalar type, const TransferSpec &spec)
{
    if (spec.classifies()) {
        std::vector<RampPoint> opacity = spec.opacity;
        std::string how = "--opacity " + ramp_text(opacity);
        if (opacity.empty()) {
            const double c = (*spec.window)[0], half = (*spec.window)[1] / 2.0;
            opacity = {{c - half, 0.0}, {c + half, 1.0}};
            how = "--window " + fixed(c, 1) + "," + fixed(2 * half, 1) + ": opacity " + ramp_text(opacity);
        }
        std::vector<ColourPoint> colour = spec.colour;
        if (!spec.colormap.empty()) {
            double lo = spec.window ? (*spec.window)[0] - (*spec.window)[1] / 2.0 : opacity.front().value;
            double hi = spec.window ? (*spec.window)[0] + (*spec.window)[1] / 2.0 : opacity.back().value;
            if (hi - lo < 1.0)
                hi = lo + 1.0;
            colour = colormap_over(spec.colormap, lo, hi);
            how += ", colour map " + spec.colormap + " over " + fixed(lo, 1) + " .. " + fixed(hi, 1);
        } else if (!colour.empty()) {
            how += ", colour ramp of " + std::to_string(colour.size()) + " points";
        } else {
            how += ", white";
        }
        std::vector<vsh_tf_point> op;
        for (const RampPoint &p : opacity)
            op.push_back({tf_value(p.value), to_uq15(p.level)});
        std::vector<vsh_tf_colour_point> col;
        for (const ColourPoint &p : colour)
            col.push_back({tf_value(p.value), p.rgb[0], p.rgb[1], p.rgb[2]});
        scene.classify_shift = 0;
        scene.classify.assign(vsh::size_of(vsh_classify_map_length, "vsh_classify_map_length", type, 0), 0);
        std::vector<vsh_tf_class> classes(VSH_MAX_MATERIALS);
        const vsh_status st = vsh_tf_classify(op.data(), uint32_t(op.size()), col.empty() ? nullptr : col.data(),
                                              uint32_t(col.size()), type, 0, scene.classify.data(), scene.classify.size(),
                                              classes.data(), uint32_t(classes.size()));
        if (st != VSH_OK)
            throw Error(spec.opacity.empty() ? "--window" : "--opacity",
                        std::string("the library refused the ramp: ") + vsh_status_name(st));
        scene.materials.clear();
        for (const vsh_tf_class &c : classes) {
            RenderMaterial m;
            m.name = "value " + std::to_string(c.value);
            m.ka = 0.15;
            m.kd = 0.85;
            m.r = c.r;
            m.g = c.g;
            m.b = c.b;
            m.a = c.a;
            scene.materials.push_back(m);
        }
        scene.classification = "transfer function: " + how + "; " + std::to_string(classes.size())
                             + " materials (one per bin of the values between the ramps' first and last points)";
    }
    if (!spec.gradient.empty() && !one_segment(spec.gradient)) {
        const std::vector<vsh_tf_point> points = code_points(spec.gradient, scene.mag_shift);
        std::vector<uint8_t> alpha;
        for (RenderMaterial &m : scene.materials) {
            alpha.push_back(m.a);
            m.mag_lo = m.mag_hi = 0;
        }
        const uint32_t n = uint32_t(alpha.size());
        scene.gradient_table.assign(vsh::size_of(vsh_tf_opacity_table_size, "vsh_tf_opacity_table_size", n), 0);
        const vsh_status st = vsh_tf_opacity_table(alpha.data(), n, points.data(), uint32_t(points.size()),
                                                   scene.gradient_table.data(), scene.gradient_table.size());
        if (st != VSH_OK)
            throw Error("--gradient-opacity", std::string("the library refused the ramp: ") + vsh_status_name(st));
        std::string codes;
        for (const vsh_tf_point &p : points)
            codes += (codes.empty() ? "" : ",") + std::to_string(p.value) + ":" + fixed(p.level / double(VSH_UQ15_ONE), 3);
        scene.classification += "; gradient opacity piecewise linear over magnitude codes " + codes;
    } else if (!spec.gradient.empty()) {
        const CodeRamp c = code_ramp(spec.gradient, scene.mag_shift);
        for (RenderMaterial &m : scene.materials) {
            m.mag_lo = c.lo;
            m.mag_hi = c.hi;
            m.a = static_cast<uint8_t>(std::lround(m.a * c.factor));
        }
        scene.classification += "; gradient opacity: 0 up to magnitude code " + std::to_string(c.lo) + ", "
                              + fixed(c.factor, 3) + " from " + std::to_string(c.hi);
    }
}

} // namespace vsh
