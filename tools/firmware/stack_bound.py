#!/usr/bin/env python3
# stack_bound.py - a static worst-case stack depth per entry point, from gcc's -fcallgraph-info=su call graphs (.ci files).
#
#   stack_bound.py [--image-root FN [--root-only]] [--bind CALLER=FN,FN...]... FILE.ci...
#   stack_bound.py --prove-it-fails --cc "COMPILER AND FLAGS" FILE.ci...
#
# Each .ci file holds one object's functions with their frame sizes (bytes, "static" when fixed)
# and its call edges.  The bound of a function is its frame plus the largest bound of what it
# calls.  Indirect calls have no target in the graph: INDIRECT_TARGETS binds them, keyed by the
# calling function as the graph names it (after inlining: the function whose frame makes the
# call), to the functions that can be called there - the library's own callbacks, and for the
# renderers' span callback the demo's (vsh_rle_span_shader, the only one the demo passes; for
# "all public entry points" both library span functions).  The key is not a line, so an edit
# that moves lines changes nothing; a function with several indirect calls (distinct file:line:col)
# has one key per call, CALLER#1, CALLER#2 ..., in source order.  An indirect call with no key
# (a new one, or one moved into another function by an edit or by inlining) fails the run,
# whatever reaches it, and is named with the key to add.  A cycle (recursion), a frame that is
# not static, or a callee with no frame (not compiled with the flag, e.g. libgcc) makes the bound
# "unbounded" and is named.  Prints every public entry point (vsh_*) the files define, then the
# image root if given.  Exit status 1 if an indirect call is unbound or an entry point of the
# image root's reach is unbounded.  --bind replaces a key's targets (the demo: --bind
# vsh_render_rle_composite=vsh_rle_span_shader, the one span function it passes); a key the table
# does not have is refused.  --root-only prints just the image root's bound in bytes (for the make
# step's comparison).  --prove-it-fails shows, on the given graphs, that moved lines leave the
# bound as it is and that an indirect call in a new function (compiled with --cc) is refused.
import os
import re
import shlex
import subprocess
import sys
import tempfile

# calling function -> the functions its indirect call can reach, and why.
INDIRECT_TARGETS = {
    "vsh_render_rle_composite": (["vsh_rle_span_shader", "vsh_rle_span_plan"],
                                 "the span callback of vsh_render_rle: the library's two"),
    "vshi_normalize_slab_filter": (["vsh_encode_gradient", "src/octa_encode.c:octa_encoder"],
                                   "the gradient encoder: vsh_normalize's or the octa encoder"),
    "vsh_render_shade_voxels": (["vsh_rle_span_shader", "vsh_rle_span_plan"],
                                "a span callback of the caller's (bounded by the library's)"),
    "vsh_render_composite": (["vsh_render_shade_voxels"], "the slice callback of vsh_render: the library's"),
}
# Assembly routines (port/baremetal/crt0.S) the C code calls: leaves that touch no stack.
ASSEMBLY_FRAMES = {"bm_calibration_loop": (0, "static")}
# plan->kernel: every kernel of src/plan_kernels.c (filled in from the graph below).
PLAN_CALLER = "vsh_plan_shade"

