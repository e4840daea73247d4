#!/usr/bin/env python3
# make_files.py - writes the tiny bad input files of tests/badinput/files/ (run once; the files are committed; DICOM through DCMTK's dump2dcm).
import os
import shutil
import struct
import subprocess
import tempfile
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
FILES = os.path.join(HERE, "files")


def put(name, data):
    path = os.path.join(FILES, name)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def png(width, height, pixels, colour_type=0):
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)
    bpp = 3 if colour_type == 2 else 1
    rows = b"".join(b"\0" + pixels[y * width * bpp:(y + 1) * width * bpp] for y in range(height))
    ihdr = struct.pack(">IIBBBBB", width, height, 8, colour_type, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b"")


def fnv1a_words(words):
    h = 2166136261
    for w in words:
        for shift in (24, 16, 8, 0):
            h ^= (w >> shift) & 0xFF
            h = (h * 16777619) & 0xFFFFFFFF
    return h


def vshn_header(nx, ny, nz, checksum, order=0, version=1, fmt=1, reserved=0, dims_fmt=">III"):
    return (b"VSHNVOL" + bytes([version, order, fmt, 0, 0]) + struct.pack(dims_fmt, nx, ny, nz)
            + struct.pack(">I", checksum) + struct.pack(">I", reserved))


if os.path.isdir(FILES):
    shutil.rmtree(FILES)
os.makedirs(FILES)

# ---- raw
put("raw_100_bytes.raw", bytes(100))          # 8x8x8 u8 needs 512
put("raw_600_bytes.raw", bytes(600))          # padded
put("raw_512_bytes.raw", bytes(512))          # right for 8x8x8 u8; used with limits
put("raw_empty.raw", b"")                     # for dimensions whose byte count overflows

