// preset_data.hpp - the presets that look at the samples: "mri" (Otsu's threshold) and "auto" (which preset, and why).
#pragma once

#include <string>

#include "scene/render_scene.hpp"

namespace vsh {

// "mri": one surface material whose opacity ramps from 0 to 1 across Otsu's threshold (a ramp of
// a tenth of the distance between the two class means), shown only where the gradient is strong
// (plan.h's ramp over magnitude codes from 1/20 to 1/6 of that distance per voxel).
RenderScene make_mri_scene(const Volume &volume);

// "auto" (docs/transfer.md): ct-hu when the header states Hounsfield units (Volume::units: NRRD
// "sample units", DICOM Rescale Type or Modality CT, a NIfTI descrip naming HU); otherwise by the
// values (auto_preset_by_values).  `why` gets one clause for the report.
std::string auto_preset(const Volume &volume, std::string &why);
// By the values alone: 16-bit with a value below -500: ct-hu; other 16-bit: cthead, unless its
// 99th percentile is below 512 (cthead would show nothing): mri; 8-bit: value for the built-in
// volumes (made for it), else mri.
std::string auto_preset_by_values(const Volume &volume, std::string &why);

} // namespace vsh
