// plan_target.cpp - writing the plan job byte by byte (job_format.h) and splitting a plan trace by symbol.
#include "plan/plan_target.hpp"

#include <cstdio>
#include <fstream>

#include "base/atomic_file.hpp"
#include "base/error.hpp"
#include "base/vsh_api.hpp"

extern "C" {
#include "../../crosscheck/job_format.h"
}

namespace vsh {
namespace {

void put16(std::vector<uint8_t> &b, uint32_t v)
{
    b.push_back(uint8_t(v >> 8));
    b.push_back(uint8_t(v));
}

void put32(std::vector<uint8_t> &b, uint32_t v)
{
    put16(b, v >> 16);
    put16(b, v & 0xFFFFu);
}

void write_bytes(const std::filesystem::path &path, const std::vector<uint8_t> &bytes)
{
    AtomicFile file(path);
    {
        std::ofstream out(file.temp_path(), std::ios::binary | std::ios::trunc);
        if (!out)
            throw Error(path.string(), "cannot create " + file.temp_path().string());
        out.write(reinterpret_cast<const char *>(bytes.data()), std::streamsize(bytes.size()));
        out.close();
        if (!out)
            throw Error(path.string(), "write failed (disk full?)");
    }
    file.commit();
}

} // namespace

void write_plan_job(const vsh_scene &s, const std::vector<uint32_t> &words, const std::filesystem::path &sample_file,
                    const std::filesystem::path &job_file)
{
    const size_t n = words.size();
    if (n == 0 || n > XC_MAX_VOXELS)
        throw Error(job_file.string(), "a traced sample needs 1 to " + std::to_string(XC_MAX_VOXELS) + " voxels, not "
                                           + std::to_string(n));
    std::vector<uint8_t> nvol(VSH_NVOL_HEADER_BYTES + 4 * n);
    check(vsh_nvol_make_header(uint32_t(n), 1, 1, VSH_NVOL_BIG_ENDIAN, words.data(), n, nvol.data()),
          "vsh_nvol_make_header", sample_file.string());
    check(vsh_nvol_encode(VSH_NVOL_BIG_ENDIAN, words.data(), n, nvol.data() + VSH_NVOL_HEADER_BYTES,
                          nvol.size() - VSH_NVOL_HEADER_BYTES),
          "vsh_nvol_encode", sample_file.string());

    std::vector<uint8_t> job(XC_PLAN_MAGIC, XC_PLAN_MAGIC + 4);
    put32(job, uint32_t(s.layout));
    put32(job, s.sides == VSH_TWO_SIDED ? 1u : 0u);
    put32(job, s.effects);
    put32(job, s.ambient);
    put32(job, s.depth_front);
    put32(job, s.depth_back);
    for (int a = 0; a < 3; ++a)
        put32(job, uint32_t(s.view[a]));
    put32(job, s.n_lights);
    put32(job, s.n_materials);
    put32(job, uint32_t(n));
    for (uint32_t l = 0; l < s.n_lights; ++l) {
        const vsh_scene_light &x = s.lights[l];
        for (int a = 0; a < 3; ++a)
            put32(job, uint32_t(x.dir[a]));
        for (int c = 0; c < 3; ++c)
            put16(job, x.colour[c]);
        put16(job, x.intensity);
    }
    for (uint32_t m = 0; m < s.n_materials; ++m) {
        const vsh_scene_material &x = s.materials[m];
        put16(job, x.ka);
        put16(job, x.kd);
        put16(job, x.ks);
        for (uint8_t b : {x.shininess, x.r, x.g, x.b, x.a, x.mag_lo, x.mag_hi, uint8_t(0), uint8_t(0), uint8_t(0)})
            job.push_back(b);
    }
    if (job.size() != XC_PLAN_HEADER_BYTES + XC_PLAN_LIGHT_BYTES * s.n_lights + XC_PLAN_MATERIAL_BYTES * s.n_materials)
        throw Error(job_file.string(), "internal: the plan job's size disagrees with job_format.h");
    write_bytes(sample_file, nvol);
    write_bytes(job_file, job);
}

const std::vector<std::string> &plan_kernel_objects()
{
    static const std::vector<std::string> o = {"plan_kernels.o", "kernel_paper768.o", "kernel_paper128.o",
                                               "kernel_quarter.o"};
    return o;
}

const std::vector<std::string> &plan_dispatch_objects()
{
    static const std::vector<std::string> o = {"plan.o", "shader.o"};
    return o;
}

std::set<std::string> dispatch_symbols(const Target &target)
{
    std::set<std::string> out;
    for (const std::string &object : plan_dispatch_objects())
        for (const StaticFunction &f : target.static_object(object).functions)
            out.insert(f.name);
    return out;
}

PlanTrace split_trace(const TargetRun &run, const std::set<std::string> &dispatch, uint32_t family)
{
    PlanTrace t;
    t.units = run.units;
    if (const auto f = run_failure(run)) {
        t.error = *f;
        return t;
    }
    t.ran = run.ran;
    for (const auto &[symbol, counts] : run.trace.per_symbol) {
        (dispatch.count(symbol) ? t.dispatch : t.kernel) += counts.instructions;
        t.multiplies += counts.multiplies;
    }
    if (t.kernel + t.dispatch != run.trace.instructions)
        t.error = run.label + ": per-symbol counts do not add up to the trace's total";
    if (const auto it = run.report.find("rgba_fnv"); it != run.report.end())
        t.target_fnv = it->second;
    if (family != 0) {
        const auto it = run.report.find("family");
        if (it == run.report.end() || it->second != std::to_string(family))
            t.error = run.label + ": the MIPS plan's family is "
                    + (it == run.report.end() ? std::string("not reported") : it->second) + ", the host's "
                    + std::to_string(family);
    }
    return t;
}

} // namespace vsh
