// accuracy.cpp - one untimed shading per method at the headline light, compared with the float reference.
#include "accuracy.hpp"

#include "progress_line.hpp"

namespace vsh::bench {
namespace {

size_t differing(const std::vector<uint32_t> &a, const std::vector<uint32_t> &b)
{
    size_t n = 0;
    for (size_t i = 0; i < a.size() && i < b.size(); ++i)
        n += a[i] != b[i];
    return n;
}

} // namespace

AccuracyReport measure_accuracy(VolumeRun &run, const LightSetup &light)
{
    const BenchVolume &v = *run.volume;
    const Reference &ref = v.reference;
    AccuracyReport report;
    std::map<std::string, std::vector<uint32_t>> table_outputs;
    std::vector<double> nl;
    progress_line(v.label + ": every method once at the headline light, against the reference (untimed)");
    for (auto &m : run.methods) {
        m->set_light(light);
        m->shade(run.rgba.data());
        Accuracy a;
        a.has_nl = m->nl(nl);
        if (a.has_nl) {
            a.nl = nl_errors(nl, ref.exact.nl, ref.nonzero);
            a.rgb = rgb_errors(run.rgba, ref.exact.rgb, ref.nonzero);
        }
        if (m->family() == Family::table || m->name().rfind("lut", 0) == 0) // lut, lut_levels, lut_ref
            table_outputs[m->name()] = run.rgba;
        report.by_method[m->name()] = a;
    }

    const auto first = table_outputs.find("paper768");
    if (first != table_outputs.end()) {
        std::string line = "RGBA words identical to paper768's:";
        bool all = true;
        for (const auto &[name, words] : table_outputs) {
            if (name == first->first)
                continue;
            const size_t d = differing(first->second, words);
            line += " " + name + (d == 0 ? " yes" : " NO (" + std::to_string(d) + " voxels differ)");
            all = all && d == 0;
        }
        report.notes.push_back(line + (all ? " (the table kernels agree bit for bit)" : ""));
    }
    return report;
}

} // namespace vsh::bench
