// orientation.hpp - patient axes of a volume: three-letter codes (RAS, LPS, ...), the check of a reader's axes, and which orientation a render uses.
//
// Convention: patient space is DICOM's LPS (+x towards the patient's left, +y posterior, +z
// superior).  PatientAxes[r][a] is LPS component r of the unit direction of index axis a (the
// layout of Volume::patient_axes).  A code names, per index axis x, y, z, the direction the
// index grows towards: "RAS" = x to the right, y anterior, z superior.
#pragma once

#include <array>
#include <optional>
#include <string>

namespace vsh {

using PatientAxes = std::array<std::array<double, 3>, 3>;

// What a raw volume (and a file without patient axes) is taken to be: x to the patient's right,
// y posterior (the face towards -y), z inferior (slice 0 at the top) - the CT head's layout, so
// every named view renders it as before patient axes were known.
constexpr const char *raw_default_orientation = "RPI";

// "RAS", "lps", ...: one of R/L, A/P, S/I per axis, each once; throws Error(subject, ...) for
// anything else.
PatientAxes axes_of_code(const std::string &code, const std::string &subject);

// The code of the nearest axis-aligned orientation; oblique is set when some index axis is more
// than 1e-6 away from its nearest patient axis.
std::string code_of_axes(const PatientAxes &axes, bool &oblique);

// A reader's axis directions, direction[a] for index axis a in LPS (any length), checked and
// made unit.  A zero, non-finite or (nearly) parallel set cannot place the patient: that is an
// error, Error(subject, field + ": ..."), not an unknown orientation.
PatientAxes checked_axes(const std::array<std::array<double, 3>, 3> &direction, const std::string &subject,
                         const std::string &field);

struct Orientation {
    PatientAxes axes{};
    std::string code;       // "RPI"; for oblique axes the nearest one
    bool oblique = false;
    bool from_file = false; // the data's own axes (not a default nor --orient)
    std::string source;     // "from NRRD space directions", "raw default; --orient to set", ...
    // The axes are a reflection of the patient (det < 0, e.g. LAS): a render of the samples is
    // the patient's mirror image unless flipped.
    bool left_handed() const;
    std::string line() const; // "LPS (from NRRD space directions)"
};

// The orientation a render uses: --orient if given (orient_text not empty), else the file's
// axes, else the raw default.  kind: LoadedVolume::kind ("raw", "NRRD", "NIfTI-1", "built-in", ...).
Orientation resolve_orientation(const std::optional<PatientAxes> &file_axes, const std::string &kind,
                                const std::string &orient_text);

} // namespace vsh
