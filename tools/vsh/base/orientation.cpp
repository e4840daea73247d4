// orientation.cpp - orientation codes, the check of a reader's patient axes, and the choice of a render's orientation.
#include "base/orientation.hpp"

#include <cctype>
#include <cmath>

#include <glm/glm.hpp>

#include "base/error.hpp"

namespace vsh {
namespace {

// Letter of the positive and negative direction of each LPS axis.
constexpr char plus_letter[3] = {'L', 'P', 'S'};
constexpr char minus_letter[3] = {'R', 'A', 'I'};

std::string source_of(const std::string &kind, bool has_axes)
{
    if (kind == "raw")
        return "raw default; --orient to set";
    if (kind == "built-in")
        return "built-in, laid out as the CT head; --orient to set";
    if (!has_axes)
        return kind + " without patient axes: raw default; --orient to set";
    if (kind == "NRRD")
        return "from NRRD space directions";
    if (kind.rfind("NIfTI", 0) == 0)
        return "from the " + kind + " sform/qform";
    if (kind.rfind("DICOM", 0) == 0)
        return "from DICOM Image Orientation/Position (Patient)";
    return "from the " + kind + "'s axes";
}

} // namespace

PatientAxes axes_of_code(const std::string &code, const std::string &subject)
{
    const std::string what = "expected three letters, one each of R/L, A/P and S/I (e.g. RAS, LPS, RPI), got '" + code + "'";
    if (code.size() != 3)
        throw Error(subject, what);
    PatientAxes axes{};
    bool used[3] = {false, false, false};
    for (size_t a = 0; a < 3; ++a) {
        const char c = static_cast<char>(std::toupper(static_cast<unsigned char>(code[a])));
        int axis = -1;
        double sign = 0.0;
        for (int k = 0; k < 3; ++k) {
            if (c == plus_letter[k]) axis = k, sign = 1.0;
            if (c == minus_letter[k]) axis = k, sign = -1.0;
        }
        if (axis < 0)
            throw Error(subject, what);
        if (used[axis])
            throw Error(subject, "'" + code + "' names the " + std::string(1, minus_letter[axis]) + "/"
                                     + std::string(1, plus_letter[axis]) + " direction twice; " + what);
        used[axis] = true;
        axes[static_cast<size_t>(axis)][a] = sign;
    }
    return axes;
}

std::string code_of_axes(const PatientAxes &axes, bool &oblique)
{
    std::string code;
    oblique = false;
    for (size_t a = 0; a < 3; ++a) {
        size_t best = 0;
        for (size_t r = 1; r < 3; ++r)
            if (std::fabs(axes[r][a]) > std::fabs(axes[best][a]))
                best = r;
        code += axes[best][a] >= 0.0 ? plus_letter[best] : minus_letter[best];
        if (std::fabs(std::fabs(axes[best][a]) - 1.0) > 1e-6)
            oblique = true;
    }
    return code;
}

PatientAxes checked_axes(const std::array<std::array<double, 3>, 3> &direction, const std::string &subject,
                         const std::string &field)
{
    std::array<glm::dvec3, 3> unit;
    for (size_t a = 0; a < 3; ++a) {
        const glm::dvec3 d(direction[a][0], direction[a][1], direction[a][2]);
        const double n = glm::length(d);
        if (!std::isfinite(n))
            throw Error(subject, field + ": the direction of axis " + std::to_string(a)
                                     + " is not a finite vector, so the patient's orientation is unknown");
        if (!(n > 0.0))
            throw Error(subject, field + ": the direction of axis " + std::to_string(a)
                                     + " is the zero vector, so the patient's orientation is unknown");
        unit[a] = d / n;
    }
    // Volume of the unit parallelepiped: 1 for orthogonal axes, 0 for parallel ones.
    const double det = glm::dot(unit[0], glm::cross(unit[1], unit[2]));
    if (!(std::fabs(det) > 1e-3))
        throw Error(subject, field + ": the three axis directions are (nearly) parallel or in one plane, so the "
                                     "patient's orientation is unknown");
    PatientAxes out{};
    for (size_t a = 0; a < 3; ++a)
        for (size_t r = 0; r < 3; ++r)
            out[r][a] = unit[a][static_cast<int>(r)];
    return out;
}

bool Orientation::left_handed() const
{
    const glm::dvec3 x(axes[0][0], axes[1][0], axes[2][0]), y(axes[0][1], axes[1][1], axes[2][1]),
        z(axes[0][2], axes[1][2], axes[2][2]);
    return glm::dot(x, glm::cross(y, z)) < 0.0;
}

std::string Orientation::line() const
{
    return code + (oblique ? " (oblique; nearest axes)" : "") + " (" + source + ")"
         + (left_handed() ? "; left-handed axes: the image is mirrored left-right to show the patient, not its mirror image" : "");
}

Orientation resolve_orientation(const std::optional<PatientAxes> &file_axes, const std::string &kind,
                                const std::string &orient_text)
{
    Orientation o;
    if (!orient_text.empty()) {
        o.axes = axes_of_code(orient_text, "--orient");
        o.source = "--orient";
        if (file_axes) {
            bool oblique = false;
            o.source += "; the file's own axes, " + code_of_axes(*file_axes, oblique) + ", are not used";
        }
    } else if (file_axes && kind != "raw" && kind != "built-in") {
        o.axes = *file_axes;
        o.from_file = true;
        o.source = source_of(kind, true);
    } else {
        o.axes = axes_of_code(raw_default_orientation, "raw default");
        o.source = source_of(kind, false);
    }
    o.code = code_of_axes(o.axes, o.oblique);
    return o;
}

} // namespace vsh
