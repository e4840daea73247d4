// render_source.hpp - what VOLUME names on the command line: a built-in, the CT head, a raw/NRRD/.vshn file, a slice stack or a DICOM series.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "base/volume.hpp"
#include "io/nvol_io.hpp"

namespace vsh {

struct VolumeArgs {
    std::vector<std::string> inputs;  // one name, or several slice files
    std::string dims, type, endian = "little"; // raw only
    std::string aspect;               // empty: the file's own spacing (raw, stacks: 1:1:1)
    std::string shared_dir;           // for "cthead"; empty: $VSH_SHARED_DIR, else ../shared
    std::string header_bytes;         // raw only: --header-bytes N, bytes before the samples
};

struct LoadedVolume {
    std::optional<Volume> volume;          // scalar samples ...
    std::optional<NormalizedVolume> words; // ... or only normalized voxels (.vshn)
    std::string kind;                      // "built-in", "raw", "NRRD", "NIfTI-1", "NIfTI-2", "slice stack", "DICOM series", ".vshn"
    std::string note;                      // what the reader had to decide (NIfTI scaling), or empty
    std::array<double, 3> aspect{1, 1, 1}; // the spacing in use

    std::string description() const; // "cthead: raw 256x256x113 s16, spacing 1:1:2"
};

// Reads what args.inputs names, in this order of tests: a built-in name (make_builtin's, and
// "cthead" from the shared folder); with --dims, a raw file; a folder (DICOM files in it, else
// its images as a slice stack); *.nrrd / *.nhdr; *.vshn; a DICOM file; an image file (one slice,
// or one per subimage); several files: a DICOM series or a slice stack, whichever they all are.
// Throws Error naming the file or option at fault.
LoadedVolume load_volume(const VolumeArgs &args);

} // namespace vsh
