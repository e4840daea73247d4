// scene_json.cpp - reading a scene file with nlohmann-json: every value checked, every error at its JSON pointer.
#include "scene/scene_json.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>
#include <system_error>

#include <nlohmann/json.hpp>

#include "base/error.hpp"
#include "base/fixed_point.hpp"
#include "base/volume.hpp"
#include "io/nrrd_io.hpp"
#include "scene/transfer_cli.hpp"

namespace vsh {
namespace {

using nlohmann::json;

std::string pointer_token(const std::string &key)
{
    std::string out;
    for (char c : key) {
        if (c == '~')
            out += "~0";
        else if (c == '/')
            out += "~1";
        else
            out += c;
    }
    return out;
}

std::string number_text(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}

const char *kind_of(const json &j)
{
    switch (j.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float: return "a number";
    case json::value_t::string: return "a string";
    case json::value_t::array: return "an array";
    case json::value_t::object: return "an object";
    default: return "something else";
    }
}

// "got 1.5", "got a string ("abc")": the value as written, cut short.
std::string got(const json &j)
{
    std::string text = j.dump();
    if (text.size() > 48)
        text = text.substr(0, 45) + "...";
    if (j.is_number())
        return "got " + text;
    return std::string("got ") + kind_of(j) + " (" + text + ")";
}

// Edit distance, for "did you mean" on unknown keys.
size_t distance(const std::string &a, const std::string &b)
{
    std::vector<size_t> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j)
        row[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        size_t diag = row[0];
        row[0] = i;
        for (size_t j = 1; j <= b.size(); ++j) {
            const size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0u : 1u)});
            diag = up;
        }
    }
    return row[b.size()];
}

class Node {
public:
    Node(const std::string &file, const json &j, std::string pointer) : file_(file), j_(j), ptr_(std::move(pointer)) {}

    [[noreturn]] void fail(const std::string &what) const
    {
        throw Error(file_, (ptr_.empty() ? std::string("(the document)") : ptr_) + ": " + what);
    }

    const std::string &pointer() const { return ptr_; }
    const json &value() const { return j_; }

    // An object whose keys are all among `known`.
    void object(std::initializer_list<const char *> known) const
    {
        if (!j_.is_object())
            fail("must be an object, " + got(j_));
        for (const auto &item : j_.items()) {
            if (std::find_if(known.begin(), known.end(), [&](const char *k) { return item.key() == k; }) != known.end())
                continue;
            std::string list, near;
            size_t nearest = 3; // suggest only within two edits, the closest first
            for (const char *k : known) {
                list += (list.empty() ? "" : ", ") + std::string(k);
                if (const size_t d = distance(item.key(), k); d < nearest) {
                    nearest = d;
                    near = k;
                }
            }
            child(item.key()).fail("unknown key" + (near.empty() ? std::string() : " (did you mean \"" + near + "\"?)")
                                   + "; known here: " + list);
        }
    }
    bool has(const char *key) const { return j_.is_object() && j_.contains(key); }
    Node child(const std::string &key) const { return Node(file_, j_.at(key), ptr_ + "/" + pointer_token(key)); }
    Node at(const char *key) const
    {
        if (!has(key))
            Node(file_, j_, ptr_ + "/" + key).fail("is missing (required)");
        return child(key);
    }
    Node element(size_t i) const { return Node(file_, j_.at(i), ptr_ + "/" + std::to_string(i)); }

    size_t array(size_t min, size_t max) const
    {
        if (!j_.is_array())
            fail("must be an array, " + got(j_));
        if (j_.size() < min || j_.size() > max)
            fail(min == max ? "must have exactly " + std::to_string(min) + " elements, got " + std::to_string(j_.size())
                            : "must have " + std::to_string(min) + " to " + std::to_string(max) + " elements, got "
                                  + std::to_string(j_.size()));
        return j_.size();
    }

