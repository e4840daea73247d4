// render_source.cpp - dispatch from a VOLUME argument to the reader that understands it, with the spacing override.
#include "render/render_source.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <system_error>

#include "base/error.hpp"
#include "base/parse.hpp"
#include "base/progress.hpp"
#include "io/dicom_io.hpp"
#include "io/generate.hpp"
#include "io/nifti_io.hpp"
#include "io/nrrd_io.hpp"
#include "io/raw_io.hpp"
#include "io/shared_data.hpp"
#include "io/stack_io.hpp"

namespace vsh {
namespace {

std::string lower_ext(const std::string &path)
{
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

std::string stem_of(const std::string &path)
{
    std::filesystem::path p(path);
    if (!p.has_filename())
        p = p.parent_path(); // "dir/"
    return p.stem().string();
}

std::vector<std::string> sorted_by_name(std::vector<std::string> files)
{
    std::stable_sort(files.begin(), files.end(), [](const std::string &a, const std::string &b) {
        return natural_less(std::filesystem::path(a).filename().string(), std::filesystem::path(b).filename().string());
    });
    return files;
}

bool is_builtin(const std::string &name)
{
    const auto &n = builtin_names();
    return name == "cthead" || std::find(n.begin(), n.end(), name) != n.end();
}

} // namespace

std::string LoadedVolume::description() const
{
    std::string s;
    std::ostringstream sp;
    sp << aspect[0] << ':' << aspect[1] << ':' << aspect[2];
    if (volume)
        s = volume->name + ": " + kind + " " + volume->dims_string() + " " + scalar_name(volume->type);
    else if (words)
        s = words->name + ": " + kind + " " + words->dims_string() + " normalized voxels";
    return s + ", spacing " + sp.str() + (note.empty() ? "" : "; " + note);
}

LoadedVolume load_volume(const VolumeArgs &a)
{
    if (a.inputs.empty())
        throw Error("VOLUME", "no volume given");
    const bool raw_args = !a.dims.empty() || !a.type.empty();
    if (!a.header_bytes.empty() && !raw_args)
        throw Error("--header-bytes", "only means something with a raw file (--dims and --type)");
    LoadedVolume out;
    bool aspect_given_to_reader = false;
    const std::string &first = a.inputs.front();
    std::error_code ec;

    if (a.inputs.size() == 1 && is_builtin(first) && !std::filesystem::exists(first, ec)) {
        if (raw_args)
            throw Error("--dims", "only means something with a raw file, not the built-in '" + first + "'");
        out.kind = "built-in";
        if (first == "cthead") {
            const std::filesystem::path ct = cthead_path(shared_dir(a.shared_dir));
            if (!std::filesystem::exists(ct, ec))
                throw Error(ct.string(), "the CT head is not there (set --shared or VSH_SHARED_DIR)");
            progress("reading " + ct.string());
            out.volume = read_cthead(ct);
            out.kind = "raw";
        } else {
            out.volume = make_builtin(first, "VOLUME");
        }
    } else if (raw_args) {
        if (a.inputs.size() != 1)
            throw Error("--dims", "a raw volume is one file; got " + std::to_string(a.inputs.size()));
        std::optional<Volume> v =
            read_raw_option({first, a.dims, a.type, a.endian, a.aspect.empty() ? "1:1:1" : a.aspect, a.header_bytes});
        out.volume = std::move(*v);
        out.kind = "raw";
        aspect_given_to_reader = true;
    } else if (a.inputs.size() == 1 && std::filesystem::is_directory(first, ec)) {
        const std::vector<std::string> dicom = list_dicom_files(first);
        if (!dicom.empty()) {
            progress("reading the DICOM series in " + first + " (" + std::to_string(dicom.size()) + " files)");
            out.volume = read_dicom_series(dicom, stem_of(first));
            out.kind = "DICOM series";
        } else {
            const std::vector<std::string> images = list_image_files(first);
            if (images.empty())
                throw Error(first, "holds no DICOM files and no image files OpenImageIO reads");
            progress("reading the slice stack in " + first + " (" + std::to_string(images.size()) + " images, by name)");
            out.volume = read_slice_stack(images, stem_of(first), {1, 1, 1});
            out.kind = "slice stack";
        }
    } else if (a.inputs.size() == 1) {
        if (!std::filesystem::exists(first, ec)) // ec: a symlink loop (ELOOP), a folder not searchable, ...
            throw Error(first, ec ? ec.message() : "no such file, folder or built-in volume");
        const std::string ext = lower_ext(first);
        if (is_nrrd_name(first)) {
            out.volume = read_nrrd(first);
            out.kind = "NRRD";
        } else if (is_nifti_name(first)) {
            NiftiVolume n = read_nifti(first);
            out.volume = std::move(n.volume);
            out.kind = n.format;
            out.note = n.note;
        } else if (ext == ".vshn") {
            out.words = read_nvol(first);
            out.kind = ".vshn";
            if (out.words->aspect)
                out.aspect = *out.words->aspect;
        } else if (is_dicom_file(first)) {
            out.volume = read_dicom_series({first}, stem_of(first));
            out.kind = "DICOM file";
        } else if (ext == ".raw") {
            throw Error(first, "a raw volume needs --dims and --type (and --endian, --aspect)");
        } else if (is_image_name(first)) {
            out.volume = read_slice_stack({first}, stem_of(first), {1, 1, 1});
            out.kind = "image";
        } else {
            throw Error(first, "unknown kind of volume (known: .raw with --dims/--type, .nrrd, .nhdr, .nii, .nii.gz, "
                               ".vshn, DICOM, images, folders of them)");
        }
    } else {
        const bool all_dicom = std::all_of(a.inputs.begin(), a.inputs.end(), [](const std::string &f) {
            std::error_code e;
            return std::filesystem::is_regular_file(f, e) && is_dicom_file(f);
        });
        if (all_dicom) {
            out.volume = read_dicom_series(a.inputs, stem_of(first));
            out.kind = "DICOM series";
        } else {
            for (const std::string &f : a.inputs)
                if (!std::filesystem::exists(f, ec))
                    throw Error(f, ec ? ec.message() : "no such file");
                else if (!is_image_name(f) && !is_dicom_file(f))
                    throw Error(f, "is neither an image OpenImageIO reads nor a DICOM file");
            out.volume = read_slice_stack(sorted_by_name(a.inputs), stem_of(first), {1, 1, 1});
            out.kind = "slice stack";
        }
    }

    if (!a.aspect.empty() && !aspect_given_to_reader) {
        const auto aspect = parse_aspect(a.aspect, "--aspect");
        if (out.volume)
            out.volume->aspect = aspect;
        if (out.words)
            out.words->aspect = aspect;
        out.aspect = aspect;
    }
    if (out.volume)
        out.aspect = out.volume->aspect;
    return out;
}

} // namespace vsh
