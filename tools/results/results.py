#!/usr/bin/env python3
"""results.py - writes docs/results.md and the README's figure table from the measurements' JSON.

`make results` runs the measuring targets (bench, bench-frames, crosscheck,
framecost, cacheprof), then this script.  It reads only what they wrote:

  build/bench/results.json          kernels[] (make bench), frames[] (bench-frames)
  build/crosscheck/crosscheck.json  kernels[] (make crosscheck)
  build/framecost/frames_r3000.json frames_r3000[] (make framecost)
  build/cacheprof/cacheprof.json    results[] (vsh cacheprof --json)

and writes every table of docs/results.md, stamped with the commit, the
machine and the time, and the rows between the README's
"<!-- results:begin -->" and "<!-- results:end -->" markers.  No figure is
typed in by hand: a missing input, field or kernel stops the script with a
message that names it, and nothing is written (both files are replaced only
after both texts are complete).
"""
import argparse
import datetime
import json
import os
import platform
import subprocess
import sys
import tempfile


class MissingInput(Exception):
    pass


def load(path, what):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except FileNotFoundError:
        raise MissingInput(f"{path}: not found; run {what} first")
    except json.JSONDecodeError as e:
        raise MissingInput(f"{path}: not JSON ({e}); run {what} again")


def need(obj, key, where):
    if not isinstance(obj, dict) or key not in obj:
        raise MissingInput(f"{where}: no field '{key}'")
    return obj[key]


def pick(rows, where, **match):
    for r in rows:
        if all(r.get(k) == v for k, v in match.items()):
            return r
    want = ", ".join(f"{k}={v}" for k, v in match.items())
    raise MissingInput(f"{where}: no entry with {want}")


def verdict(ok):
    return "met" if ok else "missed"


def floor_pct(x):
    """A percentage beside a >= verdict, rounded down: 79.6 must not print as 80."""
    return str(int(x + 1e-9))


def fmt(x, digits=1):
    return f"{x:,.{digits}f}"


def commas(n):
    return f"{int(n):,}"


def table_row(cells):
    return "| " + " | ".join(str(c) for c in cells) + " |"


def stamp(root):
    def git(*args):
        try:
            return subprocess.run(["git", "-C", root, *args], capture_output=True, text=True,
                                  check=True).stdout.strip()
        except (OSError, subprocess.CalledProcessError):
            return ""
    commit = git("rev-parse", "--short=12", "HEAD") or "unknown"
    if git("status", "--porcelain", "--untracked-files=no"):
        commit += " (with uncommitted changes)"
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    load1 = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    return {
        "commit": commit,
        "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
        "machine": f"{cpu}, {os.cpu_count()} logical CPUs, {platform.system()} {platform.release()}",
        "load": f"{load1:.1f}",
    }


def file_time(path):
    t = datetime.datetime.fromtimestamp(os.path.getmtime(path), datetime.timezone.utc)
    return t.strftime("%Y-%m-%d %H:%M UTC")


TABLE_KERNELS = ["paper768", "paper128", "quarter", "lut", "lut_levels"]


def crosscheck_tables(xc):
    kernels = need(xc, "kernels", "crosscheck.json")
    out = []
    for vol in ["sphere", "cthead"]:
        out.append(f"\n**{vol}** (`make crosscheck`)\n")
        out.append("| kernel | multiplications per voxel: counted / static / executed | RMSE of N·L | "
                   "R3000 cycles per voxel, 4 B lines: naive / aligned | 16 B lines: naive / aligned |")
        out.append("|---|---|---:|---|---|")
        for name in ["trad_float", "trad_fixed"] + TABLE_KERNELS:
            k = pick(kernels, "crosscheck.json kernels[]", name=name, volume=vol)
            where = f"crosscheck.json {vol}/{name}"
            mults = "/".join(str(need(k, f, where)) for f in ("mults_counted", "mults_static", "mults_dynamic"))
            cycles = [fmt(need(k, "r3000_cycles_per_voxel_" + f, where))
                      for f in ("sim_naive", "sim_aligned", "sim16_naive", "sim16_aligned")]
            out.append(table_row([name, mults, f"{need(k, 'rmse_nl', where):.5f}",
                                  " / ".join(cycles[:2]), " / ".join(cycles[2:])]))
    return out


