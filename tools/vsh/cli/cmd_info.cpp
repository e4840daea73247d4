// cmd_info.cpp - `vsh info`: a volume's dimensions, type, spacing, orientation, value range, percentiles and auto's pick.
#include "cli/cmd_info.hpp"

#include <cmath>
#include <iostream>

#include <nlohmann/json.hpp>

#include "base/text_table.hpp"
#include "base/volume_stats.hpp"
#include "render/render_source.hpp"
#include "scene/preset_data.hpp"

namespace vsh {
namespace {

// Three letters, the patient direction each index axis increases towards (LPS axes of
// volume.hpp: +x left, +y posterior, +z superior), or "unknown".
std::string orientation_letters(const Volume &v)
{
    if (!v.patient_axes)
        return "unknown";
    const auto &m = *v.patient_axes;
    const char pos[3] = {'L', 'P', 'S'}, neg[3] = {'R', 'A', 'I'};
    std::string out;
    for (int a = 0; a < 3; ++a) {
        int best = 0;
        for (int r = 1; r < 3; ++r)
            if (std::fabs(m[r][a]) > std::fabs(m[best][a]))
                best = r;
        out += m[best][a] >= 0.0 ? pos[best] : neg[best];
    }
    return out;
}

const double info_percentiles[] = {1, 5, 50, 95, 99};

} // namespace

CLI::App *add_info_command(CLI::App &app, InfoOptions &o)
{
    CLI::App *c = app.add_subcommand("info", "What a volume holds: dimensions, sample type, spacing, orientation, value "
                                             "range, percentiles, and the preset `vsh render --preset auto` would pick");
    c->add_option("volume", o.inputs, "VOLUME: anything `vsh render` reads (a built-in, raw with --dims --type, NRRD, "
                                      "NIfTI, DICOM, .vshn, slice images)")
        ->required();
    c->add_option("--dims", o.dims, "raw volume dimensions NXxNYxNZ");
    c->add_option("--type", o.type, "raw sample type: u8, s8, u16, s16");
    c->add_option("--endian", o.endian, "raw byte order: little or big")->capture_default_str();
    c->add_option("--header-bytes", o.header_bytes, "raw: N bytes of header skipped before the samples (default 0)");
    c->add_option("--aspect", o.aspect, "voxel spacing X:Y:Z (overrides the file's)");
    c->add_option("--shared", o.shared_dir, "shared folder holding data/cthead/ (default: $VSH_SHARED_DIR, else ../shared)");
    c->add_flag("--json", o.json, "print one JSON object instead of text");
    return c;
}

void run_info(const InfoOptions &o)
{
    const VolumeArgs args{o.inputs, o.dims, o.type, o.endian, o.aspect, o.shared_dir, o.header_bytes};
    const LoadedVolume loaded = load_volume(args);
    nlohmann::json j;
    j["description"] = loaded.description();
    j["format"] = loaded.kind;
    j["spacing"] = loaded.aspect;
    if (!loaded.note.empty())
        j["note"] = loaded.note;
    if (loaded.volume) {
        const Volume &v = *loaded.volume;
        const ValueStats st = value_stats(v);
        j["dimensions"] = {v.nx, v.ny, v.nz};
        j["sample_type"] = scalar_name(v.type);
        j["orientation"] = orientation_letters(v);
        j["value_range"] = {st.lowest, st.highest};
        j["mean"] = st.mean;
        for (double p : info_percentiles)
            j["percentiles"][std::to_string(int(p))] = st.percentile(p);
        std::string why;
        const std::string pick = auto_preset(v, why);
        j["auto"] = {{"preset", pick}, {"why", why}, {"classification", make_render_scene(v, "auto").classification}};
    } else {
        const NormalizedVolume &w = *loaded.words;
        j["dimensions"] = {w.nx, w.ny, w.nz};
        j["sample_type"] = "normalized voxels (material indices, no values)";
        j["orientation"] = "unknown";
    }
    if (o.json) {
        std::cout << j.dump(2) << "\n";
        return;
    }
    std::cout << "vsh info: " << loaded.description() << "\n";
    if (!loaded.note.empty())
        std::cout << "   note: " << loaded.note << "\n";
    const auto &d = j["dimensions"];
    std::cout << "   dimensions: " << d[0].get<uint32_t>() << "x" << d[1].get<uint32_t>() << "x" << d[2].get<uint32_t>() << "\n"
              << "   sample type: " << j["sample_type"].get<std::string>() << "\n"
              << "   spacing: " << fixed(loaded.aspect[0], 4) << " x " << fixed(loaded.aspect[1], 4) << " x "
              << fixed(loaded.aspect[2], 4) << "\n"
              << "   orientation: " << j["orientation"].get<std::string>() << "\n";
    if (!loaded.volume)
        return;
    std::cout << "   value range: " << j["value_range"][0].get<int32_t>() << " .. " << j["value_range"][1].get<int32_t>()
              << " (mean " << fixed(j["mean"].get<double>(), 2) << ")\n   percentiles:";
    for (double p : info_percentiles)
        std::cout << " " << int(p) << "%: " << j["percentiles"][std::to_string(int(p))].get<int32_t>();
    std::cout << "\n   auto would pick: " << j["auto"]["preset"].get<std::string>() << " ("
              << j["auto"]["why"].get<std::string>() << ")\n   its classification: "
              << j["auto"]["classification"].get<std::string>() << "\n";
}

} // namespace vsh