    double number() const
    {
        if (!j_.is_number())
            fail("must be a number, " + got(j_));
        const double v = j_.get<double>();
        if (!std::isfinite(v))
            fail("must be a finite number; this one overflows a double");
        return v;
    }
    double number(double lo, double hi) const
    {
        const double v = number();
        if (!(v >= lo && v <= hi))
            fail("must be in [" + number_text(lo) + ", " + number_text(hi) + "], " + got(j_));
        return v;
    }
    int64_t integer(int64_t lo, int64_t hi) const
    {
        const double v = number();
        if (std::floor(v) != v)
            fail("must be a whole number, " + got(j_));
        if (v < double(lo) || v > double(hi))
            fail("must be a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], " + got(j_));
        return j_.is_number_float() ? int64_t(v) : j_.get<int64_t>();
    }
    bool boolean() const
    {
        if (!j_.is_boolean())
            fail("must be true or false, " + got(j_));
        return j_.get<bool>();
    }
    std::string string() const
    {
        if (!j_.is_string())
            fail("must be a string, " + got(j_));
        return j_.get<std::string>();
    }
    std::string choice(std::initializer_list<const char *> options) const
    {
        const std::string s = string();
        std::string list;
        for (const char *o : options) {
            if (s == o)
                return s;
            list += (list.empty() ? "\"" : ", \"") + std::string(o) + "\"";
        }
        fail("must be one of " + list + ", " + got(j_));
    }
    // Three finite numbers, not all zero when `direction`.
    glm::dvec3 vec3(bool direction) const
    {
        array(3, 3);
        glm::dvec3 v;
        for (int a = 0; a < 3; ++a)
            v[a] = element(size_t(a)).number();
        if (direction) {
            if (v == glm::dvec3(0.0))
                fail("must not be the zero vector (it has no direction)");
            if (!std::isfinite(glm::length(v)))
                fail("is too long: its length overflows a double");
            // A length that underflows (subnormal components) normalizes to NaN: no direction either.
            const glm::dvec3 unit = v / glm::length(v);
            if (!(glm::length(v) > 0.0) || !std::isfinite(unit.x) || !std::isfinite(unit.y) || !std::isfinite(unit.z))
                fail("is too short to have a direction (its length underflows a double)");
        }
        return v;
    }

private:
    const std::string &file_;
    const json &j_;
    std::string ptr_;
};

// Scene files nest a few levels; nlohmann's dump() (used in error text) and its destructor
// recurse, so deeper documents are refused before they are parsed: a stack overflow otherwise.
constexpr size_t max_json_depth = 64;

// The deepest array/object nesting of `text`, outside strings; stops counting past the limit.
void check_json_depth(const std::string &text, const std::string &file)
{
    size_t depth = 0, line = 1;
    bool in_string = false, escaped = false;
    for (char c : text) {
        if (c == '\n')
            ++line;
        if (in_string) {
            if (escaped)
                escaped = false;
            else if (c == '\\')
                escaped = true;
            else if (c == '"')
                in_string = false;
            continue;
        }
        if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > max_json_depth)
                throw Error(file, "line " + std::to_string(line) + ": nested more than "
                                      + std::to_string(max_json_depth) + " arrays or objects deep (a scene needs a few)");
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
}

