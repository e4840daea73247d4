#!/usr/bin/env python3
# stack_bound.py - a static worst-case stack depth per entry point, from gcc's -fcallgraph-info=su call graphs (.ci files).
#
#   stack_bound.py [--image-root FN [--root-only]] [--bind SITE=FN,FN...]... FILE.ci...
#
# Each .ci file holds one object's functions with their frame sizes (bytes, "static" when fixed)
# and its call edges.  The bound of a function is its frame plus the largest bound of what it
# calls.  Indirect calls have no target in the graph: INDIRECT_TARGETS binds each call site (by
# file and line) to the functions that can be called there - the library's own callbacks, and for
# the renderers' span callback the demo's (vsh_rle_span_shader, the only one the demo passes; for
# "all public entry points" both library span functions).  A call site not in the table, a cycle
# (recursion), a frame that is not static, or a callee with no frame (not compiled with the flag,
# e.g. libgcc) makes the bound "unbounded" and is named.  Prints every public entry point (vsh_*)
# the files define, then the image root if given.  Exit status 1 if an entry point of the image
# root's reach is unbounded.  --bind replaces a site's targets (the demo: --bind
# src/render_rle.c:300=vsh_rle_span_shader, the one span function it passes).  --root-only
# prints just the image root's bound in bytes (for the make step's comparison).
import re
import sys

# site (file:line) -> the functions an indirect call there can reach, and why.
INDIRECT_TARGETS = {
    "src/render_rle.c:300": (["vsh_rle_span_shader", "vsh_rle_span_plan"], "the span callback: the library's two"),
    "src/normalize.c:257": (["vsh_encode_gradient", "src/octa_encode.c:octa_encoder"], "vsh_normalize's or the octa encoder"),
    "src/render_slice.c:17": (["vsh_rle_span_shader", "vsh_rle_span_plan"], "a span callback of the caller's (bounded by the library's)"),
    "src/render_composite.c:83": (["vsh_render_shade_voxels"], "the slice callback: the library's"),
}
# Assembly routines (port/baremetal/crt0.S) the C code calls: leaves that touch no stack.
ASSEMBLY_FRAMES = {"bm_calibration_loop": (0, "static")}
# plan->kernel: every kernel of src/plan_kernels.c (filled in from the graph below).
PLAN_SITE = "src/plan.c:435"

NODE = re.compile(r'node: \{ title: "([^"]+)" label: "([^"]*)"')
EDGE = re.compile(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)" label: "([^"]+)"')


def read_graphs(paths):
    frames, edges, where = {}, {}, {}
    for path in paths:
        with open(path) as f:
            for line in f:
                m = NODE.search(line)
                if m:
                    title, label = m.group(1), m.group(2).split("\\n")
                    if len(label) >= 3:  # a definition: name, place, "N bytes (kind)"
                        size = re.match(r"(\d+) bytes \(([^)]*)\)", label[2])
                        frames[title] = (int(size.group(1)), size.group(2)) if size else (None, label[2])
                        where[title] = label[1]
                    continue
                m = EDGE.search(line)
                if m:
                    site = m.group(3).rsplit(":", 1)[0]
                    edges.setdefault(m.group(1), []).append((m.group(2), site))
    return frames, edges, where


def main(argv):
    root, binds, files, root_only = None, {}, [], False
    args = iter(argv[1:])
    for a in args:
        if a == "--image-root":
            root = next(args)
        elif a == "--root-only":
            root_only = True
        elif a == "--bind":
            site, targets = next(args).split("=", 1)
            binds[site] = (targets.split(","), "bound on the command line")
        else:
            files.append(a)
    frames, edges, where = read_graphs(files)
    frames.update(ASSEMBLY_FRAMES)
    plan_kernels = [t for t in frames if t.startswith("src/plan_kernels.c:")]
    INDIRECT_TARGETS[PLAN_SITE] = (plan_kernels, "plan->kernel: every kernel of plan_kernels.c")
    INDIRECT_TARGETS.update(binds)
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
            if callee == "__indirect_call":
                if site not in INDIRECT_TARGETS:
                    problems.setdefault("indirect call with no binding", set()).add(f"{fn} at {site}")
                    unbounded = True
                    continue
                targets = INDIRECT_TARGETS[site][0]
            for t in targets:
                b, path = bound(t, stack + [fn])
                if b is None:
                    unbounded = True
                elif b > best:
                    best, best_path = b, path
        result = (None, []) if unbounded else (size + best, [f"{fn.split(':')[-1]} {size}"] + best_path)
        memo[fn] = result
        return result

    if root_only:
        b, _ = bound(root, [])
        if b is None:
            print(f"stack_bound.py: {root}: unbounded: {sorted(problems)}", file=sys.stderr)
            return 1
        print(b)
        return 0
    public = sorted(t for t in frames if t.startswith("vsh_"))
    width = max(len(t) for t in public + ([root] if root else []))
    print(f"{'entry point':<{width}}  bound (bytes)  worst path (frame bytes)")
    failed = False
    for fn in public + ([root] if root else []):
        b, path = bound(fn, [])
        print(f"{fn:<{width}}  {('unbounded' if b is None else b):>13}  {' > '.join(path)}")
        if fn == root and b is None:
            failed = True
    print("indirect calls bound:")
    for site, (targets, why) in sorted(INDIRECT_TARGETS.items()):
        print(f"  {site}: {why}: {', '.join(t.split(':')[-1] for t in targets)}")
    for what, items in sorted(problems.items()):
        print(f"{what}:")
        for item in sorted(items):
            print(f"  {item}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
