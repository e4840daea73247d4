#!/usr/bin/env python3
"""test_results.py - tools/results/results.py against made-up JSON: every README figure comes from its input, and a gap writes nothing."""
import copy
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "..", "tools", "results", "results.py")
failures = []


def check(cond, what):
    print(("ok    " if cond else "FAIL  ") + what)
    if not cond:
        failures.append(what)


def xc_kernel(name, vol, cycles, rmse=0.0025, mults=0):
    return {"name": name, "volume": vol, "mults_counted": mults, "mults_static": mults, "mults_dynamic": mults,
            "counts_agree": True, "rmse_nl": rmse, "floor_ratio_rmse_nl": 1.004,
            "r3000_cycles_per_voxel_sim_naive": cycles, "r3000_cycles_per_voxel_sim_aligned": cycles - 1,
            "r3000_cycles_per_voxel_sim_shipped": cycles - 0.5,  # the README's: apart from naive and aligned
            "r3000_cycles_per_voxel_sim16_naive": cycles - 2, "r3000_cycles_per_voxel_sim16_aligned": cycles - 3}


def inputs():
    names = ["trad_float", "trad_fixed", "paper768", "paper128", "quarter", "lut", "lut_levels"]
    cyc = {"trad_float": 150.0, "trad_fixed": 140.0, "paper768": 35.0, "paper128": 44.0, "quarter": 50.0,
           "lut": 28.0, "lut_levels": 20.0}
    xc = {"kernels": [xc_kernel(n, v, cyc[n] + (5 if v == "cthead" else 0), mults=6 if n.startswith("trad") else 0)
                      for v in ("sphere", "cthead") for n in names]}
    kernels = []
    for v, f in (("sphere", 1.0), ("cthead", 2.0)):
        kernels += [{"volume": v, "name": "lut_levels", "ns_per_voxel": 1.0 * f, "rmse_nl": 0.002,
                     "fraction_of_floor": 0.1, "fraction_of_lookup_floor": 0.25 * f},
                    {"volume": v, "name": "volpack", "ns_per_voxel": 4.0, "rmse_nl": 0.008,
                     "fraction_of_floor": 0.05, "fraction_of_lookup_floor": 0.1}]
    frames = [{"volume": "cthead", "scenario": "light_orbit", "width": 512, "height": 512, "volshade_ms": 7.0,
               "volshade_table_ms": 6.25, "volpack_ms": 2.5, "ratio": 2.8, "ratio_table": 2.5, "voxels_visited": 1000,
               "voxels_shaded": 900, "samples": 950, "rle_bytes": 600, "volpack_bytes": 800}]
    bench = {"kernels": kernels, "frames": frames}
    fc = {"frames_r3000": [{"volume": "sphere", "width": 128, "height": 128, "cycles": 25000000, "fps_40mhz": 1.6,
                            "production_split": {"traversal_and_compositing": 20000000, "shading": 4000000,
                                                 "warp": 1000000}}]}
    cp = {"results": [{"layout": l, "cache": "64K-dm-4B-wt", "placement": p, "volume": "sphere",
                       "table_bytes": b, "fits_in_cache": b <= 65536,
                       "misses_per_voxel_by_region": {"tables": 0.125 if p == "naive" else 0.0625}}
                      for l, b in (("paper768", 786432), ("paper128", 131584), ("quarter", 33282))
                      for p in ("naive", "aligned")]}
    return {"bench/results.json": bench, "crosscheck/crosscheck.json": xc, "framecost/frames_r3000.json": fc,
            "cacheprof/cacheprof.json": cp}


README = "# x\n\nintro\n\n<!-- results:begin -->\n| old | table |\n|---|---|\n| old | row |\n<!-- results:end -->\n\nkept text\n"


def run(folder, data):
    build = os.path.join(folder, "build")
    for rel, obj in data.items():
        os.makedirs(os.path.dirname(os.path.join(build, rel)), exist_ok=True)
        with open(os.path.join(build, rel), "w", encoding="utf-8") as f:
            json.dump(obj, f)
    readme, out = os.path.join(folder, "README.md"), os.path.join(folder, "results.md")
    with open(readme, "w", encoding="utf-8") as f:
        f.write(README)
    if os.path.exists(out):
        os.unlink(out)
    p = subprocess.run([sys.executable, SCRIPT, "--build", build, "--readme", readme, "--out", out, "--root", folder],
                       capture_output=True, text=True)
    with open(readme, encoding="utf-8") as f:
        text = f.read()
    return p, text, (open(out, encoding="utf-8").read() if os.path.exists(out) else None)


