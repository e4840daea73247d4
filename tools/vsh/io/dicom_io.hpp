// dicom_io.hpp - DICOM series as volumes, through DCMTK: slices ordered by position (else by name), modality values.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "base/volume.hpp"

namespace vsh {

// True for a DICOM file: "DICM" after the 128-byte preamble, or (preamble-less files) a
// .dcm, .dicom or .ima name.  DICOMDIR files are not slices and give false.
bool is_dicom_file(const std::string &path);

// The DICOM files of a folder (see is_dicom_file), in natural order of their names.
std::vector<std::string> list_dicom_files(const std::string &folder);

// What orders one slice: its position along the slice normal (ImagePositionPatient projected on
// the normal of ImageOrientationPatient, else ImagePositionPatient's z, else SliceLocation).
struct SliceKey {
    std::string file;
    bool has_position = false;
    double position = 0.0;
};

// The read order of a series: by position when every slice has one (two slices at the same
// position are an error naming both files), by natural file-name order when none has; a series
// where only some slices carry a position is an error naming a file without one.
std::vector<size_t> order_series(const std::vector<SliceKey> &slices);

// Reads a DICOM series (or one multi-frame file) into a volume: pixels are the modality values
// (Rescale Slope/Intercept applied) as DCMTK computes them, stored as u8, u16 or s16, whichever
// holds every value; spacing from PixelSpacing and the slice positions.  JPEG, JPEG-LS and RLE
// compressed files are decoded.  Throws Error(file, ...) naming the file at fault.
Volume read_dicom_series(const std::vector<std::string> &files, const std::string &name);

} // namespace vsh
