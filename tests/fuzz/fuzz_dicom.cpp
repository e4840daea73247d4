// fuzz_dicom.cpp - libFuzzer target: the input as one .dcm file through read_dicom_series (the nesting pre-walk, then DCMTK).
//
// Every failure must be a vsh::Error (never a crash, a stack overflow in DCMTK's recursive
// sequence reader, or an allocation the header's sizes ask for); a volume read must pass
// fuzz::check_volume.
#include "base/error.hpp"
#include "io/dicom_io.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const std::string path = fuzz::write_input("input.dcm", data, size);
    try {
        fuzz::check_volume(vsh::read_dicom_series({path}, "input"), "read_dicom_series");
    } catch (const vsh::Error &) {
    }
    return 0;
}
