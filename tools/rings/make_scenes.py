#!/usr/bin/env python3
"""make_scenes.py - the scenes and volumes docs/rings.md measures: one scene per candidate cause of the rings.

Usage: make_scenes.py OUT_DIR [PHANTOM_RAW CTHEAD_RAW]

Writes into OUT_DIR, for the phantom and the CT head (both 256x256x113 s16, 1:1:2, the
cthead preset's thresholds 512 / 1360) and for an MRI-like 8-bit volume it generates
(mri.raw, 128^3, 1:1:1: a noisy scalp around a dark skull around a grey brain):

  <v>_step.json       the preset's hard steps: value < 512 air, < 1360 skin, else bone
  <v>_ramp<W>.json    the same opacities reached by linear ramps W value units wide
  phantom_nomag_step.json  the step without the skin's gradient-magnitude fade
  <v>_oblique_step_corrected.json  skin alpha corrected for the oblique view's
                      sample spacing along the ray: a' = 1 - (1 - a)^(1 / cos)
  <v>_up2_*.json      (with the raw files) the volume upsampled 2x along y by linear
                      interpolation of the values - interpolation before classification -,
                      rendered with alphas corrected for the halved sample spacing
  cthead_upz2_*.json  the CT head upsampled 2x along z, its coarse axis, the same way

Only standard Python; the scenes use scene_json.hpp's format.
"""
import json
import math
import os
import random
import struct
import sys

SHIFT16 = 4  # classify_shift of the 16-bit scenes: bins of 16 value units


def material(name, colour, alpha, ka=0.2, kd=0.8, mag=None):
    m = {"name": name, "ka": ka, "kd": kd, "colour": colour, "alpha": int(round(alpha))}
    if mag and mag[1] > 0:
        m["mag_lo"], m["mag_hi"] = mag
    return m


def ramp_scene(volume, thresholds, width, bins, lowest, highest, alphas, colours, mag, alpha_scale=1.0):
    """Materials for a piecewise-linear opacity over value: below thresholds[0] - width/2 air; across
    each threshold t_i the alpha ramps linearly from alphas[i-1] to alphas[i] over [t_i - width/2,
    t_i + width/2] (width 0: a step), one material per classification bin of the ramp."""
    mats = [material("air", [0, 0, 0], 0, 0, 0)]
    ranges = []
    start = lowest

    def add(lo, hi, a, colour, tissue_mag):
        a = 255.0 * (1.0 - (1.0 - a / 255.0) ** alpha_scale)
        mats.append(material("m%d" % len(mats), colour, a, mag=tissue_mag))
        ranges.append({"from": lo, "to": hi, "material": len(mats) - 1})

    ranges.append({"from": lowest, "to": None, "material": 0})
    prev_alpha = 0.0
    for i, t in enumerate(thresholds):
        half = width // 2
        lo, hi = t - half, t + half
        ranges[-1]["to"] = lo - 1 if ranges[-1]["to"] is None else ranges[-1]["to"]
        if ranges[-1]["from"] > ranges[-1]["to"]:
            ranges.pop()
        for b in range(lo, hi, bins):
            centre = b + bins / 2.0
            f = (centre - lo) / float(hi - lo)
            add(b, b + bins - 1, prev_alpha + f * (alphas[i] - prev_alpha), colours[i], mag[i])
        nxt = thresholds[i + 1] - width // 2 - 1 if i + 1 < len(thresholds) else highest
        add(hi, nxt, alphas[i], colours[i], mag[i])
        prev_alpha = alphas[i]
    return {
        "description": "rings experiment: %s, opacity ramps %d units wide" % (volume.get("builtin", volume.get("path")), width),
        "volume": volume,
        "classification": {"classify_shift": SHIFT16 if bins > 1 else 0, "mag_shift": 4 if bins > 1 else 0,
                           "ranges": ranges, "default": 0},
        "materials": mats,
        "lights": [{"direction": [0.367, -0.815, -0.448], "intensity": 1.0}],
        "ambient": 1,
        "effects": {"diffuse": True, "specular": False, "opacity": True, "depth_cue": False},
        "layout": "quarter",
    }


def ct_scene(volume, width, alpha_scale=1.0, skin_mag=(6, 40)):
    return ramp_scene(volume, [512, 1360], width, 16, -32768, 32767, [100, 255],
                      [[236, 180, 150], [255, 248, 230]], [list(skin_mag), None], alpha_scale)


def mri_scene(volume, width, alpha_scale=1.0):
    return ramp_scene(volume, [100], width, 1, 0, 255, [255], [[236, 180, 150]], [None], alpha_scale)


def write_mri(path):
    """128^3 u8: scalp (200) 4 voxels thick over skull (40) over brain (120), edges 2 voxels wide,
    uniform noise of +-4, fixed seed."""
    n = 128
    rng = random.Random(16)
    c = (63.5, 63.5, 63.5)
    axes = (56.0, 60.0, 52.0)

    def inside(d, half=1.0):
        return min(1.0, max(0.0, 0.5 - d / (2.0 * half)))

    out = bytearray(n * n * n)
    i = 0
    for z in range(n):
        for y in range(n):
            for x in range(n):
                p = ((x - c[0]) / axes[0], (y - c[1]) / axes[1], (z - c[2]) / axes[2])
                r = math.sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2])
                d = (r - 1.0) * 56.0  # roughly voxels from the scalp surface, negative inside
                v = 200.0 * inside(d)
                v += (40.0 - v) * inside(d + 4.0)
                v += (120.0 - v) * inside(d + 8.0)
                if v > 0.5:
                    v += rng.uniform(-4.0, 4.0)
                out[i] = max(0, min(255, int(round(v))))
                i += 1
    with open(path, "wb") as f:
        f.write(out)


