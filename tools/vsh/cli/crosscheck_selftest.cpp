// crosscheck_selftest.cpp - `vsh crosscheck --self-test`: the harness checked on inputs whose answers are known.
#include <cmath>
#include <functional>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "base/error.hpp"
#include "base/progress.hpp"
#include "base/text_table.hpp"
#include "base/vsh_api.hpp"
#include "cli/commands.hpp"
#include "crosscheck/crosscheck.hpp"
#include "crosscheck/crosscheck_json.hpp"
#include "crosscheck/crosscheck_probe.hpp"
#include "crosscheck/crosscheck_target.hpp"
#include "mips/crosscheck_process.hpp"
#include "mips/mips_static.hpp"
#include "mips/mips_trace.hpp"
#include "mips/r3000_model.hpp"

namespace vsh {
namespace {

class Tests {
public:
    void check(bool ok, const std::string &name, const std::string &detail = {})
    {
        if (ok) {
            ++passed_;
            std::cout << "ok   " << name << "\n";
        } else {
            ++failed_;
            std::cout << "FAIL " << name << (detail.empty() ? "" : ": " + detail) << "\n";
        }
    }
    // Runs body; an exception is one failure of `name`.
    void guarded(const std::string &name, const std::function<void()> &body)
    {
        try {
            body();
        } catch (const Error &e) {
            check(false, name, e.subject() + ": " + e.what());
        } catch (const std::exception &e) {
            check(false, name, e.what());
        }
    }
    int passed() const { return passed_; }
    int failed() const { return failed_; }

private:
    int passed_ = 0, failed_ = 0;
};

bool near(double a, double b, double tol = 1e-9) { return std::fabs(a - b) <= tol * std::max(1.0, std::fabs(b)); }

std::string got(double v) { return "got " + fixed(v, 9); }

// ---- the cost model on sequences with known cycle counts ------------------

struct Seq {
    uint64_t cycles = 0, stalls = 0;
};

Seq run_seq(const std::vector<std::pair<std::string, std::string>> &insns)
{
    const r3000::CostModel m;
    r3000::Pipeline p(m);
    for (const auto &[mn, ops] : insns)
        p.execute(r3000::decode(mn, ops));
    return {p.cycles(), p.stall_cycles()};
}

void test_model(Tests &t)
{
    using V = std::vector<std::pair<std::string, std::string>>;
    Seq s = run_seq({{"mult", "a0,a1"}, {"mflo", "v0"}});
    t.check(s.cycles == 13 && s.stalls == 11, "model: MULT then MFLO waits 11 cycles", "cycles " + std::to_string(s.cycles));
    V eleven = {{"mult", "a0,a1"}};
    for (int i = 0; i < 11; ++i)
        eleven.push_back({"addu", "t0,t0,t1"});
    eleven.push_back({"mflo", "v0"});
    s = run_seq(eleven);
    t.check(s.cycles == 13 && s.stalls == 0, "model: MFLO 12 instructions after MULT does not wait",
            "cycles " + std::to_string(s.cycles));
    s = run_seq({{"mult", "a0,a1"}, {"nop", ""}, {"nop", ""}, {"nop", ""}, {"nop", ""}, {"nop", ""}, {"mflo", "v0"}});
    t.check(s.stalls == 6, "model: MFLO 6 instructions after MULT waits 6", "stalls " + std::to_string(s.stalls));
    s = run_seq({{"div", "zero,a0,a1"}, {"mflo", "v0"}});
    t.check(s.cycles == 36 && s.stalls == 34, "model: DIV then MFLO waits 34", "cycles " + std::to_string(s.cycles));
    s = run_seq({{"mult", "a0,a1"}, {"multu", "a2,a3"}});
    t.check(s.stalls == 11, "model: a second MULT waits for the busy unit", "stalls " + std::to_string(s.stalls));
    s = run_seq({{"mul.s", "$f0,$f2,$f4"}, {"add.s", "$f6,$f0,$f8"}});
    t.check(s.stalls == 3, "model: add.s reading a mul.s result waits 3", "stalls " + std::to_string(s.stalls));
    s = run_seq({{"mul.s", "$f0,$f2,$f4"}, {"add.s", "$f6,$f8,$f10"}});
    t.check(s.stalls == 0, "model: independent FP operations do not wait", "stalls " + std::to_string(s.stalls));
    s = run_seq({{"c.lt.s", "$f0,$f2"}, {"bc1t", "1c"}, {"nop", ""}});
    t.check(s.cycles == 4 && s.stalls == 1, "model: bc1t right after c.lt.s waits 1", "cycles " + std::to_string(s.cycles));
    s = run_seq({{"lw", "v0,0(a0)"}, {"nop", ""}, {"addu", "v0,v0,v1"}});
    t.check(s.cycles == 3 && s.stalls == 0, "model: loads never interlock (delay slot in the count)");
    const r3000::Insn m1 = r3000::decode("mult", "v0,t0"), m2 = r3000::decode("mul.s", "f2,f10,f0"),
                      m3 = r3000::decode("multu", "a0,a1"), n1 = r3000::decode("mflo", "v0");
    t.check(r3000::is_multiply(m1) && r3000::is_multiply(m2) && r3000::is_multiply(m3) && !r3000::is_multiply(n1),
            "model: mult, multu and mul.s are multiplications, mflo is not");
}

// ---- the trace parser on a hand-written log -------------------------------

const char *const synthetic_log =
    "----------------\n"
    "IN: setup\n"
    "0x00400000:  mult\ta0,a1\n"
    "0x00400004:  mflo\tv0\n"
    "\n"
    "Trace 0: 0x7f0000000000 [00000000/00400000/00000002/00000200] setup\n"
    "----------------\n"
    "IN: xc_mark_begin\n"
    "0x00400100:  jr\tra\n"
    "0x00400104:  nop\n"
    "\n"
    "Trace 0: 0x7f0000000100 [00000000/00400100/00000002/00000200] xc_mark_begin\n"
    "----------------\n"
    "IN: kernel\n"
    "0x00400200:  lw\tv0,0(a0)\n"
    "0x00400204:  mult\tv0,v1\n"
    "\n"
    "Trace 0: 0x7f0000000200 [00000000/00400200/00000002/00000200] kernel\n"
    "----------------\n"
    "IN: kernel\n"
    "0x00400208:  mflo\tv0\n"
    "0x0040020c:  bne\ta0,a1,0x400200\n"
    "0x00400210:  sw\tv0,0(a2)\n"
    "\n"
    "Trace 0: 0x7f0000000300 [00000000/00400208/00000002/00000200] kernel\n"
    "Trace 0: 0x7f0000000200 [00000000/00400200/00000002/00000200] kernel\n"
    "Trace 0: 0x7f0000000300 [00000000/00400208/00000002/00000200] kernel\n"
    // The TB at 0x400200 translated again (say, after a code-buffer flush), now one instruction long.
    "----------------\n"
    "IN: kernel\n"
    "0x00400200:  nop\n"
    "\n"
    "Trace 0: 0x7f0000000400 [00000000/00400200/00000002/00000200] kernel\n"
    "----------------\n"
    "IN: xc_mark_end\n"
    "0x00400108:  jr\tra\n"
    "0x0040010c:  nop\n"
    "\n"
    "Trace 0: 0x7f0000000500 [00000000/00400108/00000002/00000200] xc_mark_end\n"
    "Trace 0: 0x7f0000000000 [00000000/00400000/00000002/00000200] setup\n";

void test_trace(Tests &t)
{
    const r3000::CostModel m;
    t.guarded("trace: synthetic log", [&] {
        // Fed in awkward pieces, as a pipe delivers it.
        TraceAnalyzer a(m);
        const std::string log = synthetic_log;
        for (size_t i = 0; i < log.size(); i += 7)
            a.feed(std::string_view(log).substr(i, 7));
        const TraceCounts c = a.finish();
        // In scope: 200(2) 208(3) 200(2) 208(3) 200'(1) = 11 instructions, 2 multiplies (the
        // setup TB's multiply is outside the markers and does not count).
        t.check(c.instructions == 11, "trace: instructions between the markers only", "got " + std::to_string(c.instructions));
        t.check(c.multiplies == 2, "trace: multiplies counted per TB times its executions",
                "got " + std::to_string(c.multiplies));
        t.check(c.retranslations == 1, "trace: a retranslated TB is rebound, and counted with its new code",
                "got " + std::to_string(c.retranslations));
        t.check(c.loads == 2 && c.stores == 2, "trace: loads and stores");
        // MULT at the end of one TB, MFLO at the start of the next: 11 stall cycles each time.
        t.check(c.stall_cycles == 22 && c.cycles == 33, "trace: MULT/MFLO stalls across TB boundaries",
                "stalls " + std::to_string(c.stall_cycles) + ", cycles " + std::to_string(c.cycles));
        t.check(c.scopes == 1, "trace: one begin..end scope");
        // Every in-scope TB is "kernel": its cycles are the whole count, stalls included.
        const auto k = c.per_symbol.find("kernel");
        t.check(c.per_symbol.size() == 1 && k != c.per_symbol.end() && k->second.cycles == 33,
                "trace: cycles per symbol, where the stalls occur",
                k == c.per_symbol.end() ? "no symbol 'kernel'" : "got " + std::to_string(k->second.cycles));
    });
    bool threw = false;
    try {
        analyze_trace("Trace 0: 0x7f00 [00000000/00400000/00000002/00000200] x\n", m);
    } catch (const Error &) {
        threw = true;
    }
    t.check(threw, "trace: executing a TB never translated is an error");
    threw = false;
    try {
        analyze_trace("IN: a\n0x00400000:  nop\n\nTrace 0: 0x7f00 [00000000/00400000/00000002/00000200] a\n", m);
    } catch (const Error &) {
        threw = true;
    }
    t.check(threw, "trace: a log without the markers is an error (nothing measured)");
}

// ---- the static analyzer on a hand-written objdump ------------------------

// One outer loop; inside it one multiply and an inner loop of one multiply whose counter is
// incremented in the delay slot of its closing bne: t0 = 0, bound 4, so it runs 5 times.
const char *const synthetic_objdump =
    "\nprobe.o:     file format elf32-tradbigmips\n\n"
    "SYMBOL TABLE:\n"
    "00000000 l    d  .text\t00000000 .text\n"
    "00000000 g     F .text\t00000034 probe\n\n"
    "Disassembly of section .text:\n\n"
    "00000000 <probe>:\n"
    "   0:\t24090004 \tli\tt1,4\n"
    "   4:\t00850018 \tmult\ta0,a1\n"
    "   8:\t00001012 \tmflo\tv0\n"
    "   c:\t00004025 \tmove\tt0,zero\n"
    "  10:\t00a60018 \tmult\ta1,a2\n"
    "  14:\t00001812 \tmflo\tv1\n"
    "  18:\t1509fffd \tbne\tt0,t1,10 <probe+0x10>\n"
    "  1c:\t25080001 \taddiu\tt0,t0,1\n"
    "  20:\t2484ffff \taddiu\ta0,a0,-1\n"
    "  24:\t1480fff7 \tbnez\ta0,4 <probe+0x4>\n"
    "  28:\t00000000 \tnop\n"
    "  2c:\t03e00008 \tjr\tra\n"
    "  30:\t00000000 \tnop\n";

void test_static(Tests &t, const std::filesystem::path &build, const std::string &cross)
{
    t.guarded("static: synthetic objdump", [&] {
        const StaticObject o = analyze_objdump(synthetic_objdump, "synthetic");
        t.check(o.multiplies == 2, "static: multiply instructions in the symbol", "got " + std::to_string(o.multiplies));
        std::optional<uint64_t> inner_trips;
        for (const StaticLoop &l : o.loops)
            if (l.depth == 1)
                inner_trips = l.trips;
        t.check(inner_trips == std::optional<uint64_t>(5), "static: trip count with the increment in the delay slot",
                inner_trips ? "got " + std::to_string(*inner_trips) : "not found");
        const auto per = o.per_iteration();
        t.check(per == std::optional<uint64_t>(6), "static: per outer iteration = 1 + 1 x 5",
                per ? "got " + std::to_string(*per) : "not derivable");
    });
    t.guarded("static: kernel_trad_fixed.o", [&] {
        const StaticObject o = analyze_object(build / "r3000-be" / "obj" / "kernel_trad_fixed.o", cross);
        const auto per = o.per_iteration();
        t.check(per == std::optional<uint64_t>(6), "static: trad_fixed's object has 6 multiplications per voxel",
                (per ? "got " + std::to_string(*per) : std::string("not derivable")) + " (" + o.explain() + ")");
        const StaticObject q = analyze_object(build / "r3000-be" / "obj" / "kernel_quarter.o", cross);
        t.check(q.multiplies == 0 && q.per_iteration() == std::optional<uint64_t>(0),
                "static: quarter's object has no multiply instruction", q.explain());
    });
}

// ---- the counted build on kernels with a known count ----------------------

void test_counted(Tests &t)
{
    t.guarded("counted: trad_fixed and quarter", [&] {
        const vsh_material mat = {3277, 29491, 240, 230, 210, 255};
        vsh_light light;
        check(vsh_light_from_codes(60, 40, &light), "vsh_light_from_codes");
        const size_t tm_bytes = vsh::size_of(vsh_trad_materials_size, "vsh_trad_materials_size", 1);
        std::vector<vsh_trad_material> tm(tm_bytes / sizeof(vsh_trad_material));
        check(vsh_trad_materials_build(&mat, 1, tm.data(), tm_bytes), "vsh_trad_materials_build");
        vsh_trad_shader ts{};
        check(vsh_trad_shader_init(&ts, &light, VSH_ONE_SIDED, tm.data(), tm_bytes, 1), "vsh_trad_shader_init");
        std::vector<vsh_trad_voxel> tv(1000);
        for (size_t i = 0; i < tv.size(); ++i)
            tv[i] = {{vsh_q15(int(i * 37 % 65536) - 32768), vsh_q15(int(i * 91 % 65536) - 32768), 1000}, 0, 3};
        std::vector<uint32_t> rgba(tv.size());
        vsh_mul_count = 0;
        check(vsh_shade_trad_fixed_counted(&ts, tv.data(), rgba.data(), tv.size()), "vsh_shade_trad_fixed_counted");
        t.check(vsh_mul_count == 6 * tv.size(), "counted: trad_fixed counts 6 per voxel (trad.h)",
                "got " + std::to_string(vsh_mul_count));

        std::vector<vsh_q14> q(VSH_QUARTER_ENTRIES);
        check(vsh_tables_build(VSH_LAYOUT_QUARTER, q.data(), VSH_QUARTER_BYTES), "vsh_tables_build");
        const size_t mt_bytes = vsh::size_of(vsh_material_table_size, "vsh_material_table_size", 1);
        std::vector<uint32_t> mt(mt_bytes / 4);
        check(vsh_material_table_build(&mat, 1, mt.data(), mt_bytes), "vsh_material_table_build");
        vsh_shader_config c{};
        c.kernel = VSH_KERNEL_QUARTER;
        c.layout = VSH_LAYOUT_QUARTER;
        c.tables = q.data();
        c.table_bytes = VSH_QUARTER_BYTES;
        c.materials = mt.data();
        c.material_bytes = mt_bytes;
        c.n_materials = 1;
        vsh_shader s{};
        check(vsh_shader_init(&s, &c), "vsh_shader_init");
        check(vsh_shader_set_light(&s, light), "vsh_shader_set_light");
        std::vector<uint32_t> voxels(4096);
        for (size_t i = 0; i < voxels.size(); ++i)
            voxels[i] = vsh_voxel_pack(0, 1, uint32_t(i >> 4) & 255u, uint32_t(i * 7) & 255u);
        rgba.resize(voxels.size());
        vsh_mul_count = 0;
        vsh_kernel_quarter_counted(&s, voxels.data(), rgba.data(), voxels.size());
        t.check(vsh_mul_count == 0, "counted: quarter counts none", "got " + std::to_string(vsh_mul_count));
    });
}

// ---- the known-count probe, all three ways ---------------------------------

void test_probe(Tests &t, const CrosscheckOptions &o)
{
    const uint32_t n = 40000;
    const ProbeHost host = run_probe_host(n);
    t.check(host.multiplications == host.per_element * n, "probe: counted = 5 per element on the host",
            "got " + std::to_string(host.multiplications));
    t.guarded("probe: MIPS", [&] {
        TargetConfig tc;
        tc.build = o.build;
        tc.cross = o.cross;
        tc.qemu = o.qemu;
        tc.jobs = 1;
        Target target(tc);
        const StaticObject s = target.static_probe();
        t.check(s.multiplies == host.per_element, "probe: static = 5 multiply instructions in its MIPS I symbol",
                "got " + std::to_string(s.multiplies) + " (" + s.explain() + ")");
        t.check(s.per_iteration() == std::optional<uint64_t>(host.per_element), "probe: static = 5 per loop iteration",
                s.explain());
        TargetRun run;
        target.plan_probe(run, n, host.output_fnv);
        target.run();
        t.check(run.ran && run.error.empty(), "probe: traced under qemu", run.error);
        if (!run.ran)
            return;
        t.check(run.trace.multiplies == host.per_element * n, "probe: dynamic = 5 executed per element",
                "got " + std::to_string(run.trace.multiplies));
        char want[16];
        std::snprintf(want, sizeof want, "0x%08x", host.output_fnv);
        t.check(run.report["probe_fnv"] == want, "probe: MIPS output = host output",
                run.report["probe_fnv"] + " vs " + want);
        t.check(run.trace.cycles == run.trace.instructions + run.trace.stall_cycles && run.trace.stall_cycles > 0,
                "probe: modelled cycles = instructions + MFLO stalls");
    });
}

// ---- statistics on known answers ------------------------------------------

void test_stats(Tests &t)
{
    const std::vector<double> ref = {0.5, 0.25, 0.0}, test = {0.6, 0.25, 1.0};
    const std::vector<uint8_t> mask = {1, 1, 0};
    const Fidelity f = make_fidelity(nl_errors(test, ref, mask), mean_square_nl(ref, mask), 1.0);
    // errors 0.1 and 0 (the third voxel is masked out): MSE 0.005.
    t.check(near(f.rmse, std::sqrt(0.005)), "stats: N·L RMSE", got(f.rmse));
    t.check(near(f.max, 0.1), "stats: N·L max |error|", got(f.max));
    t.check(near(f.psnr_db, 10.0 * std::log10(1.0 / 0.005)), "stats: N·L PSNR = 10 log10(1/MSE) = 23.0103 dB", got(f.psnr_db));
    t.check(near(f.e_signal_percent, 3.2), "stats: E over the signal's mean square (0.005 / 0.15625 = 3.2 %)",
            got(f.e_signal_percent));
    t.check(near(f.e_full_scale_percent, 0.5), "stats: E over full scale squared (0.5 %)", got(f.e_full_scale_percent));

    const std::vector<uint32_t> rref = {vsh_rgba_pack(100, 200, 50, 255)}, rtest = {vsh_rgba_pack(103, 200, 46, 0)};
    const std::vector<uint8_t> one = {1};
    const Fidelity g = make_fidelity(rgb_errors(rtest, rref, one), mean_square_rgb(rref, one), 255.0);
    // channel errors 3, 0, 4 (alpha ignored): MSE 25/3; reference mean square 52500/3 = 17500.
    t.check(near(g.rmse, std::sqrt(25.0 / 3.0)) && near(g.max, 4.0), "stats: RGB RMSE and max over channels", got(g.rmse));
    t.check(near(g.psnr_db, 10.0 * std::log10(65025.0 * 3.0 / 25.0)), "stats: RGB PSNR = 10 log10(255^2/MSE) = 38.92 dB",
            got(g.psnr_db));
    t.check(near(g.e_signal_percent, 100.0 * (25.0 / 3.0) / 17500.0) && near(g.e_full_scale_percent, 100.0 * (25.0 / 3.0) / 65025.0),
            "stats: RGB E under both normalisations", got(g.e_signal_percent));

    const Spread s = spread_of({5, 1, 3, 2, 4});
    t.check(s.median == 3 && s.min == 1 && s.max == 5 && s.q1 == 2 && s.q3 == 4 && s.runs == 5, "stats: median and spread");
    const Spread e = spread_of({4, 1});
    t.check(e.median == 2.5, "stats: median of an even count");

    const auto sample = choose_sample(1000, 100);
    bool sorted = sample.size() == 100;
    for (size_t i = 1; i < sample.size(); ++i)
        sorted = sorted && sample[i - 1] < sample[i];
    t.check(sorted && sample.back() < 1000, "stats: sample of 100 of 1000, distinct and sorted");
    t.check(choose_sample(5, 10).size() == 5, "stats: a sample larger than the volume takes every voxel");
}

// ---- the JSON writer -------------------------------------------------------

void test_json(Tests &t)
{
    std::ostringstream s;
    JsonWriter j(s);
    j.begin_object().field("a", 1.5).field("s", "x\"y").key("l").begin_array().value(uint64_t(2)).null().end_array();
    j.field("nan", std::nan("")).end_object();
    j.finish();
    const std::string want = "{\n  \"a\": 1.5,\n  \"s\": \"x\\\"y\",\n  \"l\": [\n    2,\n    null\n  ],\n  \"nan\": null\n}\n";
    t.check(s.str() == want, "json: document, escaping, non-finite as null", s.str());
    bool threw = false;
    try {
        std::ostringstream x;
        JsonWriter w(x);
        w.begin_object().value(1.0);
    } catch (const std::logic_error &) {
        threw = true;
    }
    t.check(threw, "json: a value without a key is refused");
}

// ---- a kernel returning garbage must fail the run loudly -------------------

void test_garbage(Tests &t, const CrosscheckOptions &o)
{
    VolumeFigures v;
    v.name = "synthetic";
    v.voxels = v.traced = 100;
    v.floor_nl.rmse = 0.0024;
    KernelFigures k;
    k.name = "garbage";
    k.nl.rmse = 0.41;
    v.kernels.push_back(k);
    const auto fails = failed_checks({v}, SharedFigures{}, false);
    t.check(fails.size() == 1 && fails[0].find("garbage") != std::string::npos
                && fails[0].find("wrong") != std::string::npos,
            "garbage: an RMSE far above the floor is a failed check naming the kernel",
            fails.empty() ? "no failure" : fails[0]);

    TargetRun wrong;
    wrong.planned = wrong.ran = true;
    wrong.label = "synthetic/quarter";
    wrong.expected_key = "rgba_fnv";
    wrong.expected = 0x12345678u;
    wrong.report["rgba_fnv"] = "0x9abcdef0";
    const auto differs = run_failure(wrong);
    t.check(differs && differs->find("differs from the host") != std::string::npos,
            "garbage: MIPS output that is not the host's is a failed check", differs.value_or("no failure"));
    wrong.report["rgba_fnv"] = "0x12345678";
    t.check(!run_failure(wrong), "garbage: MIPS output equal to the host's passes");

    t.guarded("garbage: end to end", [&] {
        const std::filesystem::path out = std::filesystem::path(o.build) / "crosscheck" / "selftest_garbage.out";
        std::error_code ec;
        std::filesystem::create_directories(out.parent_path(), ec);
        const std::vector<std::string> argv = {"/proc/self/exe", "crosscheck", "--volumes", "sphere", "--kernels",
                                               "quarter", "--garbage-kernel", "--no-target", "--runs", "1",
                                               "--build", o.build};
        std::string err;
        progress("self-test: running " + command_line(argv) + " (must fail)");
        const int status = run_streaming_stderr(argv, out, [&](std::string_view c) { err.append(c); });
        const size_t line = err.rfind("vsh: crosscheck:");
        const std::string last = line == std::string::npos ? std::string() : err.substr(line);
        t.check(status == 1, "garbage: `vsh crosscheck --garbage-kernel` exits with status 1",
                "status " + std::to_string(status));
        t.check(last.find("FAILED") != std::string::npos && last.find("garbage") != std::string::npos,
                "garbage: and says which kernel failed and why", last.empty() ? "no vsh: crosscheck: line" : last);
    });
}

} // namespace

void run_crosscheck_selftest(const CrosscheckOptions &o)
{
    Tests t;
    test_model(t);
    test_trace(t);
    test_static(t, o.build, o.cross);
    test_counted(t);
    test_probe(t, o);
    test_stats(t);
    test_json(t);
    test_garbage(t, o);
    std::cout << t.passed() << " passed, " << t.failed() << " failed\n";
    std::cout.flush();
    if (t.failed())
        throw Error("crosscheck --self-test", std::to_string(t.failed()) + " test(s) failed");
}

} // namespace vsh