def frames_table(bench):
    frames = need(bench, "frames", "results.json (make bench-frames)")
    out = ["| volume | scenario | image | volshade ms (plan) | volshade ms (table) | VolPack ms | "
           "ratio plan | ratio table | visited | shaded | samples | rle_bytes | volpack_bytes |",
           "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for f in frames:
        where = f"results.json frames[] {f.get('volume')}/{f.get('scenario')}"
        image = f"{need(f, 'width', where)}×{need(f, 'height', where)}"
        ms = [fmt(need(f, key, where), 2) for key in ("volshade_ms", "volshade_table_ms", "volpack_ms", "ratio",
                                                       "ratio_table")]
        counts = [commas(need(f, key, where)) for key in ("voxels_visited", "voxels_shaded", "samples", "rle_bytes",
                                                          "volpack_bytes")]
        out.append(table_row([need(f, "volume", where), need(f, "scenario", where).replace("_", " "), image]
                             + ms + counts))
    return out


def r3000_frame_table(fc):
    rows = need(fc, "frames_r3000", "frames_r3000.json")
    out = ["| volume | image | cycles | frames/s at 40 MHz | traversal + compositing | shading | warp |",
           "|---|---|---:|---:|---:|---:|---:|"]
    for r in rows:
        where = f"frames_r3000.json {r.get('volume')}"
        ps = need(r, "production_split", where)
        out.append(f"| {need(r, 'volume', where)} | {need(r, 'width', where)}×{need(r, 'height', where)} | "
                   f"{commas(need(r, 'cycles', where))} | {fmt(need(r, 'fps_40mhz', where), 2)} | "
                   f"{commas(need(ps, 'traversal_and_compositing', where))} | {commas(need(ps, 'shading', where))} | "
                   f"{commas(need(ps, 'warp', where))} |")
    return out


def cache_rows(cp, cache="64K-dm-4B-wt"):
    results = need(cp, "results", "cacheprof.json")
    out = {}
    for layout in ["paper768", "paper128", "quarter"]:
        r = pick(results, "cacheprof.json results[]", layout=layout, cache=cache, placement="naive")
        out[layout] = (need(r, "table_bytes", f"cacheprof.json {layout}"), need(r, "fits_in_cache", f"cacheprof.json {layout}"))
    return out


def cache_table(cp):
    out = ["| layout | table bytes | fits a 64 KiB direct-mapped cache |", "|---|---:|---|"]
    for layout, (size, fits) in cache_rows(cp).items():
        out.append(f"| {layout} | {commas(size)} | {'yes' if fits else 'no'} |")
    return out


def bench_table(bench):
    kernels = need(bench, "kernels", "results.json (make bench)")
    out = ["| volume | kernel | ns per voxel (median) | RMSE of N·L | fraction of the byte floor | "
           "fraction of the lookup floor |", "|---|---|---:|---:|---:|---:|"]
    for k in kernels:
        where = f"results.json kernels[] {k.get('volume')}/{k.get('name')}"
        rmse = k.get("rmse_nl")
        out.append(f"| {need(k, 'volume', where)} | {need(k, 'name', where)} | {need(k, 'ns_per_voxel', where):.3f} | "
                   f"{'-' if rmse is None else f'{rmse:.5f}'} | {need(k, 'fraction_of_floor', where):.3f} | "
                   f"{need(k, 'fraction_of_lookup_floor', where):.3f} |")
    return out


def readme_rows(bench, xc, fc, cp):
    """The README's figure table (the markers hold the whole table: a comment line would end it),
    each row from the JSON of the target named in its last column."""
    kx = need(xc, "kernels", "crosscheck.json")

    def xk(name, vol, field):
        return need(pick(kx, "crosscheck.json kernels[]", name=name, volume=vol), field,
                    f"crosscheck.json {vol}/{name}")

    table_mults = {xk(n, v, f) for n in TABLE_KERNELS for v in ("sphere", "cthead")
                   for f in ("mults_counted", "mults_static", "mults_dynamic")}
    mults = "0" if table_mults == {0} else "up to " + str(max(table_mults))
    alike = all(xk(n, v, "counts_agree") for n in TABLE_KERNELS + ["trad_fixed"] for v in ("sphere", "cthead"))
    trad_m = xk("trad_fixed", "sphere", "mults_counted")
    # the placement the R3000 firmware ships (port/vsh_placement.h, docs/per-voxel-limits.md section 2)
    cyc = {(n, v): xk(n, v, "r3000_cycles_per_voxel_sim_shipped")
           for n in ("trad_fixed", "paper768", "lut_levels") for v in ("sphere", "cthead")}

    kb = need(bench, "kernels", "results.json (make bench)")

    def bk(name, vol, field):
        return need(pick(kb, "results.json kernels[]", name=name, volume=vol), field,
                    f"results.json kernels[] {vol}/{name}")

    speed = [bk("lut_levels", v, "ns_per_voxel") / bk("volpack", v, "ns_per_voxel") for v in ("sphere", "cthead")]
    acc = [bk("volpack", v, "rmse_nl") / bk("lut_levels", v, "rmse_nl") for v in ("sphere", "cthead")]
    lookup = [100 * bk("lut_levels", v, "fraction_of_lookup_floor") for v in ("sphere", "cthead")]

    frame = pick(need(bench, "frames", "results.json (make bench-frames)"), "results.json frames[]",
                 volume="cthead", scenario="light_orbit")
    where = "results.json frames[] cthead/light_orbit"
    r3 = pick(need(fc, "frames_r3000", "frames_r3000.json"), "frames_r3000.json", volume="sphere")
    r3_tc = need(need(r3, "production_split", "frames_r3000.json"), "traversal_and_compositing", "frames_r3000.json")

    quarter = pick(need(cp, "results", "cacheprof.json"), "cacheprof.json results[]", layout="quarter",
                   cache="64K-dm-4B-wt", placement="aligned", volume="sphere")
    q_misses = need(need(quarter, "misses_per_voxel_by_region", "cacheprof.json quarter"), "tables",
                    "cacheprof.json quarter")
    lo, hi = min(acc), max(acc)
    return [
        "| | figure | command, page |",
        "|---|---|---|",
        f"| multiplications per voxel, table kernels | {mults}, counted, static and executed "
        f"{'alike' if alike else '(they disagree: see crosscheck.md)'} (`trad_fixed`: {trad_m}) | "
        f"`make crosscheck`, [crosscheck.md](docs/crosscheck.md) |",
        f"| RMSE of N·L against float | {xk('paper768', 'sphere', 'rmse_nl'):.4f} / "
        f"{xk('paper768', 'cthead', 'rmse_nl'):.4f}, {xk('paper768', 'sphere', 'floor_ratio_rmse_nl'):.2f}× "
        f"the floor of the 8+8-bit codes | `make crosscheck` |",
        f"| modelled R3000 cycles per voxel, shipped placement | `trad_fixed` {fmt(cyc[('trad_fixed', 'sphere')])}, `paper768` "
        f"{fmt(cyc[('paper768', 'sphere')])} / {fmt(cyc[('paper768', 'cthead')])}, `lut_levels` "
        f"{fmt(cyc[('lut_levels', 'sphere')])} / {fmt(cyc[('lut_levels', 'cthead')])} (sphere / CT head) | "
        f"`make crosscheck`, [tuned-kernels.md](docs/tuned-kernels.md) |",
        f"| the paper's 6× (`trad_fixed` / `paper768`, R3000) | "
        f"{cyc[('trad_fixed', 'sphere')] / cyc[('paper768', 'sphere')]:.2f} sphere, "
        f"{cyc[('trad_fixed', 'cthead')] / cyc[('paper768', 'cthead')]:.2f} CT head; "
        f"{cyc[('trad_fixed', 'sphere')] / cyc[('lut_levels', 'sphere')]:.2f} / "
        f"{cyc[('trad_fixed', 'cthead')] / cyc[('lut_levels', 'cthead')]:.2f} with `lut_levels` | `make crosscheck` |",
        f"| host time per voxel against VolPack's lookup | {speed[0]:.2f}× / {speed[1]:.2f}× (`lut_levels`), "
        f"{lo:.1f}–{hi:.1f}× more accurate | `make bench`, [benchmarks.md](docs/benchmarks.md) |",
        f"| per-voxel targets (issue 19) | `lut_levels` ≤ 20 R3000 cycles on the CT head "
        f"{verdict(cyc[('lut_levels', 'cthead')] <= 20)}, `paper768` ≤ 35 {verdict(cyc[('paper768', 'cthead')] <= 35)}; "
        f"host ≥ 80 % of the lookup floor {verdict(min(lookup) >= 80)} (sphere {floor_pct(lookup[0])} %, "
        f"CT head {floor_pct(lookup[1])} %) | "
        f"[per-voxel-limits.md](docs/per-voxel-limits.md) |",
        f"| a frame, CT head at 512², light orbit | {fmt(need(frame, 'volshade_table_ms', where))} ms against "
        f"VolPack's {fmt(need(frame, 'volpack_ms', where))} ms ({need(frame, 'ratio_table', where):.2f}×); "
        f"run-length volume {need(frame, 'rle_bytes', where) / need(frame, 'volpack_bytes', where):.2f}× its bytes | "
        f"`make bench-frames`, [frames.md](docs/frames.md) |",
        f"| a frame on the R3000 at 40 MHz (sphere 128³ at 128²) | {need(r3, 'fps_40mhz', 'frames_r3000.json'):.2f} "
        f"frames/s ({need(r3, 'cycles', 'frames_r3000.json') / 1e6:.1f} M cycles), "
        f"{100 * r3_tc / need(r3, 'cycles', 'frames_r3000.json'):.0f} % traversal and compositing | "
        f"`make framecost`, [r3000-frame.md](docs/r3000-frame.md) |",
        f"| table bytes that fit a 64 KiB R3000 cache | `quarter`: {commas(need(quarter, 'table_bytes', 'cacheprof.json'))}, "
        f"{q_misses:.3f} table misses per voxel placed aligned | `make cacheprof`, [cache-budget.md](docs/cache-budget.md) |",
    ]


BEGIN, END = "<!-- results:begin -->", "<!-- results:end -->"


def replace_between(text, rows, path):
    if text.count(BEGIN) != 1 or text.count(END) != 1 or text.index(BEGIN) > text.index(END):
        raise MissingInput(f"{path}: needs one '{BEGIN}' line before one '{END}' line")
    head, rest = text.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    return head + BEGIN + "\n" + "\n".join(rows) + "\n" + END + tail


def write_atomically(path, text):
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(dir=folder, prefix=".results-")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


def results_md(st, inputs, bench, xc, fc, cp):
    lines = ["# Results", "",
             "Generated by `make results` (tools/results/results.py) from the JSON the measuring targets wrote; "
             "do not edit by hand. The README's figure table comes from the same files.", "",
             f"- commit: {st['commit']}", f"- generated: {st['date']}, load average {st['load']}",
             f"- machine: {st['machine']}"]
    for label, path in inputs:
        lines.append(f"- {label}: `{path}`, written {file_time(path)}")
    lines += ["", "## Per voxel, host (`make bench`)", "",
              "Thread CPU time, median of the repetitions; the floors are docs/benchmarks.md's.", ""]
    lines += bench_table(bench)
    lines += ["", "## Per voxel, counted and modelled (`make crosscheck`)", "",
              "Cycles: the R3000 model with the cache simulator (docs/crosscheck.md); naive and aligned placement."]
    lines += crosscheck_tables(xc)
    lines += ["", "## Frames against VolPack (`make bench-frames`)", "",
              "Median ms of thread CPU time per frame (docs/frames.md has the method).", ""]
    lines += frames_table(bench)
    lines += ["", "## The R3000 frame (`make framecost`)", "", "Core cycles of the production build, frame 1 "
              "of the light orbit (docs/r3000-frame.md).", ""]
    lines += r3000_frame_table(fc)
    lines += ["", "## Tables against a 64 KiB cache (`make cacheprof`)", ""]
    lines += cache_table(cp)
    return "\n".join(lines) + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(description="Write docs/results.md and the README's figure rows from the "
                                 "measurements' JSON (make results).")
    ap.add_argument("--build", default="build", help="build folder holding bench/, crosscheck/, framecost/, cacheprof/")
    ap.add_argument("--readme", default="README.md", help="README to update between the results markers")
    ap.add_argument("--out", default="docs/results.md", help="the results page to write")
    ap.add_argument("--root", default=".", help="the checkout, for the commit stamp")
    a = ap.parse_args(argv)
    inputs = [("make bench, make bench-frames", os.path.join(a.build, "bench", "results.json")),
              ("make crosscheck", os.path.join(a.build, "crosscheck", "crosscheck.json")),
              ("make framecost", os.path.join(a.build, "framecost", "frames_r3000.json")),
              ("make cacheprof", os.path.join(a.build, "cacheprof", "cacheprof.json"))]
    try:
        bench, xc, fc, cp = (load(p, what) for what, p in inputs)
        page = results_md(stamp(a.root), [(w, p) for w, p in inputs], bench, xc, fc, cp)
        with open(a.readme, encoding="utf-8") as f:
            readme = replace_between(f.read(), readme_rows(bench, xc, fc, cp), a.readme)
    except (MissingInput, OSError) as e:
        print(f"results: {e}; nothing written", file=sys.stderr)
        return 1
    write_atomically(a.out, page)
    write_atomically(a.readme, readme)
    size = len(readme.encode("utf-8"))
    print(f"results: wrote {a.out} and the figure table of {a.readme} ({size:,} bytes)")
    if size > 10000:
        print(f"results: warning: {a.readme} is over the 10,000 bytes a newcomer's README may take", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
