// cacheprof.cpp - arena placements, the simulator bank behind the trace hook, volume sampling and one traced kernel run.
#include "cachesim/cacheprof.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "base/error.hpp"

extern "C" {
#include "../../../port/vsh_placement.h"
#include "vsh_instrument/tracemem.h"
}

namespace vsh {
namespace {

constexpr uint64_t region_align = VSH_PLACE_ALIGN; // the largest simulated line

uint64_t round_up(uint64_t v, uint64_t a) { return (v + a - 1) / a * a; }

uint32_t log2_floor(uint64_t v)
{
    uint32_t s = 0;
    while ((v >> (s + 1)) != 0)
        ++s;
    return s;
}

// The LUT kernel's table is rebuilt, per light, from tables of this layout (as in vsh demo).
constexpr vsh_layout lut_source_layout = VSH_LAYOUT_QUARTER;

} // namespace

const char *region_name(Region region)
{
    switch (region) {
    case Region::voxels: return "voxels";
    case Region::tables: return "tables";
    case Region::lut: return "lut";
    case Region::folds: return "folds";
    case Region::materials: return "materials";
    case Region::output: return "output";
    case Region::other: return "other";
    }
    return "?";
}

bool is_resident(Region region)
{
    return region == Region::tables || region == Region::lut || region == Region::folds || region == Region::materials;
}

const char *placement_name(Placement placement)
{
    switch (placement) {
    case Placement::naive: return "naive";
    case Placement::aligned: return "aligned";
    case Placement::shipped: return "shipped";
    }
    return "?";
}

Placement parse_placement(const std::string &text, const std::string &option)
{
    if (text == "naive")
        return Placement::naive;
    if (text == "aligned")
        return Placement::aligned;
    if (text == "shipped")
        return Placement::shipped;
    throw Error(option, "unknown placement '" + text + "' (known: naive, aligned, shipped, both)");
}

ArenaLayout::ArenaLayout(Placement placement, const CacheConfig &cache, const RegionBytes &bytes)
{
    const uint64_t way = cache.way_bytes();
    auto size = [&](Region r) { return bytes[index_of(r)]; };
    uint64_t at = 0;
    auto place = [&](Region r) {
        if (size(r) == 0)
            return;
        parts_[index_of(r)].base = at;
        at = round_up(at + size(r), region_align);
    };

    if (placement == Placement::naive) {
        for (Region r : {Region::tables, Region::folds, Region::lut, Region::materials, Region::voxels, Region::output})
            place(r);
        parts_[index_of(Region::other)].base = round_up(at, way) + (uint64_t{1} << 44);
        window_begin_ = 0;
        window_end_ = way;
        description_ = "back to back: tables/LUT @0, materials @" + std::to_string(parts_[index_of(Region::materials)].base)
                     + ", voxels @" + std::to_string(parts_[index_of(Region::voxels)].base) + ", output @"
                     + std::to_string(parts_[index_of(Region::output)].base);
        return;
    }

    // Both coloured placements follow port/vsh_placement.h: the material table just before the
    // tables in set space, the streams in the window the two leave.  aligned: the materials at a
    // way boundary (T = R).  shipped: the R3000 firmware's carving (tools/firmware/demo_main.c,
    // its RAM variant) - the tables at a way boundary, the materials at the next address past
    // them at set offset T - R (vsh_place_materials).
    const uint64_t material_bytes = size(Region::materials);
    // One of tables and LUT is used; quarter's fold table follows its tables (a port keeps it beside them).
    const uint64_t table_bytes = size(Region::folds) ? round_up(size(Region::tables), region_align) + size(Region::folds)
                                                     : size(Region::tables) + size(Region::lut);
    if (material_bytes > 0xffffffc0u || table_bytes > 0xffffffc0u)
        throw Error("cacheprof", "a resident region of " + std::to_string(std::max(material_bytes, table_bytes))
                                     + " B is beyond the placement rule's 32-bit sizes");
    const uint32_t r_bytes = vsh_place_round(static_cast<uint32_t>(material_bytes));
    uint32_t rel_begin = 0, length = 0;
    const bool fits = vsh_place_window(static_cast<uint32_t>(way), static_cast<uint32_t>(material_bytes),
                                       static_cast<uint32_t>(table_bytes), &rel_begin, &length) != 0;
    uint64_t tables_at = 0, footprint_end = 0;
    if (placement == Placement::aligned) {
        for (Region r : {Region::materials, Region::tables, Region::folds, Region::lut})
            place(r);
        tables_at = material_bytes ? r_bytes : 0;
        footprint_end = at;
    } else {
        tables_at = 0;
        for (Region r : {Region::tables, Region::folds, Region::lut})
            place(r);
        Part &m = parts_[index_of(Region::materials)];
        m.base = vsh_place_materials(static_cast<uintptr_t>(at), static_cast<uintptr_t>(tables_at),
                                     static_cast<uint32_t>(material_bytes), static_cast<uint32_t>(way));
        footprint_end = material_bytes ? round_up(m.base + material_bytes, region_align) : at;
    }
    // The window within a way, absolute: it may run past the way's end (a wrap), kept as one range.
    window_begin_ = (tables_at + rel_begin) % way;
    window_end_ = window_begin_ + length;
    const uint64_t half = length / 2;
    const uint32_t chunk_shift = std::max<uint32_t>(log2_floor(half), half >= region_align ? 6u : 2u);
    const uint64_t chunk = uint64_t{1} << chunk_shift;
    const uint32_t stride_shift = log2_floor(way);
    const uint64_t origin = std::max(round_up(footprint_end, way), way);

    Part &voxels = parts_[index_of(Region::voxels)];
    voxels.base = origin + window_begin_;
    voxels.chunk_shift = chunk_shift;
    voxels.stride_shift = stride_shift;
    const uint64_t voxel_chunks = (size(Region::voxels) + chunk - 1) / chunk;
    Part &output = parts_[index_of(Region::output)];
    output.base = origin + voxel_chunks * way + window_begin_ + chunk;
    output.chunk_shift = chunk_shift;
    output.stride_shift = stride_shift;
    const uint64_t output_chunks = (size(Region::output) + chunk - 1) / chunk;
    parts_[index_of(Region::other)].base = origin + (voxel_chunks + output_chunks + 1) * way + (uint64_t{1} << 44);

    const uint64_t footprint = uint64_t{r_bytes} + round_up(table_bytes, region_align);
    const std::string squeezed = fits ? "" : " (resident data does not fit: streams squeezed into the last "
                                                 + std::to_string(vsh_place_min_window(static_cast<uint32_t>(way)))
                                                 + " B" + (placement == Placement::shipped ? " before the materials)" : ")");
    const std::string streams = "streams in [" + std::to_string(window_begin_) + ", " + std::to_string(window_end_)
                              + ") of every " + std::to_string(way) + " B" + squeezed + ", " + std::to_string(chunk)
                              + " B chunks";
    if (placement == Placement::aligned)
        description_ = "materials @0, tables/LUT @" + std::to_string(tables_at) + ", resident " + std::to_string(footprint)
                     + " B; " + streams;
    else
        description_ = "firmware's carving: tables/LUT @0, materials @"
                     + std::to_string(parts_[index_of(Region::materials)].base) + " (set offset "
                     + std::to_string(parts_[index_of(Region::materials)].base % way) + "), resident "
                     + std::to_string(footprint) + " B; " + streams;
}

SimulatorBank::SimulatorBank(const KernelMemory &memory, const std::vector<CacheConfig> &caches,
                             const std::vector<Placement> &placements)
{
    for (size_t r = 0; r < region_count; ++r) {
        if (memory.bytes[r] == 0 || memory.base[r] == nullptr || static_cast<Region>(r) == Region::other)
            continue;
        Range range;
        range.begin = reinterpret_cast<uintptr_t>(memory.base[r]);
        range.end = range.begin + memory.bytes[r];
        range.region = static_cast<Region>(r);
        for (const Range &o : ranges_)
            if (range.begin < o.end && o.begin < range.end)
                throw Error("cacheprof", std::string("regions ") + region_name(o.region) + " and " + region_name(range.region)
                                             + " overlap in host memory");
        ranges_.push_back(range);
        if (is_resident(range.region))
            for (size_t l = 0; l < touch_lines.size(); ++l)
                touched_[r][l].assign((memory.bytes[r] / touch_lines[l] + 64) / 64, 0);
    }
    if (ranges_.empty())
        throw Error("cacheprof", "a kernel run with no memory regions");
    for (Placement p : placements)
        for (const CacheConfig &c : caches)
            sims_.push_back(Sim{p, CacheSim(c), ArenaLayout(p, c, memory.bytes), {}});
}

void SimulatorBank::access(const void *address, uint32_t bytes, bool is_write)
{
    ++accesses_;
    const uintptr_t a = reinterpret_cast<uintptr_t>(address);
    Region region = Region::other;
    uint64_t offset = a;
    if (a >= ranges_[last_].begin && a < ranges_[last_].end) {
        region = ranges_[last_].region;
        offset = a - ranges_[last_].begin;
    } else {
        for (size_t i = 0; i < ranges_.size(); ++i)
            if (a >= ranges_[i].begin && a < ranges_[i].end) {
                last_ = i;
                region = ranges_[i].region;
                offset = a - ranges_[i].begin;
                break;
            }
    }
    const size_t ri = index_of(region);
    if (region == Region::other)
        ++other_;
    else if (is_resident(region))
        for (size_t l = 0; l < touch_lines.size(); ++l) {
            const uint64_t first = offset / touch_lines[l], last = (offset + bytes - 1) / touch_lines[l];
            for (uint64_t line = first; line <= last; ++line)
                touched_[ri][l][line >> 6] |= uint64_t{1} << (line & 63);
        }
    for (Sim &s : sims_) {
        const AccessResult r = s.cache.access(s.layout.address(region, offset), bytes, is_write);
        RegionCounts &c = s.counts[ri];
        if (is_write) {
            ++c.stores;
            c.store_misses += !r.hit;
        } else {
            ++c.loads;
            c.load_misses += !r.hit;
        }
        c.fills += r.fills;
        c.writebacks += r.writebacks;
    }
}

uint64_t SimulatorBank::lines_touched(Region region, uint32_t line_bytes) const
{
    for (size_t l = 0; l < touch_lines.size(); ++l) {
        if (touch_lines[l] != line_bytes)
            continue;
        uint64_t n = 0;
        for (uint64_t word : touched_[index_of(region)][l])
            n += static_cast<uint64_t>(__builtin_popcountll(word));
        return n;
    }
    throw Error("cacheprof", "lines touched are kept for 4, 16 and 64-byte lines only, not " + std::to_string(line_bytes));
}

uint64_t SimulatorBank::lines_touched(uint32_t line_bytes) const
{
    return lines_touched(Region::tables, line_bytes) + lines_touched(Region::lut, line_bytes)
         + lines_touched(Region::folds, line_bytes) + lines_touched(Region::materials, line_bytes);
}

double CycleModel::base_of(const std::string &layout) const
{
    const auto it = base.find(layout);
    if (it == base.end())
        throw Error("--base-cycles", "no base cycles for layout '" + layout + "'");
    return it->second;
}

std::map<std::string, double> default_base_cycles()
{
    // MIPS I cycles per voxel with every access hitting, costed by tools/vsh/r3000_model (1 cycle
    // per instruction, MULT->MFLO 12-cycle interlock, R3010 latencies).  trad_fixed, trad_float:
    // qemu-mips exec traces of the r3000-be kernels over 16,384 voxels of the sphere's and the CT
    // head's middle slices (one-sided light (0.3, 0.5, 0.81)), the mean of the two volumes;
    // instructions / stalls trad_fixed 78.8 / 55, trad_float (hard-float for the R3010) 121.6 / 12.
    // The table kernels: the tuned loops (VSH_OPT_TUNED = 1, the default), `make crosscheck`'s
    // dynamic traces over 65,536 sampled voxels, the same on the sphere and the CT head, no stall:
    // paper768 33.5, paper128 43.5, quarter 52.5, lut 26.75, lut_levels 17.75 (the reference loops,
    // VSH_OPT_TUNED = 0, by the first method: paper768 41.4, paper128 46.1, quarter 62.6, lut 29.4).
    return {{"paper768", 33.5}, {"paper128", 43.5},    {"quarter", 52.5},      {"lut", 26.75},
            {"lut_levels", 17.75}, {"trad_fixed", 133.8}, {"trad_float", 133.6}};
}

void parse_base_cycles(const std::string &text, const std::string &option, std::map<std::string, double> &into)
{
    size_t at = 0;
    while (at <= text.size()) {
        const size_t comma = std::min(text.find(',', at), text.size());
        const std::string item = text.substr(at, comma - at);
        at = comma + 1;
        if (item.empty())
            continue;
        const size_t eq = item.find('=');
        if (eq == std::string::npos)
            throw Error(option, "expected LAYOUT=CYCLES, got '" + item + "'");
        const std::string name = item.substr(0, eq), value = item.substr(eq + 1);
        const auto &known = cacheprof_layouts();
        if (std::find(known.begin(), known.end(), name) == known.end())
            throw Error(option, "unknown layout '" + name
                                    + "' (known: paper768, paper128, quarter, lut, lut_levels, trad_fixed, trad_float)");
        char *end = nullptr;
        errno = 0;
        const double v = std::strtod(value.c_str(), &end);
        if (value.empty() || errno != 0 || end != value.c_str() + value.size() || !std::isfinite(v) || v < 0.0)
            throw Error(option, "'" + value + "' is not a non-negative number of cycles (in '" + item + "')");
        into[name] = v;
    }
}

const std::vector<std::string> &cacheprof_layouts()
{
    static const std::vector<std::string> names = {"paper768", "paper128", "quarter",   "lut",
                                                   "lut_levels", "trad_fixed", "trad_float"};
    return names;
}

std::string VolumeSample::sampling() const
{
    const uint64_t plane = slices.empty() ? 0 : voxels() / slices.size();
    const uint64_t nz = plane ? volume_voxels / plane : 0;
    if (slices.size() == nz)
        return "all " + std::to_string(nz) + " slices";
    std::string s = std::to_string(slices.size()) + " of " + std::to_string(nz) + " slices (z =";
    for (size_t i = 0; i < slices.size(); ++i)
        s += (i ? ", " : " ") + std::to_string(slices[i]);
    return s + ")";
}

VolumeSample sample_volume(const Scene &scene, uint32_t slices)
{
    const Volume &v = scene.volume;
    const std::string &name = v.name;
    VolumeSample s;
    s.name = name;
    s.dims = v.dims_string();
    s.volume_voxels = v.voxels();
    const uint32_t k = slices == 0 || slices >= v.nz ? v.nz : slices;
    for (uint32_t i = 0; i < k; ++i)
        s.slices.push_back(k == v.nz ? i : static_cast<uint32_t>((2 * uint64_t{i} + 1) * v.nz / (2 * uint64_t{k})));

    const vsh_volume view = v.view();
    const vsh_normalize_params params = scene.params();
    const size_t n = v.voxels(), plane = size_t{v.nx} * v.ny;
    std::vector<uint32_t> packed(n);
    check(vsh_normalize(&view, &params, packed.data(), n), "vsh_normalize", name);
    std::vector<vsh_trad_voxel> fixed(n);
    check(vsh_trad_voxels_q15(&view, &params, fixed.data(), n), "vsh_trad_voxels_q15", name);
    std::vector<vsh_float_voxel> flt(n);
    check(vsh_trad_voxels_float(&view, &params, flt.data(), n), "vsh_trad_voxels_float", name);
    if (k == v.nz) {
        s.packed = std::move(packed);
        s.trad_fixed = std::move(fixed);
        s.trad_float = std::move(flt);
    } else {
        for (uint32_t z : s.slices) {
            const auto from = static_cast<std::ptrdiff_t>(size_t{z} * plane), to = from + static_cast<std::ptrdiff_t>(plane);
            s.packed.insert(s.packed.end(), packed.begin() + from, packed.begin() + to);
            s.trad_fixed.insert(s.trad_fixed.end(), fixed.begin() + from, fixed.begin() + to);
            s.trad_float.insert(s.trad_float.end(), flt.begin() + from, flt.begin() + to);
        }
    }

    s.n_materials = static_cast<uint32_t>(scene.materials.size());
    const size_t mbytes = vsh::size_of(vsh_material_table_size, "vsh_material_table_size", s.n_materials);
    s.material_table.assign(mbytes / sizeof(uint32_t), 0);
    check(vsh_material_table_build(scene.materials.data(), s.n_materials, s.material_table.data(), mbytes),
          "vsh_material_table_build", name);
    const size_t tbytes = vsh::size_of(vsh_trad_materials_size, "vsh_trad_materials_size", s.n_materials);
    s.trad_materials.resize(tbytes / sizeof(vsh_trad_material));
    check(vsh_trad_materials_build(scene.materials.data(), s.n_materials, s.trad_materials.data(), tbytes),
          "vsh_trad_materials_build", name);
    const size_t fbytes = vsh::size_of(vsh_trad_float_materials_size, "vsh_trad_float_materials_size", s.n_materials);
    s.float_materials.resize(fbytes / sizeof(vsh_trad_float_material));
    check(vsh_trad_float_materials_build(scene.materials.data(), s.n_materials, s.float_materials.data(), fbytes),
          "vsh_trad_float_materials_build", name);
    return s;
}

uint64_t ProfileRow::accesses() const
{
    uint64_t n = 0;
    for (const RegionCounts &c : regions)
        n += c.accesses();
    return n;
}

uint64_t ProfileRow::misses() const
{
    uint64_t n = 0;
    for (const RegionCounts &c : regions)
        n += c.fills;
    return n;
}

uint64_t ProfileRow::write_arounds() const
{
    if (cache.policy != WritePolicy::write_through_no_allocate)
        return 0;
    uint64_t n = 0;
    for (const RegionCounts &c : regions)
        n += c.store_misses;
    return n;
}

uint64_t ProfileRow::writebacks() const
{
    uint64_t n = 0;
    for (const RegionCounts &c : regions)
        n += c.writebacks;
    return n;
}

std::vector<ProfileRow> profile_layout(const VolumeSample &sample, const std::string &layout, const LightSetup &light,
                                       size_t light_index, vsh_sides sides, const LayoutTables &tables,
                                       const std::vector<CacheConfig> &caches, const std::vector<Placement> &placements)
{
    const size_t n = sample.voxels();
    const std::string context = sample.name + " " + layout;
    std::vector<uint32_t> out(n);
    std::vector<vsh_q14> lut;
    std::vector<uint16_t> lut_levels; // "lut_levels": the level table the kernel then reads instead of the LUT
    KernelMemory mem;
    auto set = [&](Region r, const void *base, uint64_t bytes) {
        mem.base[index_of(r)] = base;
        mem.bytes[index_of(r)] = bytes;
    };
    set(Region::output, out.data(), n * sizeof(uint32_t));
    uint64_t voxel_bytes = 0;

    using TableKernel = void (*)(const vsh_shader *, const uint32_t *, uint32_t *, size_t);
    TableKernel table_kernel = nullptr;
    vsh_shader shader{};
    vsh_trad_shader trad{};
    vsh_trad_float_shader trad_float{};

    if (layout == "trad_fixed") {
        const size_t bytes = sample.trad_materials.size() * sizeof(vsh_trad_material);
        check(vsh_trad_shader_init(&trad, &light.light, sides, sample.trad_materials.data(), bytes, sample.n_materials),
              "vsh_trad_shader_init", context);
        set(Region::voxels, sample.trad_fixed.data(), n * sizeof(vsh_trad_voxel));
        set(Region::materials, sample.trad_materials.data(), bytes);
        voxel_bytes = sizeof(vsh_trad_voxel);
    } else if (layout == "trad_float") {
        const size_t bytes = sample.float_materials.size() * sizeof(vsh_trad_float_material);
        check(vsh_trad_float_shader_init(&trad_float, &light.light, sides, sample.float_materials.data(), bytes,
                                         sample.n_materials),
              "vsh_trad_float_shader_init", context);
        set(Region::voxels, sample.trad_float.data(), n * sizeof(vsh_float_voxel));
        set(Region::materials, sample.float_materials.data(), bytes);
        voxel_bytes = sizeof(vsh_float_voxel);
    } else {
        vsh_shader_config config{};
        if (layout == "paper768") {
            config.kernel = VSH_KERNEL_PAPER768;
            config.layout = VSH_LAYOUT_PAPER768;
            table_kernel = vsh_kernel_paper768_traced;
        } else if (layout == "paper128") {
            config.kernel = VSH_KERNEL_PAPER128;
            config.layout = VSH_LAYOUT_PAPER128;
            table_kernel = vsh_kernel_paper128_traced;
        } else if (layout == "quarter") {
            config.kernel = VSH_KERNEL_QUARTER;
            config.layout = VSH_LAYOUT_QUARTER;
            table_kernel = vsh_kernel_quarter_traced;
        } else if (layout == "lut" || layout == "lut_levels") {
            config.kernel = VSH_KERNEL_LUT;
            config.layout = lut_source_layout;
            table_kernel = vsh_kernel_lut_traced;
            lut.assign(VSH_LUT_ENTRIES, 0);
            config.lut = lut.data();
            config.lut_bytes = VSH_LUT_BYTES;
        } else {
            throw Error("cacheprof", "unknown layout '" + layout + "'");
        }
        config.tables = tables.data(config.layout);
        config.table_bytes = tables.bytes(config.layout);
        config.materials = sample.material_table.data();
        config.material_bytes = sample.material_table.size() * sizeof(uint32_t);
        config.n_materials = sample.n_materials;
        config.sides = sides;
        check(vsh_shader_init(&shader, &config), "vsh_shader_init", context);
        if (layout == "lut_levels") {
            lut_levels.assign(VSH_LUT_ENTRIES, 0);
            check(vsh_shader_attach_lut_levels(&shader, lut_levels.data(), VSH_LUT_LEVELS_BYTES),
                  "vsh_shader_attach_lut_levels", context);
        }
        check(vsh_shader_set_light(&shader, light.light), "vsh_shader_set_light", context);
        set(Region::voxels, sample.packed.data(), n * sizeof(uint32_t));
        set(Region::materials, sample.material_table.data(), config.material_bytes);
        // The LUT region is whichever per-light table the kernel reads: the level table when attached.
        if (!lut_levels.empty())
            set(Region::lut, lut_levels.data(), VSH_LUT_LEVELS_BYTES);
        else if (config.kernel == VSH_KERNEL_LUT)
            set(Region::lut, lut.data(), VSH_LUT_BYTES);
        else
            set(Region::tables, config.tables, config.table_bytes);
        if (config.kernel == VSH_KERNEL_QUARTER) { // the tuned loop's fold table (none with VSH_OPT_TUNED = 0)
            size_t fold_bytes = 0;
            const uint32_t *folds = vsh_trace_quarter_folds(&fold_bytes);
            if (folds != nullptr)
                set(Region::folds, folds, fold_bytes);
        }
        voxel_bytes = sizeof(uint32_t);
    }

    SimulatorBank bank(mem, caches, placements);
    {
        TraceScope scope(bank);
        if (table_kernel)
            table_kernel(&shader, sample.packed.data(), out.data(), n);
        else if (layout == "trad_fixed")
            check(vsh_shade_trad_fixed_traced(&trad, sample.trad_fixed.data(), out.data(), n), "vsh_shade_trad_fixed_traced", context);
        else
            check(vsh_shade_trad_float_traced(&trad_float, sample.trad_float.data(), out.data(), n), "vsh_shade_trad_float_traced",
                  context);
    }
    if (bank.other_accesses())
        throw Error("cacheprof", context + ": " + std::to_string(bank.other_accesses())
                                     + " traced accesses fell outside every known region");

    std::vector<ProfileRow> rows;
    for (const SimulatorBank::Sim &s : bank.sims()) {
        ProfileRow r;
        r.volume = sample.name;
        r.light_index = light_index;
        r.light = light.light;
        r.layout = layout;
        r.placement = s.placement;
        r.cache = s.cache.config();
        r.arena = s.layout.describe();
        r.table_bytes = mem.bytes[index_of(Region::tables)] + mem.bytes[index_of(Region::lut)];
        r.material_bytes = mem.bytes[index_of(Region::materials)];
        r.voxel_bytes = voxel_bytes;
        r.voxels = n;
        r.lines_touched = bank.lines_touched(r.cache.line_bytes);
        r.regions = s.counts;
        rows.push_back(std::move(r));
    }
    return rows;
}

} // namespace vsh