# ---- NRRD
nrrd_head = "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 8 8 8\nencoding: raw\n"
put("nrrd_truncated.nrrd", nrrd_head + "\n" + "x" * 10)
put("nrrd_lies_huge.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 100000 100000 100000\nencoding: raw\n\n" + "x" * 16)
put("nrrd_size_beyond_64_bits.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 3 288888888888888888888888888 2\nencoding: raw\n\n" + "\x01" * 8)  # found by fuzz_nrrd
put("nrrd_float.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 1 1 1\nendian: little\nencoding: raw\n\n" + "\0" * 4)
put("nrrd_bad_magic.nrrd", "NRRX0004\ntype: uchar\ndimension: 3\nsizes: 1 1 1\nencoding: raw\n\nx")
put("nrrd_zero_size.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 0 2 2\nencoding: raw\n\n")
put("nrrd_negative_size.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: -2 2 2\nencoding: raw\n\nxxxxxxxx")
put("nrrd_5d.nrrd", "NRRD0004\ntype: uchar\ndimension: 5\nsizes: 1 1 1 1 2\nencoding: raw\n\nxx")
put("nrrd_dev_zero.nhdr", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 64 64 64\nencoding: raw\ndata file: /dev/zero\n")
put("nrrd_no_data_file.nhdr", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\ndata file: not_there.raw\n")
put("nrrd_bad_endian.nrrd", "NRRD0004\ntype: short\ndimension: 3\nsizes: 1 1 1\nendian: middle\nencoding: raw\n\nxx")
put("nrrd_bad_gzip.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 4 4\nencoding: gzip\n\n" + "not gzip at all")
put("nrrd_empty.nrrd", b"")
put("nrrd_no_type.nrrd", "NRRD0004\ndimension: 3\nsizes: 1 1 1\nencoding: raw\n\nx")

# ---- .vshn
two = [0x01020304, 0x05060708]
ok_payload = b"".join(struct.pack(">I", w) for w in two)
put("vshn_ok_2x1x1.vshn", vshn_header(2, 1, 1, fnv1a_words(two)) + ok_payload)
put("vshn_truncated.vshn", vshn_header(4, 4, 4, 0) + bytes(20))
put("vshn_short_header.vshn", b"VSHNVOL\x01\0\x01")
put("vshn_bad_magic.vshn", b"VSHNVOX" + vshn_header(2, 1, 1, fnv1a_words(two))[7:] + ok_payload)
put("vshn_order_code_2.vshn", vshn_header(2, 1, 1, fnv1a_words(two), order=2) + ok_payload)
put("vshn_payload_order_wrong.vshn",
    vshn_header(2, 1, 1, fnv1a_words(two), order=0) + b"".join(struct.pack("<I", w) for w in two))
put("vshn_le_header.vshn", vshn_header(2, 1, 1, fnv1a_words(two), dims_fmt="<III") + ok_payload)
put("vshn_zero_dim.vshn", vshn_header(2, 0, 1, 0))
put("vshn_overflow.vshn", vshn_header(0xFFFFFFFF, 0xFFFFFFFF, 0xFFFFFFFF, 0) + bytes(8))
put("vshn_version_3.vshn", vshn_header(2, 1, 1, fnv1a_words(two), version=3) + ok_payload)
# version 2 with its spacing bytes left zero
put("vshn_v2_zero_spacing.vshn", vshn_header(2, 1, 1, fnv1a_words(two), version=2) + ok_payload)
put("vshn_reserved.vshn", vshn_header(2, 1, 1, fnv1a_words(two), reserved=7) + ok_payload)
put("vshn_format_9.vshn", vshn_header(2, 1, 1, fnv1a_words(two), fmt=9) + ok_payload)

# ---- scene JSON
material = '{"ka": 0.1, "kd": 0.9, "colour": [200, 200, 200]}'
def scene(extra="", volume='{"builtin": "sphere"}', materials=None, classification="{}"):
    return ('{"volume": %s, "classification": %s, "materials": [%s]%s}\n'
            % (volume, classification, materials or material, extra))
put("scene_nan.json", scene(', "ambient": NaN'))
put("scene_infinity.json", scene(', "ambient": Infinity'))
put("scene_overflow.json", scene(', "lights": [{"direction": [1e999, 0, 0]}]'))
put("scene_zero_light.json", scene(', "lights": [{"direction": [0, 0, 0]}]'))
put("scene_tiny_light.json", scene(', "lights": [{"direction": [1e-320, 0, 0]}]'))
put("scene_unknown_key.json", scene(', "lihgts": []'))
put("scene_gradient_filter.json", scene(', "gradient_filter": "zucker"'))
put("scene_supersample.json", scene(', "supersample": 8'))
put("scene_unknown_material_key.json", scene(materials='{"ka": 0.1, "kd": 0.9, "colour": [1, 2, 3], "shine": 4}'))
put("scene_duplicate_key.json", scene(', "ambient": 0.5, "ambient": 0.7'))
put("scene_truncated.json", scene()[:40])
put("scene_empty.json", "")
put("scene_ka_range.json", scene(materials='{"ka": -0.5, "kd": 0.9, "colour": [1, 2, 3]}'))
put("scene_zero_view.json", scene(', "view": [0, 0, 0]'))
put("scene_string_number.json", scene(', "ambient": "NaN"'))
put("scene_transfer_unsorted.json", scene(', "transfer": {"opacity": "50:0,20:1"}'))
put("scene_transfer_number.json", scene(', "transfer": {"window": 40}'))
put("scene_raw_lies.json", scene(volume='{"path": "raw_100_bytes.raw", "dims": [64, 64, 64], "type": "u8"}'))
put("scene_no_volume_file.json", scene(volume='{"path": "not_there.raw", "dims": [2, 2, 2], "type": "u8"}'))
put("scene_nrrd_folder.json", scene(volume='{"path": "stack_empty", "format": "nrrd"}'))

# ---- slice stacks
grey = bytes((x * 7) & 0xFF for x in range(24))
os.makedirs(os.path.join(FILES, "stack_empty"))
put("stack_empty/.keep", "")  # hidden: the folder holds no image
put("stack_mixed/s1.png", png(6, 4, grey))
put("stack_mixed/s2.png", png(6, 4, grey))
put("stack_mixed/s3.png", png(7, 4, grey + bytes(4)))
put("stack_gap/slice_001.png", png(6, 4, grey))
put("stack_gap/slice_002.png", png(6, 4, grey))
put("stack_gap/slice_004.png", png(6, 4, grey))
put("stack_truncated/s1.png", png(6, 4, grey))
put("stack_truncated/s2.png", png(6, 4, grey)[:40])
put("stack_not_images/notes.txt", "no images here\n")
put("stack_not_images/data.csv", "1,2,3\n")
put("garbage.png", b"\x5a" * 64)
put("colour.png", png(2, 2, bytes([255, 0, 0, 0, 255, 0, 0, 0, 255, 9, 9, 9]), colour_type=2))
put("notes.xyz", "not a volume\n")
put("zero_size.png", png(0, 0, b""))

# ---- DICOM (dump2dcm from DCMTK): a series with a missing slice, mixed sizes, garbage
def dicom(name, rows, cols, z, sop, iop="1\\0\\0\\0\\1\\0"):
    pixels = " ".join("%04x" % ((i * 11) & 0xFFFF) for i in range(rows * cols))
    dump = "\n".join([
        "(0008,0016) UI [1.2.840.10008.5.1.4.1.1.2]",
        "(0008,0018) UI [1.2.3.4.%d]" % sop,
        "(0008,0060) CS [CT]",
        "(0020,000d) UI [1.2.3.4]",
        "(0020,000e) UI [1.2.3.4.1]",
        "(0020,0032) DS [0\\0\\%g]" % z,
        "(0020,0037) DS [%s]" % iop,
        "(0028,0002) US 1",
        "(0028,0004) CS [MONOCHROME2]",
        "(0028,0010) US %d" % rows,
        "(0028,0011) US %d" % cols,
        "(0028,0030) DS [1\\1]",
        "(0028,0100) US 16",
        "(0028,0101) US 16",
        "(0028,0102) US 15",
        "(0028,0103) US 0",
        "(7fe0,0010) OW " + pixels.replace(" ", "\\"),
    ]) + "\n"
    with tempfile.NamedTemporaryFile("w", suffix=".dump", delete=False) as t:
        t.write(dump)
    out = os.path.join(FILES, name)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    subprocess.run(["dump2dcm", "--quiet", "--write-file", "--write-xfer-little", t.name, out], check=True)
    os.unlink(t.name)

for i, z in enumerate([0.0, 2.0, 6.0, 8.0]):  # 4.0 is missing
    dicom("dicom_gap/im%d.dcm" % (i + 1), 4, 4, z, 10 + i)
for i, z in enumerate([0.0, 2.0, 4.0]):
    dicom("dicom_mixed/im%d.dcm" % (i + 1), 4, 4 if i < 2 else 5, z, 20 + i)
put("dicom_garbage.dcm", b"\0" * 128 + b"DICM" + b"\xff" * 40)

# ---- round two (issue 21): nesting, NRRD header walkarounds, DICOM sizes
put("scene_deep_nesting.json", '{"volume": ' + "[" * 10000 + "]" * 10000 + "}")
put("scene_deep_objects.json", '{"volume": ' + '{"a": ' * 5000 + "1" + "}" * 5000 + "}")
nrrd_u8 = "NRRD0004\ntype: uchar\ndimension: 3\n"
put("nrrd_data_file_two_spaces.nhdr", nrrd_u8 + "sizes: 64 64 64\nencoding: raw\ndata file:  /dev/zero\n")
put("nrrd_data_file_tab.nhdr", nrrd_u8 + "sizes: 64 64 64\nencoding: raw\ndatafile:\t/dev/zero\n")
put("nrrd_data_file_stdin.nhdr", nrrd_u8 + "sizes: 2 2 2\nencoding: raw\ndata file: -\n")
put("nrrd_padded_data_file.nhdr", "NRRD0004\n" + ("# " + "p" * 600 + "\n") * 120 + "type: uchar\ndimension: 3\nsizes: 64 64 64\n"
    "encoding: raw\ndata file: /dev/zero\n")
put("nrrd_padded_sizes.nrrd", "NRRD0004\n" + ("# " + "p" * 600 + "\n") * 120 + "type: uchar\ndimension: 3\n"
    "sizes: 2048 2048 2048\nencoding: raw\n\n" + "x" * 16)
put("nrrd_cr_lines.nrrd", "NRRD0004\rtype: uchar\rdimension: 3\rsizes: 100000 100000 100000\rencoding: raw\r\rxxxx")
put("nrrd_sizes_no_space.nrrd", nrrd_u8 + "sizes:100000 100000 100000\nencoding: raw\n\nxxxx")
put("nrrd_key_values.nrrd", "NRRD0004\n" + "k:=v\n" * 5000 + "type: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n\n" + "x" * 8)
put("nrrd_header_endless.nrrd", "NRRD0004\ntype: uchar\n" + ("# " + "e" * 600 + "\n") * 500)
# one line longer than Teem's 1 KiB message buffer can quote
put("nrrd_long_line.nrrd", "NRRD0004\ntype: uchar\n# " + "p" * 2000 + "\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n\n" + "x" * 8)
put("nrrd_sizes_plus_word.nrrd", nrrd_u8 + "sizes: 8 8 8x\nencoding: raw\n\n" + "x" * 512)
put("nrrd_pnm_inside.nrrd", "P5\n100000 100000\n255\n" + "x" * 16)
put("nrrd_huge_space_direction.nrrd", nrrd_u8 + "sizes: 2 2 2\nspace dimension: 3\n"
    "space directions: (1e308,1e308,0) (0,1,0) (0,0,1)\nencoding: raw\n\n" + "x" * 8)
put("nrrd_byte_skip_huge.nrrd", nrrd_u8 + "sizes: 2 2 2\nbyte skip: 1e300\nencoding: raw\n\n" + "x" * 8)
put("scene_nrrd_byte_skip.json", scene(volume='{"path": "nrrd_byte_skip_huge.nrrd", "format": "nrrd"}'))
put("nrrd_line_skip_bad.nrrd", nrrd_u8 + "sizes: 2 2 2\nline skip: 2.5\nencoding: raw\n\n" + "x" * 8)


# DICOM written byte by byte (explicit VR little endian), for what dump2dcm cannot write.
def element(group, elem, vr, value):
    if vr in ("OB", "OW", "SQ", "UN", "UT"):
        return struct.pack("<HH2sHI", group, elem, vr.encode(), 0, len(value)) + value
    return struct.pack("<HH2sH", group, elem, vr.encode(), len(value)) + value


def dicom_bytes(dataset, xfer="1.2.840.10008.1.2.1"):
    def ui(text):
        b = text.encode()
        return b + b"\0" * (len(b) % 2)
    meta = (element(2, 1, "OB", b"\0\1") + element(2, 2, "UI", ui("1.2.840.10008.5.1.4.1.1.2"))
            + element(2, 3, "UI", ui("1.2.3.4.99")) + element(2, 0x10, "UI", ui(xfer)))
    meta = element(2, 0, "UL", struct.pack("<I", len(meta))) + meta
    return b"\0" * 128 + b"DICM" + meta + dataset


image_head = (element(0x28, 2, "US", struct.pack("<H", 1)) + element(0x28, 4, "CS", b"MONOCHROME2 ")
              + element(0x28, 0x10, "US", struct.pack("<H", 4)) + element(0x28, 0x11, "US", struct.pack("<H", 4))
              + element(0x28, 0x100, "US", struct.pack("<H", 16)) + element(0x28, 0x101, "US", struct.pack("<H", 16))
              + element(0x28, 0x102, "US", struct.pack("<H", 15)) + element(0x28, 0x103, "US", struct.pack("<H", 0)))
levels = 10000
open_sq = struct.pack("<HH2sHI", 0x40, 0xA730, b"SQ", 0, 0xFFFFFFFF) + struct.pack("<HHI", 0xFFFE, 0xE000, 0xFFFFFFFF)
close_sq = struct.pack("<HHI", 0xFFFE, 0xE00D, 0) + struct.pack("<HHI", 0xFFFE, 0xE0DD, 0)
put("dicom_deep_nesting.dcm", dicom_bytes(open_sq * levels + close_sq * levels + image_head
                                          + element(0x7FE0, 0x10, "OW", bytes(32))))
# The same nesting with defined lengths (no delimiters to count), built from the inside out.
inner = b""
for _ in range(5000):
    item = struct.pack("<HHI", 0xFFFE, 0xE000, len(inner)) + inner
    inner = struct.pack("<HH2sHI", 0x40, 0xA730, b"SQ", 0, len(item)) + item
put("dicom_deep_defined.dcm", dicom_bytes(inner + image_head + element(0x7FE0, 0x10, "OW", bytes(32))))
put("dicom_pixels_truncated.dcm", dicom_bytes(image_head + element(0x7FE0, 0x10, "OW", bytes(2))))
put("dicom_frames_huge.dcm", dicom_bytes(element(0x28, 8, "IS", b"99999999999 ") + image_head
                                         + element(0x7FE0, 0x10, "OW", bytes(32))))
put("dicom_deflated.dcm", dicom_bytes(b"\x01\x02", xfer="1.2.840.10008.1.2.1.99"))

# ---- NIfTI-1 (.nii): a 348-byte header, 4 extension bytes, the data at vox_offset 352
def nifti1(dims, datatype=2, bitpix=8, data=b"", magic=b"n+1\0", slope=0.0, inter=0.0, vox_offset=352.0):
    h = bytearray(348)
    struct.pack_into("<i", h, 0, 348)
    struct.pack_into("<8h", h, 40, len(dims), *(list(dims) + [1] * (7 - len(dims))))
    struct.pack_into("<hh", h, 70, datatype, bitpix)
    struct.pack_into("<8f", h, 76, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0)
    struct.pack_into("<fff", h, 108, vox_offset, slope, inter)
    h[344:348] = magic
    return bytes(h) + b"\0" * 4 + data


put("nifti_truncated.nii", nifti1((8, 8, 8), data=b"x" * 10))
put("nifti_lies_huge.nii", nifti1((30000, 30000, 30000), data=b"x" * 16))
put("nifti_4d.nii", nifti1((2, 2, 2, 3), data=b"x" * 24))
put("nifti_rgb.nii", nifti1((2, 2, 2), datatype=128, bitpix=24, data=b"x" * 24))
put("nifti_bad_magic.nii", nifti1((2, 2, 2), data=b"x" * 8, magic=b"x+1\0"))
put("nifti_short_header.nii", nifti1((2, 2, 2))[:100])
put("nifti_inf_inter.nii", nifti1((2, 2, 2), data=b"x" * 8, slope=2.0, inter=float("inf")))
put("nifti_bad_gzip.nii.gz", b"\x1f\x8b\x08\x00" + b"not gzip data at all")
put("nifti_zero_dim.nii", nifti1((2, 0, 2), data=b"x" * 8))

# ---- orientation (issue 16): degenerate patient axes in NRRD, NIfTI and DICOM
lps = nrrd_u8 + "sizes: 2 2 2\nspace: left-posterior-superior\n"
put("nrrd_space_parallel.nrrd", lps + "space directions: (1,0,0) (2,0,0) (0,0,1)\nencoding: raw\n\n" + "x" * 8)
put("nrrd_space_zero.nrrd", lps + "space directions: (1,0,0) (0,1,0) (0,0,0)\nencoding: raw\n\n" + "x" * 8)
put("nrrd_space_flat.nrrd", lps + "space directions: (1,0,0) (0,1,0) (1,1,0)\nencoding: raw\n\n" + "x" * 8)


def nifti1_sform(columns):
    h = bytearray(nifti1((2, 2, 2), data=b"x" * 8))
    struct.pack_into("<hh", h, 252, 0, 1)  # qform_code 0, sform_code 1 (scanner)
    for row in range(3):
        struct.pack_into("<4f", h, 280 + 16 * row, *[columns[c][row] for c in range(3)], 0.0)
    return bytes(h)


put("nifti_sform_zero_column.nii", nifti1_sform([(1, 0, 0), (0, 0, 0), (0, 0, 1)]))
put("nifti_sform_parallel.nii", nifti1_sform([(1, 0, 0), (0, 1, 0), (0, 3, 0)]))
for i, z in enumerate([0.0, 2.0]):
    dicom("dicom_iop_parallel/im%d.dcm" % (i + 1), 4, 4, z, 40 + i, iop="1\\0\\0\\1\\0\\0")
    dicom("dicom_iop_mixed/im%d.dcm" % (i + 1), 4, 4, z, 50 + i, iop="1\\0\\0\\0\\1\\0" if i == 0 else "0\\1\\0\\1\\0\\0")
# ---- round two, part 2: an axis over the renderer's 4096, refused from the header before decoding
put("image_wide.png", png(5000, 2, bytes(10000)))
put("nrrd_axis_over.nrrd", nrrd_u8 + "sizes: 5000 2 2\nencoding: raw\n\n" + "x" * 16)
wide_head = image_head.replace(element(0x28, 0x11, "US", struct.pack("<H", 4)), element(0x28, 0x11, "US", struct.pack("<H", 5000)))
put("dicom_axis_over.dcm", dicom_bytes(wide_head + element(0x7FE0, 0x10, "OW", bytes(32))))
# a symlink loop: its error must say so (ELOOP), not "no such file"
for link, target in (("loop_a.png", "loop_b.png"), ("loop_b.png", "loop_a.png")):
    if os.path.lexists(os.path.join(FILES, link)):
        os.unlink(os.path.join(FILES, link))
    os.symlink(target, os.path.join(FILES, link))