// Parses strictly; a key given twice in one object is an error at its pointer (nlohmann would
// silently keep the last).
json parse_strict(const std::string &text, const std::string &file)
{
    struct Frame {
        bool object;
        std::set<std::string> keys;
        std::string key;
        bool in_member = false; // between a key and the end of its value
        size_t index = 0;
    };
    check_json_depth(text, file);
    std::vector<Frame> stack;
    // Where the parser is: the member or element being read.
    auto pointer = [&] {
        std::string p;
        for (const Frame &f : stack) {
            if (f.object && !f.in_member)
                break;
            p += "/" + (f.object ? pointer_token(f.key) : std::to_string(f.index));
        }
        return p;
    };
    std::string duplicate;
    auto element_done = [&] {
        if (stack.empty())
            return;
        if (stack.back().object)
            stack.back().in_member = false;
        else
            ++stack.back().index;
    };
    const json::parser_callback_t cb = [&](int, json::parse_event_t event, json &parsed) {
        switch (event) {
        case json::parse_event_t::object_start: stack.push_back({true, {}, {}, false, 0}); break;
        case json::parse_event_t::array_start: stack.push_back({false, {}, {}, false, 0}); break;
        case json::parse_event_t::key: {
            Frame &f = stack.back();
            f.key = parsed.get<std::string>();
            f.in_member = true;
            if (!f.keys.insert(f.key).second && duplicate.empty())
                duplicate = pointer();
            break;
        }
        case json::parse_event_t::object_end:
        case json::parse_event_t::array_end:
            stack.pop_back();
            element_done();
            break;
        case json::parse_event_t::value: element_done(); break;
        }
        return true;
    };
    json doc;
    try {
        doc = json::parse(text, cb);
    } catch (const json::parse_error &e) {
        // "[json.exception.parse_error.101] parse error at line 3, column 7: syntax error ..."
        std::string what = e.what();
        if (const size_t at = what.find("parse error"); at != std::string::npos)
            what = what.substr(at);
        const std::string where = pointer();
        throw Error(file, "not valid JSON" + (where.empty() ? std::string() : " (in " + where + ")") + ": " + what);
    } catch (const json::out_of_range &e) {
        // "[json.exception.out_of_range.406] number overflow parsing '1e999'": the value being read
        std::string what = e.what();
        if (const size_t at = what.find("number overflow"); at != std::string::npos)
            what = what.substr(at);
        throw Error(file, (stack.empty() ? std::string("(the document)") : pointer())
                              + ": must be a finite number; " + what + " overflows a double");
    }
    if (!duplicate.empty())
        throw Error(file, duplicate + ": key given twice in one object");
    return doc;
}

std::array<int32_t, 3> integer_direction(const glm::dvec3 &unit)
{
    // A million steps per unit, as the demo's light: well inside the encoder's +-2^24.
    return {int32_t(std::lround(unit.x * 1e6)), int32_t(std::lround(unit.y * 1e6)), int32_t(std::lround(unit.z * 1e6))};
}

uint32_t scalar_bits(vsh_scalar type) { return uint32_t(scalar_bytes(type) * 8); }

