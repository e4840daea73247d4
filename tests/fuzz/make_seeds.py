#!/usr/bin/env python3
# make_seeds.py - writes the small seed inputs of tests/fuzz/corpus/<target>/ (run once; the files are committed).
import gzip
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))


def put(target, name, data):
    folder = os.path.join(HERE, "corpus", target)
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def png(width, height, pixels, colour_type=0, depth=8):
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)
    bpp = {0: 1, 2: 3, 4: 2}[colour_type] * depth // 8
    rows = b"".join(b"\0" + pixels[y * width * bpp:(y + 1) * width * bpp] for y in range(height))
    ihdr = struct.pack(">IIBBBBB", width, height, depth, colour_type, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b"")


def tiff(width, height, pixels, bits=8):
    # little-endian, one strip, uncompressed, grey
    entries = [(256, 3, 1, width), (257, 3, 1, height), (258, 3, 1, bits), (259, 3, 1, 1), (262, 3, 1, 1),
               (273, 4, 1, 8), (277, 3, 1, 1), (278, 3, 1, height), (279, 4, 1, len(pixels))]
    ifd_offset = 8 + len(pixels)
    ifd = struct.pack("<H", len(entries))
    for tag, kind, count, value in entries:
        ifd += struct.pack("<HHI", tag, kind, count) + (struct.pack("<HH", value, 0) if kind == 3 else struct.pack("<I", value))
    ifd += struct.pack("<I", 0)
    return b"II*\0" + struct.pack("<I", ifd_offset) + pixels + ifd


def fnv1a_words(words):
    h = 2166136261
    for w in words:
        for shift in (24, 16, 8, 0):
            h ^= (w >> shift) & 0xFF
            h = (h * 16777619) & 0xFFFFFFFF
    return h


def vshn(nx, ny, nz, words, order=0):
    header = b"VSHNVOL\x01" + bytes([order, 1, 0, 0]) + struct.pack(">IIII", nx, ny, nz, fnv1a_words(words)) + b"\0" * 4
    fmt = ">" if order == 0 else "<"
    return header + b"".join(struct.pack(fmt + "I", w) for w in words)


# raw: nx ny nz (uint32 LE), flags, limit (uint32 LE), payload
def raw(nx, ny, nz, flags, limit, payload):
    return struct.pack("<IIIBI", nx, ny, nz, flags, limit) + payload

put("raw", "u8_2x2x2", raw(2, 2, 2, 0, 0, bytes(range(8))))
put("raw", "s16_big_3x1x2", raw(3, 1, 2, 3 | 4, 0, bytes(range(12))))
put("raw", "u16_short", raw(4, 4, 4, 2, 0, bytes(10)))
put("raw", "over_limit", raw(8, 8, 8, 0, 100, bytes(512)))
put("raw", "parsers", raw(0, 0, 0, 8, 0, b"256x256x113"))
put("raw", "parsers_vector", raw(0, 0, 0, 8, 0, b"0.3,0.5,0.81"))

put("nrrd", "u8_attached.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n\n" + "\x01" * 8)
put("nrrd", "s16_big.nrrd", b"NRRD0005\ntype: short\ndimension: 3\nsizes: 2 1 2\nendian: big\nencoding: raw\nspacings: 1 1 2\n\n" + bytes(8))
put("nrrd", "ascii.nrrd", "NRRD0004\ntype: ushort\ndimension: 2\nsizes: 3 2\nencoding: ascii\n\n1 2 3\n4 5 6\n")
put("nrrd", "gzip.nrrd", b"NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 4 2\nencoding: gzip\n\n" + gzip.compress(bytes(32), mtime=0))
put("nrrd", "zlib_not_gzip.nrrd", b"NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 4 2\nencoding: gzip\n\n" + zlib.compress(bytes(32)))
put("nrrd", "space.nrrd", "NRRD0005\ntype: char\ndimension: 3\nspace: right-anterior-superior\nsizes: 2 2 1\n"
    "space directions: (1,0,0) (0,1,0) (0,0,2)\nencoding: raw\n\n" + "abcd")

put("nvol", "big_2x2x1.vshn", vshn(2, 2, 1, [0x01020304, 0xFF00FF00, 0, 0x7F7F7F7F]))
put("nvol", "little_1x1x3.vshn", vshn(1, 1, 3, [1, 2, 3], order=1))
put("nvol", "bad_checksum.vshn", vshn(1, 1, 1, [5])[:24] + b"\0\0\0\0" + b"\0" * 4 + struct.pack(">I", 5))
put("nvol", "header_only.vshn", vshn(1, 1, 1, [5])[:32])

scenes = os.path.join(HERE, "..", "..", "tools", "scenes")
for name in ("sphere.json", "cthead_raw.json", "cost_5_all.json"):
    with open(os.path.join(scenes, name), "rb") as f:
        put("scene", name, f.read())
put("scene", "raw_volume.json", '{"volume": {"path": "v.raw", "dims": [2, 2, 2], "type": "u16", "endian": "big", "aspect": [1, 1, 2]},'
    ' "classification": {"classify_shift": 4, "ranges": [{"from": 16, "to": 65535, "material": 1}]},'
    ' "materials": [{"ka": 0, "kd": 0, "colour": [0, 0, 0]}, {"ka": 0.2, "kd": 0.8, "colour": [255, 0, 0], "mag_lo": 1, "mag_hi": 9}],'
    ' "lights": [{"direction": [1, 0, 0]}], "sides": "two", "depth_cue": {"front": 1, "back": 0.5}}')
