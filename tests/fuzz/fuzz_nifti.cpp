// fuzz_nifti.cpp - libFuzzer target: the input as a .nii file (.nii.gz when it starts with gzip's magic) through read_nifti (nifti2_io).
//
// Every failure must be a vsh::Error; a volume read must have a sample per voxel, within the limit,
// a positive spacing and, when it has patient axes, unit columns.
#include <cmath>

#include "base/error.hpp"
#include "fuzz_support.hpp"
#include "io/nifti_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const bool gz = size >= 2 && data[0] == 0x1f && data[1] == 0x8b;
    const std::string path = fuzz::write_input(gz ? "input.nii.gz" : "input.nii", data, size);
    try {
        const vsh::Volume v = vsh::read_nifti(path).volume;
        fuzz::check_volume(v, "read_nifti");
        if (v.patient_axes)
            for (int a = 0; a < 3; ++a) {
                const auto &m = *v.patient_axes;
                const double n = m[0][a] * m[0][a] + m[1][a] * m[1][a] + m[2][a] * m[2][a];
                if (!(std::fabs(n - 1.0) < 1e-6))
                    fuzz::violated("read_nifti returned a patient axis that is not a unit vector");
            }
    } catch (const vsh::Error &) {
    }
    return 0;
}
