// nifti_io.hpp - NIfTI-1 and NIfTI-2 volumes (.nii, .nii.gz) through Debian's NIfTI library: samples in file units, spacing, orientation.
#pragma once

#include <string>

#include "base/volume.hpp"

namespace vsh {

// ".nii" or ".nii.gz" (any case).
bool is_nifti_name(const std::string &path);

struct NiftiVolume {
    Volume volume;
    std::string format; // "NIfTI-1" or "NIfTI-2"
    std::string note;   // how the stored values became the tool's samples (empty: unchanged)
};

// Reads a 3-D NIfTI volume (a 4-D one only with one volume along t and beyond).
//
// Values: the file's value is v = scl_slope * stored + scl_inter (no scaling when scl_slope is 0,
// as the standard says).  The tool's samples are integers of u8, s8, u16 or s16, so:
//   - u8, s8, u16, s16 stored without scaling are kept as they are;
//   - otherwise, when every v rounds into one of those types and either every v is an integer or
//     they span at least 256 units, the sample is v rounded to the nearest integer (exact for
//     integers, e.g. HU from a slope 1, intercept -1024 file; within half a unit else), in the
//     smallest type that holds them all (u8, s8, u16, s16 in that order);
//   - else (a small span of fractions, or a range beyond 16 bits) v is mapped linearly onto
//     u16: sample = round((v - min) / (max - min) * 65535); the note says so, and the transfer
//     function values then are in those units, not the file's.
// Spacing: |pixdim[1..3]| in millimetres (xyz_units metre or micron converted); a pixdim that is
// not a positive number is taken as 1, with a warning on stderr.
// Orientation: the sform's columns if sform_code > 0, else the qform's if qform_code > 0, each
// normalized and turned from NIfTI's RAS into LPS (x and y negated); neither: unset.
// Throws Error(path, ...) saying what is wrong; the library's own messages are silenced.
NiftiVolume read_nifti(const std::string &path);

} // namespace vsh