NODE = re.compile(r'node: \{ title: "([^"]+)" label: "([^"]*)"')
EDGE = re.compile(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)" label: "([^"]+)"')
INDIRECT = "__indirect_call"


def read_graphs(paths):
    frames, edges = {}, {}
    for path in paths:
        with open(path) as f:
            for line in f:
                m = NODE.search(line)
                if m:
                    title, label = m.group(1), m.group(2).split("\\n")
                    if len(label) >= 3:  # a definition: name, place, "N bytes (kind)"
                        size = re.match(r"(\d+) bytes \(([^)]*)\)", label[2])
                        frames[title] = (int(size.group(1)), size.group(2)) if size else (None, label[2])
                    continue
                m = EDGE.search(line)
                if m:
                    edges.setdefault(m.group(1), []).append((m.group(2), m.group(3)))
    return frames, edges


def site_order(site):
    """file:line:col as a sort key (numbers compared as numbers)."""
    path, _, rest = site.partition(":")
    return (path,) + tuple(int(n) if n.isdigit() else 0 for n in rest.split(":"))


def indirect_keys(edges):
    """(caller, site) -> its INDIRECT_TARGETS key: the caller, or CALLER#i when it has several sites."""
    keys = {}
    for fn, out in edges.items():
        sites = sorted({site for callee, site in out if callee == INDIRECT}, key=site_order)
        for i, site in enumerate(sites, 1):
            keys[(fn, site)] = fn if len(sites) == 1 else f"{fn}#{i}"
    return keys


def analyse(files, table, root=None):
    """The bound of every public entry point (and the root), the problems found, and the unbound calls."""
    frames, edges = read_graphs(files)
    frames.update(ASSEMBLY_FRAMES)
    table = dict(table)
    if PLAN_CALLER not in table:
        kernels = [t for t in frames if t.startswith("src/plan_kernels.c:")]
        table[PLAN_CALLER] = (kernels, "plan->kernel: every kernel of plan_kernels.c")
    keys = indirect_keys(edges)
    unbound = sorted(f"{fn} at {site} (key {key})"
                     + (f"; the key {fn} binds a function of one indirect call, this one has several"
                        if "#" in key and fn in table else "")
                     for (fn, site), key in keys.items() if key not in table)
    used = set(keys.values())
    memo, problems = {}, {}

    def bound(fn, stack):
        if fn in memo:
            return memo[fn]
        if fn in stack:
            problems.setdefault("recursion", set()).add(" -> ".join(stack[stack.index(fn):] + [fn]))
            return None, []
        if fn not in frames:
            problems.setdefault("no frame size (not compiled with -fcallgraph-info=su)", set()).add(fn)
            return None, []
        size, kind = frames[fn]
        if size is None or kind != "static":
            problems.setdefault("frame not static", set()).add(f"{fn} ({kind})")
            return None, []
        best, best_path, unbounded = 0, [], False
        for callee, site in edges.get(fn, []):
            targets = [callee]
            if callee == INDIRECT:
                key = keys[(fn, site)]
                if key not in table:
                    unbounded = True
                    continue
                targets = table[key][0]
            for t in targets:
                b, path = bound(t, stack + [fn])
                if b is None:
                    unbounded = True
                elif b > best:
                    best, best_path = b, path
        result = (None, []) if unbounded else (size + best, [f"{fn.split(':')[-1]} {size}"] + best_path)
        memo[fn] = result
        return result

    public = sorted(t for t in frames if t.startswith("vsh_"))
    rows = [(fn, *bound(fn, [])) for fn in public + ([root] if root else [])]
    stale = sorted(k for k in table if k not in used)
    return rows, problems, unbound, table, stale


def parse_binds(pairs):
    binds = {}
    for pair in pairs:
        caller, _, targets = pair.partition("=")
        if caller not in INDIRECT_TARGETS and caller != PLAN_CALLER:
            raise SystemExit(f"stack_bound.py: --bind {pair}: no indirect call of {caller} is in the table "
                             f"(keys: {', '.join(sorted(INDIRECT_TARGETS))}, {PLAN_CALLER})")
        binds[caller] = (targets.split(","), "bound on the command line")
    return binds


def report_unbound(unbound):
    print("stack_bound.py: indirect call with no binding (add its key to INDIRECT_TARGETS in "
          "tools/firmware/stack_bound.py with the functions it can call):", file=sys.stderr)
    for item in unbound:
        print(f"  {item}", file=sys.stderr)


def shifted_copy(path, directory, lines):
    """A copy of a .ci file with every source line moved down by `lines`."""
    out = os.path.join(directory, os.path.basename(path) + ".shifted")
    site = re.compile(r'([\w./-]+\.[cS]):(\d+)')
    with open(path) as f, open(out, "w") as g:
        g.write(site.sub(lambda m: f"{m.group(1)}:{int(m.group(2)) + lines}", f.read()))
    return out


PROBE_C = """/* probe.c - written by stack_bound.py --prove-it-fails: a function with an indirect call no key binds. */
void (*probe_hook)(void);
void probe_new_caller(void) { probe_hook(); }
void probe_two_calls(void) { probe_hook(); probe_hook(); }
"""


def prove_it_fails(cc, files):
    root = "bm_main"
    failures, checks = 0, 0

    def expect(ok, what):
        nonlocal failures, checks
        print(f"  {'ok' if ok else 'FAILED'}: {what}")
        failures += 0 if ok else 1
        checks += 1

    print("stack_bound.py --prove-it-fails:")
    rows, problems, unbound, _, _ = analyse(files, INDIRECT_TARGETS, root)
    base = dict((fn, b) for fn, b, _ in rows)
    expect(not unbound and base[root] is not None, f"the graphs as built: {root} bounded ({base[root]} bytes)")
    with tempfile.TemporaryDirectory() as tmp:
        moved = [shifted_copy(p, tmp, 37) for p in files]
        rows, _, unbound, _, _ = analyse(moved, INDIRECT_TARGETS, root)
        same = dict((fn, b) for fn, b, _ in rows) == base
        expect(same and not unbound, "every line moved down by 37: the same bound for every entry point")
        probe = os.path.join(tmp, "probe.c")
        with open(probe, "w") as f:
            f.write(PROBE_C)
        cmd = shlex.split(cc) + ["-fcallgraph-info=su", "-c", probe, "-o", os.path.join(tmp, "probe.o"),
                            "-dumpdir", tmp + "/"]
        subprocess.run(cmd, check=True)
        probe_ci = os.path.join(tmp, "probe.ci")
        _, _, unbound, _, _ = analyse(files + [probe_ci], INDIRECT_TARGETS, root)
        named = [u for u in unbound if u.startswith("probe_new_caller at ")]
        expect(len(named) == 1 and named[0].endswith("(key probe_new_caller)"),
               f"a new function's indirect call is refused: {named[0] if named else unbound}")
        run = subprocess.run([sys.executable, __file__, "--image-root", root, "--root-only"] + files + [probe_ci],
                             capture_output=True, text=True)
        expect(run.returncode == 1 and "  probe_new_caller at " in run.stderr and run.stdout == "",
               f"and the make step's own run (--root-only) exits {run.returncode} with no bound, naming it")
        two = [u for u in unbound if u.startswith("probe_two_calls at ")]
        expect([u.rsplit("(key ", 1)[1] for u in two] == ["probe_two_calls#1)", "probe_two_calls#2)"],
               "two indirect calls in one function need a key each: " + "; ".join(two))
        one_key = dict(INDIRECT_TARGETS, probe_new_caller=(["bm_main"], "probe"),
                       probe_two_calls=(["bm_main"], "probe"))
        _, _, unbound, _, _ = analyse(files + [probe_ci], one_key, root)
        expect([u.split(" at ")[0] for u in unbound] == ["probe_two_calls", "probe_two_calls"]
               and all("binds a function of one indirect call" in u for u in unbound),
               "one key for a function of two indirect calls binds neither, and says so")
    try:
        parse_binds(["vsh_no_such_caller=vsh_rle_span_shader"])
        expect(False, "--bind of a caller the table lacks is refused")
    except SystemExit as e:
        expect(True, f"--bind of a caller the table lacks is refused ({str(e).split(':', 2)[2].strip()})")
    print(f"stack_bound.py --prove-it-fails: {failures} of {checks} checks failed")
    return 1 if failures else 0


def main(argv):
    root, bind_args, files, root_only, prove, cc = None, [], [], False, False, None
    args = iter(argv[1:])
    for a in args:
        if a == "--image-root":
            root = next(args)
        elif a == "--root-only":
            root_only = True
        elif a == "--bind":
            bind_args.append(next(args))
        elif a == "--prove-it-fails":
            prove = True
        elif a == "--cc":
            cc = next(args)
        elif a in ("--help", "-h"):
            with open(__file__) as f:
                for line in f.readlines()[1:]:
                    if not line.startswith("#"):
                        break
                    print(line[2:].rstrip())
            return 0
        else:
            files.append(a)
    if prove:
        if cc is None:
            raise SystemExit("stack_bound.py: --prove-it-fails needs --cc \"COMPILER AND FLAGS\"")
        return prove_it_fails(cc, files)
    table = dict(INDIRECT_TARGETS, **parse_binds(bind_args))
    rows, problems, unbound, table, stale = analyse(files, table, root)
    if unbound:
        report_unbound(unbound)
    if root_only:
        b = rows[-1][1]
        if b is None:
            print(f"stack_bound.py: {root}: unbounded:", file=sys.stderr)
            for what, items in sorted(problems.items()):
                print(f"  {what}: {', '.join(sorted(items))}", file=sys.stderr)
            return 1
        if unbound:
            return 1
        print(b)
        return 0
    width = max(len(fn) for fn, _, _ in rows)
    print(f"{'entry point':<{width}}  bound (bytes)  worst path (frame bytes)")
    failed = bool(unbound)
    for fn, b, path in rows:
        print(f"{fn:<{width}}  {('unbounded' if b is None else b):>13}  {' > '.join(path)}")
        if fn == root and b is None:
            failed = True
    print("indirect calls bound (by calling function):")
    for key, (targets, why) in sorted(table.items()):
        note = " (no such call in these graphs)" if key in stale else ""
        print(f"  {key}: {why}: {', '.join(t.split(':')[-1] for t in targets)}{note}")
    for what, items in sorted(problems.items()):
        print(f"{what}:")
        for item in sorted(items):
            print(f"  {item}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