put("scene", "nrrd_volume.json", '{"volume": {"path": "missing.nrrd"}, "classification": {},'
    ' "materials": [{"ka": 0.1, "kd": 0.9, "colour": [1, 2, 3]}]}')

grey = bytes((x * 37) & 0xFF for x in range(12))
put("stack", "grey_4x3.png", b"\x00" + png(4, 3, grey))
put("stack", "grey16_2x2.png", b"\x00" + png(2, 2, bytes(8), depth=16))
put("stack", "rgb_2x2.png", b"\x06" + png(2, 2, bytes([9, 9, 9] * 4), colour_type=2))
put("stack", "grey_4x3.tif", b"\x01" + tiff(4, 3, grey))
put("stack", "grey_3x2.pgm", b"\x02" + b"P5\n3 2\n255\n" + bytes(range(6)))
put("stack", "twice_4x3.png", b"\x08" + png(4, 3, grey))

# api: flags, type, nx ny nz, shift, weights, mag_shift, then samples, map, ... (missing bytes read as 0)
put("api", "u8_4x4x4", bytes([0, 1, 3, 3, 3, 0, 1, 1, 1, 0]) + bytes((i * 29) & 0xFF for i in range(64)) + bytes(300))
put("api", "s16_3x2x5", bytes([0, 4, 2, 1, 4, 4, 2, 2, 1, 3]) + bytes((i * 53) & 0xFF for i in range(60)) + bytes(400))
put("api", "huge_dims", bytes([1, 3]) + b"\xff\xff\xff\xff" * 3)

# nifti: single-file NIfTI-1 (348-byte header, 4 extension bytes, data at 352); gzip-compressed too
def nifti1(dims, datatype, bitpix, data, slope=0.0, inter=0.0, sform=False):
    h = bytearray(348)
    struct.pack_into("<i", h, 0, 348)
    struct.pack_into("<8h", h, 40, len(dims), *(list(dims) + [1] * (7 - len(dims))))
    struct.pack_into("<hh", h, 70, datatype, bitpix)
    struct.pack_into("<8f", h, 76, 1.0, 0.9, 0.9, 1.5, 1.0, 1.0, 1.0, 1.0)
    struct.pack_into("<fff", h, 108, 352.0, slope, inter)
    h[123] = 2  # millimetres
    if sform:
        struct.pack_into("<hh", h, 252, 0, 1)
        struct.pack_into("<12f", h, 280, -0.9, 0, 0, 1, 0, -0.9, 0, 2, 0, 0, 1.5, 3)
    h[344:348] = b"n+1\0"
    return bytes(h) + b"\0" * 4 + data


put("nifti", "u8_2x2x2.nii", nifti1((2, 2, 2), 2, 8, bytes(range(0, 80, 10))))
put("nifti", "s16_scaled_sform.nii", nifti1((3, 2, 2), 4, 16, struct.pack("<12h", *range(-6, 6)), 1.0, -1024.0, True))
put("nifti", "f32.nii", nifti1((2, 2, 1), 16, 32, struct.pack("<4f", 0.0, 0.25, 0.5, 1.0)))
put("nifti", "u8_gz.nii.gz", gzip.compress(nifti1((2, 2, 2), 2, 8, bytes(8)), mtime=0))

# dicom: the committed bad-input DICOM files where they are small (a valid 4x4 slice, truncated
# pixel data, a NumberOfFrames past 32 bits), and a nesting just over the pre-walk's limit of 128,
# spliced after the file meta of the valid slice so it stays within libFuzzer's -max_len.
BADINPUT = os.path.join(HERE, "..", "badinput", "files")


def badinput(name):
    with open(os.path.join(BADINPUT, name), "rb") as f:
        return f.read()


valid_slice = badinput("dicom_gap/im1.dcm")
put("dicom", "ct_4x4.dcm", valid_slice)
put("dicom", "pixels_truncated.dcm", badinput("dicom_pixels_truncated.dcm"))
put("dicom", "frames_huge.dcm", badinput("dicom_frames_huge.dcm"))
# (0002,0000) UL group length: its value follows the 128-byte preamble, "DICM" and 8 bytes of tag/VR/length
meta_end = 132 + 12 + struct.unpack_from("<I", valid_slice, 140)[0]
sequence_in = struct.pack("<HH2sHI", 0x40, 0xA730, b"SQ", 0, 0xFFFFFFFF) + struct.pack("<HHI", 0xFFFE, 0xE000, 0xFFFFFFFF)
sequence_out = struct.pack("<HHI", 0xFFFE, 0xE00D, 0) + struct.pack("<HHI", 0xFFFE, 0xE0DD, 0)
put("dicom", "nested_130.dcm", valid_slice[:meta_end] + sequence_in * 130 + sequence_out * 130 + valid_slice[meta_end:])
put("dicom", "nested_100.dcm", valid_slice[:meta_end] + sequence_in * 100 + sequence_out * 100 + valid_slice[meta_end:])
