// crosscheck_job.cpp - encoding the traced sample with the library's .vshn writer and the job file byte by byte.
#include "crosscheck/crosscheck_job.hpp"

#include <cstring>
#include <fstream>

#include "base/atomic_file.hpp"
#include "base/error.hpp"
#include "base/vsh_api.hpp"

extern "C" {
#include "../../crosscheck/job_format.h"
}

namespace vsh {
namespace {

class Bytes {
public:
    void u8(uint32_t v) { b_.push_back(static_cast<uint8_t>(v)); }
    void u16(uint32_t v)
    {
        u8(v >> 8);
        u8(v);
    }
    void u32(uint32_t v)
    {
        u16(v >> 16);
        u16(v & 0xFFFFu);
    }
    void f32(float f)
    {
        uint32_t v;
        std::memcpy(&v, &f, sizeof v);
        u32(v);
    }
    void raw(const uint8_t *p, size_t n) { b_.insert(b_.end(), p, p + n); }
    const std::vector<uint8_t> &data() const { return b_; }

private:
    std::vector<uint8_t> b_;
};

void write_file(const std::filesystem::path &path, const std::vector<uint8_t> &bytes)
{
    AtomicFile file(path);
    {
        std::ofstream out(file.temp_path(), std::ios::binary | std::ios::trunc);
        if (!out)
            throw Error(path.string(), "cannot create " + file.temp_path().string());
        out.write(reinterpret_cast<const char *>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
        out.close();
        if (!out)
            throw Error(path.string(), "write failed (disk full?)");
    }
    file.commit();
}

} // namespace

void write_job_files(const JobInputs &in, const std::filesystem::path &sample_file,
                     const std::filesystem::path &job_file)
{
    const size_t n = in.sample.size();
    if (n == 0 || n > XC_MAX_VOXELS)
        throw Error(job_file.string(), "a traced sample needs 1 to " + std::to_string(XC_MAX_VOXELS) + " voxels, not "
                                           + std::to_string(n) + " (see --trace-voxels)");
    std::vector<uint32_t> words(n);
    for (size_t j = 0; j < n; ++j)
        words[j] = in.packed[in.sample[j]];
    Bytes nvol;
    {
        uint8_t header[VSH_NVOL_HEADER_BYTES];
        check(vsh_nvol_make_header(static_cast<uint32_t>(n), 1, 1, VSH_NVOL_BIG_ENDIAN, words.data(),
                                   words.size(), header),
              "vsh_nvol_make_header", sample_file.string());
        std::vector<uint8_t> payload(4 * n);
        check(vsh_nvol_encode(VSH_NVOL_BIG_ENDIAN, words.data(), n, payload.data(), payload.size()), "vsh_nvol_encode",
              sample_file.string());
        nvol.raw(header, sizeof header);
        nvol.raw(payload.data(), payload.size());
    }

    const auto &materials = in.scene.materials;
    Bytes job;
    job.raw(reinterpret_cast<const uint8_t *>(XC_JOB_MAGIC), 4);
    job.u32(in.light.phi);
    job.u32(in.light.theta);
    job.u32(in.sides == VSH_TWO_SIDED ? 1u : 0u);
    job.u32(static_cast<uint32_t>(materials.size()));
    job.u32(static_cast<uint32_t>(n));
    for (int a = 0; a < 3; ++a)
        job.f32(in.float_shader.l[a]);
    for (const vsh_material &m : materials) {
        job.u16(m.ka);
        job.u16(m.kd);
        job.u8(m.r);
        job.u8(m.g);
        job.u8(m.b);
        job.u8(m.a);
    }
    for (uint32_t r = 0; r < in.float_material_rows; ++r) {
        const vsh_trad_float_material &m = in.float_shader.materials[r];
        for (int c = 0; c < 3; ++c)
            job.f32(m.ka_col[c]);
        for (int c = 0; c < 3; ++c)
            job.f32(m.kd_col[c]);
        for (int c = 0; c < 3; ++c)
            job.f32(m.limit[c]);
        job.u32(m.alpha);
    }
    for (size_t j = 0; j < n; ++j) {
        const vsh_trad_voxel &v = in.trad[in.sample[j]];
        for (int a = 0; a < 3; ++a)
            job.u16(static_cast<uint16_t>(v.n[a]));
        job.u8(v.material);
        job.u8(v.magnitude);
    }
    for (size_t j = 0; j < n; ++j) {
        const vsh_float_voxel &v = in.floats[in.sample[j]];
        for (int a = 0; a < 3; ++a)
            job.f32(v.n[a]);
        job.u8(v.material);
        job.u8(v.magnitude);
        job.u16(0);
    }
    write_file(sample_file, nvol.data());
    write_file(job_file, job.data());
}

} // namespace vsh