void read_volume(const Node &n, const std::filesystem::path &file, SceneVolume &v)
{
    n.object({"builtin", "path", "format", "dims", "type", "endian", "aspect"});
    if (n.has("builtin")) {
        for (const char *k : {"path", "format", "dims", "type", "endian", "aspect"})
            if (n.has(k))
                n.child(k).fail("not allowed with \"builtin\" (a built-in volume has its own size, type and spacing)");
        v.builtin = n.child("builtin").choice({"sphere", "phantom", "cthead"});
        v.name = v.builtin;
        if (v.builtin == "sphere") {
            v.dims = {128, 128, 128};
            v.type = VSH_SCALAR_U8;
        } else {
            v.dims = {256, 256, 113};
            v.type = VSH_SCALAR_S16;
            v.aspect = {1.0, 1.0, 2.0};
            v.endian = v.builtin == "cthead" ? ByteOrder::big : native_byte_order();
        }
        return;
    }
    const Node p = n.at("path");
    const std::string text = p.string();
    if (text.empty())
        p.fail("must name a file, got an empty string");
    v.path = text;
    if (v.path.is_relative())
        v.path = file.parent_path() / v.path;
    v.name = v.path.stem().string();
    std::string ext = v.path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    v.nrrd = n.has("format") ? n.child("format").choice({"raw", "nrrd"}) == "nrrd" : (ext == ".nrrd" || ext == ".nhdr");
    if (v.nrrd) {
        for (const char *k : {"dims", "type", "endian", "aspect"})
            if (n.has(k))
                n.child(k).fail("not allowed for an NRRD file (its header gives the size, type, byte order and spacing)");
        std::error_code ec;
        if (!std::filesystem::is_regular_file(v.path, ec))
            p.fail("must name a regular file, and " + v.path.string() + " is not one");
        const NrrdInfo h = read_nrrd_info(v.path.string());
        v.dims = h.dims;
        v.type = h.type;
        v.aspect = h.aspect;
        return;
    }
    const Node d = n.at("dims");
    d.array(3, 3);
    for (size_t a = 0; a < 3; ++a)
        v.dims[a] = uint32_t(d.element(a).integer(1, 65535));
    const std::string type = n.at("type").choice({"u8", "s8", "u16", "s16"});
    v.type = type == "u8" ? VSH_SCALAR_U8 : type == "s8" ? VSH_SCALAR_S8 : type == "u16" ? VSH_SCALAR_U16 : VSH_SCALAR_S16;
    if (n.has("endian"))
        v.endian = n.child("endian").choice({"little", "big"}) == "big" ? ByteOrder::big : ByteOrder::little;
    if (n.has("aspect")) {
        const Node a = n.child("aspect");
        const glm::dvec3 s = a.vec3(false);
        for (int i = 0; i < 3; ++i)
            if (!(s[i] > 0.0))
                a.element(size_t(i)).fail("must be a positive spacing, " + got(a.element(size_t(i)).value()));
        v.aspect = {s.x, s.y, s.z};
    }
}

void read_materials(const Node &n, SceneFile &s)
{
    const size_t count = n.array(1, VSH_MAX_MATERIALS);
    for (size_t i = 0; i < count; ++i) {
        const Node m = n.element(i);
        m.object({"name", "ka", "kd", "ks", "shininess", "colour", "alpha", "mag_lo", "mag_hi"});
        vsh_scene_material out{};
        out.ka = to_uq15(m.at("ka").number(0.0, 1.0));
        out.kd = to_uq15(m.at("kd").number(0.0, 1.0));
        out.ks = m.has("ks") ? to_uq15(m.child("ks").number(0.0, 1.0)) : 0;
        out.shininess = m.has("shininess") ? uint8_t(m.child("shininess").integer(1, 255)) : 1;
        const Node c = m.at("colour");
        c.array(3, 3);
        out.r = uint8_t(c.element(0).integer(0, 255));
        out.g = uint8_t(c.element(1).integer(0, 255));
        out.b = uint8_t(c.element(2).integer(0, 255));
        out.a = m.has("alpha") ? uint8_t(m.child("alpha").integer(0, 255)) : 255;
        out.mag_lo = m.has("mag_lo") ? uint8_t(m.child("mag_lo").integer(0, 255)) : 0;
        out.mag_hi = m.has("mag_hi") ? uint8_t(m.child("mag_hi").integer(0, 255)) : 0;
        if (out.mag_lo > out.mag_hi)
            m.child("mag_lo").fail("must not exceed mag_hi (" + std::to_string(out.mag_hi) + "), got "
                                   + std::to_string(out.mag_lo));
        s.material_names.push_back(m.has("name") ? m.child("name").string() : "material " + std::to_string(i));
        s.materials.push_back(out);
    }
}