with tempfile.TemporaryDirectory() as d:
    p, text, page = run(d, inputs())
    check(p.returncode == 0, f"complete inputs: exit 0 ({p.stderr.strip()})")
    check("| old |" not in text and text.startswith("# x\n\nintro\n\n<!-- results:begin -->\n| | figure | command, page |\n|---|---|---|\n")
          and text.endswith("<!-- results:end -->\n\nkept text\n"), "only the table between the markers is replaced, header and all")
    for want, what in [("`trad_fixed` 139.5, `paper768` 34.5 / 39.5, `lut_levels` 19.5 / 24.5 (sphere / CT head)",
                        "R3000 cycles from crosscheck, shipped placement, both volumes"),
                       ("4.04 sphere, 3.66 CT head; 7.15 / 5.90 with `lut_levels`", "the paper's ratio, computed"),
                       ("0, counted, static and executed alike (`trad_fixed`: 6)", "multiplication counts"),
                       ("0.0025 / 0.0025, 1.00× the floor", "RMSE and its floor ratio"),
                       ("0.25× / 0.50× (`lut_levels`), 4.0–4.0× more accurate |", "bench ratios"),
                       ("`lut_levels` ≤ 20 R3000 cycles on the CT head missed, `paper768` ≤ 35 missed; host ≥ 80 % "
                        "of the lookup floor missed (sphere 25 %, CT head 50 %)", "issue 19's targets, all missed"),
                       ("6.2 ms against VolPack's 2.5 ms (2.50×); run-length volume 0.75× its bytes", "the CT head frame"),
                       ("1.60 frames/s (25.0 M cycles), 80 % traversal and compositing", "the R3000 frame"),
                       ("`quarter`: 33,282, 0.062 table misses per voxel placed aligned", "the cache row (aligned)")]:
        check(want in text, f"README row: {what}")
    check(page is not None and "| cthead | light orbit | 512×512 | 7.00 | 6.25 | 2.50 |" in page,
          "docs page: the frames table")
    check(page is not None and "- commit: " in page and "- machine: " in page, "docs page: stamped with commit and machine")

    good = inputs()  # the same targets, met: CT head lut_levels 19.5 shipped, paper768 34.5, 80 / 90 % of the floor
    for k in good["crosscheck/crosscheck.json"]["kernels"]:
        if k["volume"] == "cthead" and k["name"] in ("lut_levels", "paper768"):
            k["r3000_cycles_per_voxel_sim_shipped"] -= 5
    for k in good["bench/results.json"]["kernels"]:
        if k["name"] == "lut_levels":
            k["fraction_of_lookup_floor"] = 0.8 if k["volume"] == "sphere" else 0.9
    p, text, page = run(d, good)
    check(p.returncode == 0 and "`lut_levels` ≤ 20 R3000 cycles on the CT head met, `paper768` ≤ 35 met; host ≥ 80 % "
          "of the lookup floor met (sphere 80 %, CT head 90 %)" in text, "issue 19's targets, all met at their bounds")

    mixed = inputs()  # the sphere under the bound by a fraction that rounding to nearest would hide
    for k in mixed["bench/results.json"]["kernels"]:
        if k["name"] == "lut_levels":
            k["fraction_of_lookup_floor"] = 0.796 if k["volume"] == "sphere" else 0.9
    p, text, page = run(d, mixed)
    check(p.returncode == 0 and "host ≥ 80 % of the lookup floor missed (sphere 79 %, CT head 90 %)" in text,
          "issue 19's host target: judged on the slower volume, percentages rounded down")

    broken = inputs()
    del broken["framecost/frames_r3000.json"]["frames_r3000"][0]["fps_40mhz"]
    p, text, page = run(d, broken)
    check(p.returncode == 1 and "fps_40mhz" in p.stderr and "nothing written" in p.stderr,
          f"a missing field names itself and fails ({p.stderr.strip()})")
    check(text == README and page is None, "a missing field writes neither file")

    broken = inputs()
    broken["crosscheck/crosscheck.json"]["kernels"] = [k for k in broken["crosscheck/crosscheck.json"]["kernels"]
                                                       if not (k["name"] == "lut_levels" and k["volume"] == "cthead")]
    p, text, page = run(d, broken)
    check(p.returncode == 1 and "name=lut_levels, volume=cthead" in p.stderr, "a missing kernel names itself")

    disagree = inputs()
    disagree["crosscheck/crosscheck.json"]["kernels"][2]["counts_agree"] = False
    p, text, page = run(d, disagree)
    check(p.returncode == 0 and "(they disagree: see crosscheck.md)" in text, "disagreeing counts are not called alike")

    os.unlink(os.path.join(d, "build", "cacheprof", "cacheprof.json"))
    p, text, page = run(d, {k: v for k, v in inputs().items() if k != "cacheprof/cacheprof.json"})
    check(p.returncode == 1 and "run make cacheprof first" in p.stderr, "a missing file says which target makes it")

if failures:
    print(f"results-selftest: {len(failures)} of the checks failed")
    sys.exit(1)
print("results-selftest: all checks passed")