def upsample_y(src, dst, dims, fmt, size):
    """Linear interpolation of the values at half-voxel steps along y: 2 ny - 1 rows."""
    nx, ny, nz = dims
    with open(src, "rb") as f:
        data = f.read()
    count = nx * ny * nz
    vals = struct.unpack(fmt % count, data[:count * size])
    out = []
    for z in range(nz):
        base = z * nx * ny
        for y in range(ny):
            row = vals[base + y * nx: base + (y + 1) * nx]
            out.extend(row)
            if y + 1 < ny:
                nxt = vals[base + (y + 1) * nx: base + (y + 2) * nx]
                out.extend([(a + b + (1 if a + b > 0 else 0)) // 2 for a, b in zip(row, nxt)])
    with open(dst, "wb") as f:
        f.write(struct.pack(fmt % len(out), *out))


def upsample_z(src, dst, dims, fmt, size):
    """Linear interpolation of the values at half-slice steps along z: 2 nz - 1 slices."""
    nx, ny, nz = dims
    plane = nx * ny
    with open(src, "rb") as f:
        data = f.read()
    vals = struct.unpack(fmt % (plane * nz), data[:plane * nz * size])
    out = []
    for z in range(nz):
        cur = vals[z * plane:(z + 1) * plane]
        out.extend(cur)
        if z + 1 < nz:
            nxt = vals[(z + 1) * plane:(z + 2) * plane]
            out.extend([(a + b + (1 if a + b > 0 else 0)) // 2 for a, b in zip(cur, nxt)])
    with open(dst, "wb") as f:
        f.write(struct.pack(fmt % len(out), *out))


def main():
    if len(sys.argv) not in (2, 4):
        sys.exit(__doc__)
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)

    def dump(name, scene):
        with open(os.path.join(out, name + ".json"), "w") as f:
            json.dump(scene, f, indent=1)

    # The oblique view of vsh render (render_run.cpp: direction 0.55, 1, 0.4) has its principal
    # axis y for 1:1:2 and 1:1:1; the sample spacing along the ray is 1 / cos of the angle to y.
    oblique = (0.55, 1.0, 0.4)
    cos_y = abs(oblique[1]) / math.sqrt(sum(c * c for c in oblique))
    mri_path = os.path.join(out, "mri.raw")
    if not os.path.exists(mri_path):
        write_mri(mri_path)
    mri = {"path": "mri.raw", "format": "raw", "dims": [128, 128, 128], "type": "u8"}
    ct_volumes = {"phantom": {"builtin": "phantom"}, "cthead": {"builtin": "cthead"}}
    for name, vol in ct_volumes.items():
        for w in (0, 64, 256, 512):
            dump("%s_%s" % (name, "step" if w == 0 else "ramp%d" % w), ct_scene(vol, w))
        dump("%s_oblique_step_corrected" % name, ct_scene(vol, 0, 1.0 / cos_y))
    # The phantom without the skin's gradient-magnitude fade: what the fade hides.
    dump("phantom_nomag_step", ct_scene(ct_volumes["phantom"], 0, 1.0, (0, 0)))
    for w in (0, 16, 32, 64):
        dump("mri_%s" % ("step" if w == 0 else "ramp%d" % w), mri_scene(mri, w))
    dump("mri_oblique_step_corrected", mri_scene(mri, 0, 1.0 / cos_y))

    if len(sys.argv) == 4:
        for name, raw in (("phantom", sys.argv[2]), ("cthead", sys.argv[3])):
            up = os.path.join(out, name + "_up2.raw")
            if not os.path.exists(up):
                upsample_y(raw, up, (256, 256, 113), "<%dh" if name == "phantom" else ">%dh", 2)
            vol = {"path": name + "_up2.raw", "format": "raw", "dims": [256, 511, 113], "type": "s16",
                   "endian": "little" if name == "phantom" else "big", "aspect": [1, 0.5, 2]}
            dump("%s_up2_step" % name, ct_scene(vol, 0, 0.5))
            dump("%s_up2_ramp256" % name, ct_scene(vol, 256, 0.5))
        # The CT head's slices are 2 apart: its terraces follow z whatever the view.  The same
        # interpolation along z (the views measured here keep principal axis y, so the sample
        # spacing along the ray, and the alphas, stay as they are).  At 1:1:1 the gradient
        # weights are half those of 1:1:2, so the magnitude codes halve: the skin's fade is
        # halved to 3..20 to keep the same voxels.
        up = os.path.join(out, "cthead_upz2.raw")
        if not os.path.exists(up):
            upsample_z(sys.argv[3], up, (256, 256, 113), ">%dh", 2)
        vol = {"path": "cthead_upz2.raw", "format": "raw", "dims": [256, 256, 225], "type": "s16", "endian": "big",
               "aspect": [1, 1, 1]}
        dump("cthead_upz2_step", ct_scene(vol, 0, 1.0, (3, 20)))
        up = os.path.join(out, "mri_up2.raw")
        if not os.path.exists(up):
            upsample_y(mri_path, up, (128, 128, 128), "<%dB", 1)
        vol = {"path": "mri_up2.raw", "format": "raw", "dims": [128, 255, 128], "type": "u8", "aspect": [1, 0.5, 1]}
        dump("mri_up2_step", mri_scene(vol, 0, 0.5))


if __name__ == "__main__":
    main()