void read_classification(const Node &n, SceneFile &s)
{
    n.object({"classify_shift", "mag_shift", "ranges", "default"});
    const vsh_scalar type = s.volume.type;
    const uint32_t bits = scalar_bits(type);
    const uint32_t fallback = bits == 16 ? 4u : 0u;
    s.classify_shift = n.has("classify_shift") ? uint32_t(n.child("classify_shift").integer(0, bits)) : fallback;
    s.mag_shift = n.has("mag_shift") ? uint8_t(n.child("mag_shift").integer(0, VSH_MAG_SHIFT_MAX)) : uint8_t(fallback);
    const int64_t last_material = int64_t(s.materials.size()) - 1;
    auto material_index = [&](const Node &m) {
        const double v = m.number();
        if (std::floor(v) != v || v < 0 || v > double(last_material))
            m.fail("must name one of the " + std::to_string(s.materials.size()) + " materials (0 .. "
                   + std::to_string(last_material) + "), " + got(m.value()));
        return uint32_t(v);
    };
    s.default_material = n.has("default") ? material_index(n.child("default")) : 0u;
    if (!n.has("ranges"))
        return;
    const Node r = n.child("ranges");
    const size_t count = r.array(0, 65536);
    const int64_t lo = scalar_min(type), hi = scalar_max(type);
    const int64_t bin = int64_t(1) << s.classify_shift;
    const std::string bin_text = std::to_string(bin) + " values (classify_shift " + std::to_string(s.classify_shift) + ")";
    for (size_t i = 0; i < count; ++i) {
        const Node e = r.element(i);
        e.object({"from", "to", "material"});
        ClassRange c;
        const Node from = e.at("from"), to = e.at("to");
        c.from = int32_t(from.integer(lo, hi));
        c.to = int32_t(to.integer(lo, hi));
        c.material = material_index(e.at("material"));
        if (c.to < c.from)
            to.fail("must not be below \"from\" (" + std::to_string(c.from) + "), got " + std::to_string(c.to));
        const int64_t start = c.from - lo, end = int64_t(c.to) - lo + 1;
        if (start % bin != 0)
            from.fail("must start a bin of " + bin_text + ": the map classifies them together; use "
                      + std::to_string(lo + start / bin * bin) + " or " + std::to_string(lo + (start / bin + 1) * bin));
        if (end % bin != 0)
            to.fail("must end a bin of " + bin_text + ": the map classifies them together; use "
                    + std::to_string(lo + end / bin * bin - 1) + " or " + std::to_string(lo + (end / bin + 1) * bin - 1));
        for (size_t k = 0; k < s.ranges.size(); ++k)
            if (c.from <= s.ranges[k].to && s.ranges[k].from <= c.to)
                from.fail("range " + std::to_string(c.from) + " .. " + std::to_string(c.to) + " overlaps "
                          + r.pointer() + "/" + std::to_string(k) + " (" + std::to_string(s.ranges[k].from) + " .. "
                          + std::to_string(s.ranges[k].to) + ")");
        s.ranges.push_back(c);
    }
}

void read_lights(const Node &n, SceneFile &s)
{
    const size_t count = n.array(0, VSH_PLAN_MAX_LIGHTS);
    for (size_t i = 0; i < count; ++i) {
        const Node l = n.element(i);
        l.object({"direction", "colour", "intensity"});
        const glm::dvec3 d = glm::normalize(l.at("direction").vec3(true));
        std::array<double, 3> colour{1.0, 1.0, 1.0};
        if (l.has("colour")) {
            const Node c = l.child("colour");
            c.array(3, 3);
            for (size_t a = 0; a < 3; ++a)
                colour[a] = c.element(a).number(0.0, 1.0);
        }
        const double intensity = l.has("intensity") ? l.child("intensity").number(0.0, 1.0) : 1.0;
        s.light_directions.push_back(d);
        s.lights.push_back(scene_light(d, colour, intensity));
    }
}

