// plan_proof.cpp - the proof's scene variants, their qemu runs, and the exact equalities on their instruction counts.
#include "plan/plan_proof.hpp"

#include <algorithm>
#include <system_error>

#include "base/error.hpp"
#include "base/text_table.hpp"

namespace vsh {
namespace {

std::string per_voxel(int64_t total, size_t voxels) { return fixed(double(total) / double(voxels), 4); }

std::string signed_text(int64_t v) { return (v >= 0 ? "+" : "") + std::to_string(v); }

// The lights the plan shades: non-zero intensity and colour.
std::vector<size_t> lit(const SceneFile &s)
{
    std::vector<size_t> out;
    for (size_t i = 0; i < s.lights.size(); ++i)
        if (s.lights[i].intensity != 0 && (s.lights[i].colour[0] | s.lights[i].colour[1] | s.lights[i].colour[2]) != 0)
            out.push_back(i);
    return out;
}

SceneFile with_lights(const SceneFile &s, const std::vector<size_t> &which, const std::string &suffix)
{
    SceneFile v = s;
    v.lights.clear();
    v.light_directions.clear();
    for (size_t i : which) {
        v.lights.push_back(s.lights[i]);
        v.light_directions.push_back(s.light_directions[i]);
    }
    v.name = s.name + suffix;
    return v;
}

} // namespace

void PlanProof::add(const std::string &key, const std::string &what, const SceneFile &scene,
                    const std::vector<uint32_t> &sample, const LayoutTables &tables, Target &target,
                    const std::filesystem::path &dir, bool plain)
{
    Run &r = runs_.emplace_back();
    r.key = key;
    r.what = what;
    std::vector<uint32_t> out;
    if (plain) {
        out = shade_plain(scene, tables, sample);
    } else {
        const BuiltPlan plan(scene, tables);
        r.family = plan.plan().family;
        out.resize(sample.size());
        plan.shade(sample.data(), out.data(), out.size());
    }
    const std::filesystem::path d = dir / key;
    std::error_code ec;
    std::filesystem::create_directories(d, ec);
    if (ec)
        throw Error(d.string(), "cannot create the work folder: " + ec.message());
    const BuiltPlan job_plan(scene, tables); // the job carries the scene as vsh_plan_build takes it
    write_plan_job(job_plan.scene(), sample, d / "sample.vshn", d / "plan.job");
    r.run.label = "proof " + key + " " + scene.name;
    r.run.units = sample.size();
    r.run.expected_key = "rgba_fnv";
    r.run.expected = vsh_fnv1a_words(VSH_FNV_OFFSET, out.data(), out.size());
    std::vector<std::string> objects = plan_kernel_objects();
    objects.insert(objects.end(), plan_dispatch_objects().begin(), plan_dispatch_objects().end());
    target.plan_runner(r.run, {plain ? "plain" : "plan", (d / "sample.vshn").string(), (d / "plan.job").string()}, objects,
                       double(sample.size()) * (10.0 + 40.0 * double(scene.lights.size())));
}

void PlanProof::add_cost(const std::string &key, const std::string &what, const SceneCost &cost)
{
    Run &r = runs_.emplace_back();
    r.key = key;
    r.what = what;
    r.family = cost.family;
    r.cost = &cost;
}

PlanProof::PlanProof(const std::deque<SceneCost> &costs, const LayoutTables &tables, Target &target,
                     const std::filesystem::path &work_dir)
{
    for (const SceneCost &c : costs) {
        const uint32_t shading = c.effects & (VSH_EFFECT_DIFFUSE | VSH_EFFECT_SPECULAR | VSH_EFFECT_OPACITY);
        if (!d1_ && c.family == VSH_PLAN_DIFFUSE1)
            d1_ = &c;
        if (!s1_ && shading == (VSH_EFFECT_DIFFUSE | VSH_EFFECT_SPECULAR) && c.lights == 1)
            s1_ = &c;
        if (!d3_ && shading == VSH_EFFECT_DIFFUSE && c.lights >= 3)
            d3_ = &c;
    }
    if (!d1_)
        throw Error("--prove", "needs a scene whose plan is diffuse with one light (family diffuse1) among the scenes");
    if (!s1_)
        throw Error("--prove", "needs a scene whose plan is diffuse + specular with one light among the scenes");
    const SceneFile &d1 = d1_->scene;
    layout_ = vsh_layout_name(d1.layout);
    voxels_ = d1_->sample.size();
    same_voxels_ = s1_->sample == d1_->sample && s1_->scene.layout == d1.layout && s1_->scene.sides == d1.sides
                && !s1_->scene.lights.empty() && lit(s1_->scene).size() == 1 && lit(d1).size() == 1
                && std::equal(std::begin(s1_->scene.lights[lit(s1_->scene)[0]].dir),
                              std::end(s1_->scene.lights[lit(s1_->scene)[0]].dir), std::begin(d1.lights[lit(d1)[0]].dir));
    const std::filesystem::path dir = work_dir / "proof";
    const size_t l = lit(d1)[0];

    add("a", "plain vsh_kernel_" + layout_ + ", " + d1.name + "'s light and materials", d1, d1_->sample, tables, target,
        dir, true);
    add_cost("b", d1.name + ": plan, diffuse, 1 light", *d1_);
    for (size_t k = 2; k <= 4; ++k)
        add("c" + std::to_string(k), d1.name + " with its light " + std::to_string(k) + " times",
            with_lights(d1, std::vector<size_t>(k, l), "-x" + std::to_string(k)), d1_->sample, tables, target, dir, false);
    add_cost("d", s1_->scene.name + ": plan, diffuse + specular, 1 light", *s1_);
    {
        SceneFile off = s1_->scene;
        off.effects &= ~VSH_EFFECT_SPECULAR;
        off.name += "-specular-off";
        add("d_off", s1_->scene.name + " with specular switched off", off, s1_->sample, tables, target, dir, false);
    }
    if (d3_) {
        const SceneFile &d3 = d3_->scene;
        const std::vector<size_t> on = lit(d3);
        add_cost("e123", d3.name + ": plan, lights 1, 2, 3", *d3_);
        add("e12", d3.name + " without its third light", with_lights(d3, {on[0], on[1]}, "-12"), d3_->sample, tables,
            target, dir, false);
        add("e33", d3.name + "'s third light twice", with_lights(d3, {on[2], on[2]}, "-33"), d3_->sample, tables, target,
            dir, false);
        add("e333", d3.name + "'s third light three times", with_lights(d3, {on[2], on[2], on[2]}, "-333"), d3_->sample,
            tables, target, dir, false);
    }
}

void PlanProof::finish(const std::set<std::string> &dispatch)
{
    for (Run &r : runs_)
        r.trace = r.cost ? r.cost->trace : split_trace(r.run, dispatch, r.family);
}

const PlanProof::Run *PlanProof::find(const std::string &key) const
{
    for (const Run &r : runs_)
        if (r.key == key)
            return &r;
    return nullptr;
}

int64_t PlanProof::kernel(const std::string &key) const
{
    const Run *r = find(key);
    if (!r || !r->trace.ran || !r->trace.error.empty())
        return -1;
    return int64_t(r->trace.kernel);
}

std::vector<std::pair<std::string, std::string>> PlanProof::checks() const
{
    std::vector<std::pair<std::string, std::string>> out;
    const std::string n = std::to_string(voxels_);
    auto failed_runs = [&](std::initializer_list<const char *> keys) {
        std::string why;
        for (const char *k : keys) {
            const Run *r = find(k);
            if (!r)
                continue;
            if (!r->trace.error.empty())
                why += (why.empty() ? "" : "; ") + r->trace.error;
            else if (!r->trace.ran)
                why += (why.empty() ? "" : "; ") + std::string("run ") + k + " did not run";
        }
        return why;
    };
    {
        std::string why;
        size_t count = 0;
        uint64_t mults = 0;
        for (const Run &r : runs_) {
            if (r.cost)
                continue;
            ++count;
            mults += r.trace.multiplies;
            if (!r.trace.error.empty())
                why += (why.empty() ? "" : "; ") + r.trace.error;
        }
        if (mults != 0)
            why += (why.empty() ? "" : "; ") + std::to_string(mults) + " multiply instructions executed";
        out.emplace_back("the proof's " + std::to_string(count)
                             + " extra runs: MIPS I output = host output, bit for bit, and no multiply executed",
                         why);
    }
    {
        const int64_t a = kernel("a"), b = kernel("b");
        std::string why = failed_runs({"a", "b"});
        if (why.empty() && a != b)
            why = "plan " + std::to_string(b) + " != plain " + std::to_string(a) + " instructions ("
                + signed_text(b - a) + ")";
        out.emplace_back("(b) = (a): the one-light diffuse plan's inner loop executes exactly the plain vsh_kernel_"
                             + layout_ + "'s instructions: " + std::to_string(b) + " = " + std::to_string(a) + " over "
                             + n + " voxels, " + per_voxel(b, voxels_) + " per voxel",
                         why);
    }
    {
        const int64_t c2 = kernel("c2"), c3 = kernel("c3"), c4 = kernel("c4");
        std::string why = failed_runs({"c2", "c3", "c4"});
        if (why.empty() && c3 - c2 != c4 - c3)
            why = "2 -> 3 lights " + signed_text(c3 - c2) + " != 3 -> 4 lights " + signed_text(c4 - c3);
        out.emplace_back("(c) adding a light adds a constant: 2 -> 3 lights " + signed_text(c3 - c2) + ", 3 -> 4 lights "
                             + signed_text(c4 - c3) + " instructions, " + per_voxel(c3 - c2, voxels_)
                             + " per voxel per light",
                         why);
    }
    {
        const int64_t b = kernel("b"), off = kernel("d_off"), d = kernel("d");
        std::string why = failed_runs({"b", "d", "d_off"});
        if (!same_voxels_)
            why += std::string(why.empty() ? "" : "; ") + s1_->scene.name + " must shade " + d1_->scene.name
                 + "'s volume and classification with the same light, layout and sides";
        if (why.empty() && off != b)
            why = "specular off " + std::to_string(off) + " != diffuse " + std::to_string(b) + " ("
                + signed_text(off - b) + ")";
        const Run *r = find("d_off");
        if (why.empty() && r && r->family != VSH_PLAN_DIFFUSE1)
            why = "with specular off the plan is " + family_name(vsh_plan_kernel(r->family)) + ", not diffuse1";
        out.emplace_back("(d) switching specular off returns to the diffuse count: " + std::to_string(off) + " = "
                             + std::to_string(b) + " (specular on: " + signed_text(d - b) + ", "
                             + per_voxel(d - b, voxels_) + " per voxel)",
                         why);
    }
    if (d3_) {
        const int64_t e123 = kernel("e123"), e12 = kernel("e12"), e33 = kernel("e33"), e333 = kernel("e333");
        std::string why = failed_runs({"e123", "e12", "e33", "e333"});
        if (why.empty() && e123 - e12 != e333 - e33)
            why = "the third light adds " + signed_text(e123 - e12) + " to lights 1, 2 but " + signed_text(e333 - e33)
                + " to itself";
        out.emplace_back("(e) a light's increment depends on that light alone: " + d3_->scene.name + "'s third light adds "
                             + signed_text(e123 - e12) + " to lights 1 and 2 and " + signed_text(e333 - e33)
                             + " to two copies of itself (" + per_voxel(e123 - e12, d3_->sample.size()) + " per voxel)",
                         why);
    }
    return out;
}

void PlanProof::print_runs(std::ostream &out) const
{
    out << "MIPS I dynamic instructions (qemu-mips -cpu 4Kc, -d in_asm,exec,nochain), kernel objects only; the "
           "dispatch is per call.  Sample: "
        << voxels_ << " voxels of " << d1_->volume << ", layout " << layout_ << ".\n";
    TextTable t({"run", "what", "family", "kernel insns", "per voxel", "dispatch/call", "MIPS I = host"});
    for (const Run &r : runs_) {
        const bool ok = r.trace.ran && r.trace.error.empty();
        t.add({r.key, r.what, r.family ? family_name(vsh_plan_kernel(r.family)) : "plain kernel",
               ok ? std::to_string(r.trace.kernel) : "-", ok ? fixed(r.trace.per_voxel(), 4) : "-",
               ok ? std::to_string(r.trace.dispatch) : "-",
               ok ? "yes (" + r.trace.target_fnv + ")" : "NO"});
    }
    t.print(out);
    const int64_t b = kernel("b"), c2 = kernel("c2"), c3 = kernel("c3");
    if (b >= 0 && c2 >= 0 && c3 >= 0)
        out << "1 -> 2 lights: " << signed_text(c2 - b) << " (" << per_voxel(c2 - b, voxels_)
            << " per voxel) = one light's increment " << per_voxel(c3 - c2, voxels_) << " + "
            << per_voxel((c2 - b) - (c3 - c2), voxels_)
            << ": one light is the plain kernel (one RGBA8 table read), two or more the lane kernel, which adds the "
               "ambient lanes and the clamp and rounding of two 16-bit lanes per word.\n";
}

nlohmann::ordered_json PlanProof::json() const
{
    nlohmann::ordered_json runs = nlohmann::ordered_json::array();
    for (const Run &r : runs_) {
        const bool ok = r.trace.ran && r.trace.error.empty();
        runs.push_back({{"run", r.key},
                        {"what", r.what},
                        {"family", r.family ? family_name(vsh_plan_kernel(r.family)) : "plain kernel"},
                        {"kernel_insns", ok ? nlohmann::ordered_json(r.trace.kernel) : nlohmann::ordered_json(nullptr)},
                        {"insns_per_voxel", ok ? nlohmann::ordered_json(r.trace.per_voxel()) : nlohmann::ordered_json(nullptr)},
                        {"dispatch_insns_per_call", ok ? nlohmann::ordered_json(r.trace.dispatch) : nlohmann::ordered_json(nullptr)},
                        {"target_fnv", r.trace.target_fnv},
                        {"error", r.trace.error}});
    }
    nlohmann::ordered_json checks = nlohmann::ordered_json::array();
    for (const auto &[what, why] : this->checks())
        checks.push_back({{"check", what}, {"passed", why.empty()}, {"failure", why}});
    return {{"voxels", voxels_}, {"layout", layout_}, {"runs", runs}, {"checks", checks}};
}

} // namespace vsh
