// crosscheck_job.hpp - the files the MIPS trace runners read: the traced sample (.vshn) and its job (job_format.h).
#pragma once

#include <filesystem>
#include <vector>

#include "shading/scene.hpp"

namespace vsh {

// The voxels of one traced sample, in every form a kernel takes, and what they are shaded with.
struct JobInputs {
    const Scene &scene;
    const std::vector<uint32_t> &packed;          // vsh_normalize, whole volume
    const std::vector<vsh_trad_voxel> &trad;      // vsh_trad_voxels_q15, whole volume
    const std::vector<vsh_float_voxel> &floats;   // vsh_trad_voxels_float, whole volume
    const std::vector<size_t> &sample;            // indices of the traced voxels
    vsh_light light;
    vsh_sides sides;
    const vsh_trad_float_shader &float_shader;    // its light and material rows go into the job
    uint32_t float_material_rows;
};

// Writes the sample's packed words as a .vshn (nx = sample size, ny = nz = 1, big-endian payload)
// and the job file beside it; each replaced atomically.  Throws Error on a write failure.
void write_job_files(const JobInputs &in, const std::filesystem::path &sample_file,
                     const std::filesystem::path &job_file);

} // namespace vsh