// The half vector L + V of a light, on the library's Q1.14 grid vectors, is zero exactly when the
// light shines along the view: then no highlight is defined and vsh_plan_build refuses the scene.
void check_half_vectors(const Node &root, const SceneFile &s)
{
    const bool specular = (s.effects & VSH_EFFECT_SPECULAR)
                       && std::any_of(s.materials.begin(), s.materials.end(), [](const vsh_scene_material &m) { return m.ks > 0; });
    if (!specular)
        return;
    vsh_light eye;
    int16_t e[3];
    check(vsh_light_from_vector(-s.view[0], -s.view[1], -s.view[2], &eye), "vsh_light_from_vector", "the view");
    check(vsh_light_vector_q14(&eye, e), "vsh_light_vector_q14", "the view");
    for (size_t i = 0; i < s.lights.size(); ++i) {
        vsh_light code;
        int16_t q[3];
        const int32_t *d = s.lights[i].dir;
        check(vsh_light_from_vector(d[0], d[1], d[2], &code), "vsh_light_from_vector", "a light");
        check(vsh_light_vector_q14(&code, q), "vsh_light_vector_q14", "a light");
        if (q[0] + e[0] == 0 && q[1] + e[1] == 0 && q[2] + e[2] == 0)
            root.child("lights").element(i).child("direction").fail(
                "shines along the view (from the eye into the volume): the half vector L + V is zero, so no "
                "highlight is defined; turn the light or the view, or switch specular off");
    }
}

} // namespace

vsh_scene_light scene_light(const glm::dvec3 &direction, const std::array<double, 3> &colour, double intensity)
{
    vsh_scene_light l{};
    const std::array<int32_t, 3> d = integer_direction(glm::normalize(direction));
    for (int a = 0; a < 3; ++a) {
        l.dir[a] = d[size_t(a)];
        l.colour[a] = to_uq15(colour[size_t(a)]);
    }
    l.intensity = to_uq15(intensity);
    return l;
}

uint32_t SceneFile::material_of(int32_t value) const
{
    for (const ClassRange &r : ranges)
        if (value >= r.from && value <= r.to)
            return r.material;
    return default_material;
}

std::vector<uint8_t> SceneFile::classify_map() const
{
    size_t entries = 0;
    if (vsh_classify_map_length(volume.type, classify_shift, &entries) != VSH_OK)
        throw Error(file.string(), "/classification/classify_shift: vsh_classify_map_length gives no map for "
                                       + std::string(scalar_name(volume.type)) + " and shift "
                                       + std::to_string(classify_shift));
    std::vector<uint8_t> map(entries);
    const int32_t lowest = scalar_min(volume.type);
    for (size_t i = 0; i < entries; ++i)
        map[i] = uint8_t(material_of(lowest + int32_t(i << classify_shift)));
    return map;
}

// "transfer": the flags' strings, each checked by the flags' own parser (transfer_cli.hpp).
void read_transfer(const Node &n, SceneFile &s)
{
    n.object({"opacity", "gradient_opacity", "color", "colormap", "window"});
    TransferText &t = s.transfer;
    const std::pair<const char *, std::pair<std::string *, std::string *>> keys[] = {
        {"opacity", {&t.opacity, &t.opacity_subject}},
        {"gradient_opacity", {&t.gradient_opacity, &t.gradient_subject}},
        {"color", {&t.colour, &t.colour_subject}},
        {"colormap", {&t.colormap, &t.colormap_subject}},
        {"window", {&t.window, &t.window_subject}}};
    for (const auto &[key, field] : keys) {
        *field.second = s.file.string() + ": " + n.pointer() + "/" + key;
        if (n.has(key)) {
            *field.first = n.child(key).string();
            if (field.first->empty())
                n.child(key).fail("must not be empty");
        }
    }
    (void)parse_transfer(t); // every error now, naming the file and key
}

SceneFile parse_scene(const std::string &text, const std::filesystem::path &file)
{
    const std::string name = file.string();
    const json doc = parse_strict(text, name);
    const Node root(name, doc, "");
    root.object({"description", "name", "volume", "classification", "materials", "lights", "view", "ambient", "sides",
                 "effects", "depth_cue", "layout", "transfer", "gradient_filter", "supersample"});
    SceneFile s;
    s.file = file;
    s.description = root.has("description") ? root.child("description").string() : std::string();
    s.name = root.has("name") ? root.child("name").string() : file.stem().string();
    if (s.name.empty())
        root.child("name").fail("must not be empty");

    read_volume(root.at("volume"), file, s.volume);
    try {
        s.weights = gradient_weights(s.volume.aspect, "aspect");
    } catch (const Error &e) {
        const Node v = root.child("volume");
        (v.has("aspect") ? v.child("aspect") : v).fail(std::string("spacing ") + number_text(s.volume.aspect[0]) + ":"
                                                       + number_text(s.volume.aspect[1]) + ":"
                                                       + number_text(s.volume.aspect[2]) + ": " + e.what());
    }
    read_materials(root.at("materials"), s);
    read_classification(root.at("classification"), s);
    if (root.has("transfer"))
        read_transfer(root.child("transfer"), s);
    if (root.has("gradient_filter"))
        s.gradient_filter = root.child("gradient_filter").choice({"central", "sobel"});
    if (root.has("supersample"))
        s.supersample = uint32_t(root.child("supersample").integer(1, 4));
    if (root.has("lights"))
        read_lights(root.child("lights"), s);
    if (root.has("view")) {
        const std::array<int32_t, 3> v = integer_direction(glm::normalize(root.child("view").vec3(true)));
        s.view = v;
    }
    if (root.has("ambient"))
        s.ambient = to_uq15(root.child("ambient").number(0.0, 1.0));
    if (root.has("sides"))
        s.sides = root.child("sides").choice({"one", "two"}) == "two" ? VSH_TWO_SIDED : VSH_ONE_SIDED;
    if (root.has("effects")) {
        const Node e = root.child("effects");
        e.object({"diffuse", "specular", "opacity", "depth_cue"});
        const std::pair<const char *, uint32_t> bits[] = {{"diffuse", VSH_EFFECT_DIFFUSE},
                                                          {"specular", VSH_EFFECT_SPECULAR},
                                                          {"opacity", VSH_EFFECT_OPACITY},
                                                          {"depth_cue", VSH_EFFECT_DEPTH_CUE}};
        for (const auto &[key, bit] : bits)
            if (e.has(key) && !e.child(key).boolean())
                s.effects &= ~bit;
    }
    if (root.has("depth_cue")) {
        const Node d = root.child("depth_cue");
        d.object({"front", "back"});
        if (d.has("front"))
            s.depth_front = to_uq15(d.child("front").number(0.0, 1.0));
        if (d.has("back"))
            s.depth_back = to_uq15(d.child("back").number(0.0, 1.0));
    }
    if (root.has("layout")) {
        const std::string l = root.child("layout").choice({"paper768", "paper128", "quarter"});
        s.layout = l == "paper768" ? VSH_LAYOUT_PAPER768 : l == "paper128" ? VSH_LAYOUT_PAPER128 : VSH_LAYOUT_QUARTER;
    }
    check_half_vectors(root, s);
    return s;
}

SceneFile read_scene(const std::filesystem::path &file)
{
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
        throw Error(file.string(), "no such scene file");
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw Error(file.string(), "cannot open the scene file");
    std::ostringstream text;
    text << in.rdbuf();
    if (!in && !in.eof())
        throw Error(file.string(), "cannot read the scene file");
    return parse_scene(text.str(), file);
}

std::vector<std::string> effect_names(uint32_t effects)
{
    std::vector<std::string> out{"ambient"};
    if (effects & VSH_EFFECT_DIFFUSE)
        out.push_back("diffuse");
    if (effects & VSH_EFFECT_SPECULAR)
        out.push_back("specular");
    if (effects & VSH_EFFECT_OPACITY)
        out.push_back("opacity");
    if (effects & VSH_EFFECT_DEPTH_CUE)
        out.push_back("depth_cue");
    return out;
}

std::string effects_string(uint32_t effects)
{
    std::string s;
    for (const std::string &e : effect_names(effects))
        s += (s.empty() ? "" : " + ") + e;
    return s;
}

} // namespace vsh
