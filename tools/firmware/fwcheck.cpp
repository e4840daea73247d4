// fwcheck.cpp - the host checker of the bare-metal demo: its frames against the host library's, bit for bit; the full frame as a PNG.
//
//   fwcheck --log LOG --halt-status N [--stack-bound B] [--placement] [--png OUT.png] [--exception-at ADDR]
//
// A host program of its own (build/host/fwcheck, firmware.mk), linked with the host library and
// the vsh tool's PNG writer.
// The host renders the scene of tools/firmware/demo_scene.h (the same header the firmware is
// built from) with the host library, tables from vsh_tables_build.  A normal run must report:
// halt 0, the three refused calls with the statuses they must return, the volume's kept voxels
// and bytes, every frame's CRC-32, and the last frame in full, all equal to the host's.  The
// bad-pointer build (--exception-at) must report the same refusals, then an exception whose
// bad address is the given one, and halt with the exception status, never "demo ok".  With
// --placement (the R3000 images) the run must also report where it placed its material table,
// tables and shade streams, and those addresses must follow port/vsh_placement.h's rule.
#include <cstdio>
#include <iostream>
#include <vector>

#include <CLI/CLI.hpp>

#include "base/error.hpp"
#include "fw_console.hpp"
#include "fw_placement.hpp"
#include "image/render_png.hpp"

extern "C" {
#include "demo_scene.h"
}

namespace vsh {
namespace {

struct FwCheckOptions {
    std::string log;           // the console, as tools/firmware/boot.sh wrote it
    int halt_status = -1;      // boot.sh's exit status (the image's "halt N")
    std::string png;           // where to write the full frame (normal run)
    long stack_bound = -1;     // the static bound; the painted high-water mark must be within it
    std::string exception_at;  // the bad-pointer build: the address its exception must name
    bool placement = false;    // require the placement line and check its addresses against the rule
};

constexpr int kExceptionStatus = 3; // BM_EXIT_EXCEPTION of port/baremetal/bm_runtime.h

struct HostDemo {
    uint32_t kept = 0, rle_bytes = 0, workspace = 0;
    std::vector<uint32_t> crc;  // per frame
    std::vector<uint8_t> shown; // the last frame's RGB bytes
};

void require(vsh_status st, const char *call)
{
    if (st != VSH_OK)
        throw Error("host library", std::string(call) + ": " + vsh_status_name(st));
}

HostDemo render_host_demo()
{
    std::vector<uint8_t> samples(FW_DEMO_VOXELS), opacity(XC_FRAME_MATERIALS * 256u), image(FW_DEMO_IMAGE_BYTES);
    std::vector<uint32_t> words(FW_DEMO_VOXELS), material_table(XC_FRAME_MATERIALS * VSH_MATERIAL_ROW_WORDS);
    std::vector<uint32_t> rle_memory;
    size_t rle_need = 0;
    require(vsh_rle_bound(FW_DEMO_N, FW_DEMO_N, FW_DEMO_N, VSH_RLE_BOTH, &rle_need), "vsh_rle_bound");
    rle_memory.resize(rle_need / 4u + 1u);
    fw_demo_memory m{samples.data(), words.data(), opacity.data(), rle_memory.data(), rle_memory.size() * 4u,
                     material_table.data(), material_table.size() * 4u};
    vsh_rle_volume rle;
    require(fw_demo_volume(&m, &rle, &rle_need), "the demo volume");
    std::vector<vsh_q14> tables(VSH_QUARTER_BYTES / 2u);
    require(vsh_tables_build(VSH_LAYOUT_QUARTER, tables.data(), tables.size() * 2u), "vsh_tables_build");
    vsh_shader shader;
    require(fw_demo_shader(&m, tables.data(), tables.size() * 2u, &shader), "vsh_shader_init");
    vsh_render_view view;
    size_t need = 0;
    require(fw_demo_view(&view), "vsh_render_view_init");
    require(vsh_render_rle_workspace_size(&view, &need), "vsh_render_rle_workspace_size");
    std::vector<uint32_t> workspace(need / 4u + 1u);
    HostDemo h;
    h.kept = rle.kept;
    h.rle_bytes = static_cast<uint32_t>(rle.bytes);
    h.workspace = static_cast<uint32_t>(need);
    for (uint32_t f = 0; f < FW_DEMO_FRAMES; ++f) {
        vsh_rle_stats stats;
        require(fw_demo_frame(f, vsh_rle_span_shader, &shader, &view, &rle, workspace.data(), need, image.data(), &stats), "a frame");
        h.crc.push_back(fw_crc32(image.data(), image.size()));
    }
    h.shown = image;
    return h;
}

std::string hex(uint32_t v)
{
    char buf[16];
    std::snprintf(buf, sizeof buf, "%08x", v);
    return buf;
}

// The three refusals, each with the status the host library returns for it.
void check_faults(const std::string &log, const FwConsole &c)
{
    if (c.faults.size() != 3)
        throw Error(log, "expected 3 fault lines, found " + std::to_string(c.faults.size()));
    for (const FwFault &f : c.faults)
        if (f.got != f.expected)
            throw Error(log, "fault \"" + f.what + "\" returned " + f.got + ", expected " + f.expected);
}

void check_exception(const FwCheckOptions &o, const FwConsole &c)
{
    check_faults(o.log, c);
    if (c.ok)
        throw Error(o.log, "the bad-pointer build printed \"demo ok\"");
    if (c.exception.empty())
        throw Error(o.log, "no exception line: the bad pointer did not reach the handler");
    // The library reads somewhere near the pointer it was given (normalize starts with a
    // neighbour): the bad address must lie in the pointer's 4 KiB page.
    const size_t at = c.exception.find(" badvaddr=0x");
    unsigned long bad = 0, want = 0;
    try {
        want = std::stoul(o.exception_at, nullptr, 16);
        if (at != std::string::npos)
            bad = std::stoul(c.exception.substr(at + 12), nullptr, 16);
    } catch (const std::exception &) {
        throw Error("--exception-at", "not a hex address: " + o.exception_at);
    }
    if (at == std::string::npos || c.exception.find(" epc=0x") == std::string::npos ||
        c.exception.find(" cause=0x") == std::string::npos || bad >> 12 != want >> 12)
        throw Error(o.log, "the exception line \"" + c.exception + "\" does not name cause, EPC and a bad address in " +
                               "the page of " + o.exception_at);
    if (o.halt_status != kExceptionStatus || !c.halted || c.halt_code != kExceptionStatus)
        throw Error(o.log, "halted with status " + std::to_string(o.halt_status) + ", not the exception's " +
                               std::to_string(kExceptionStatus));
    std::cout << "fwcheck: " << o.log << ": " << c.exception << ", halt " << c.halt_code << "\n";
}

void check_demo(const FwCheckOptions &o, const FwConsole &c)
{
    if (!c.failure.empty())
        throw Error(o.log, c.failure);
    if (o.halt_status != 0 || !c.ok || !c.halted || c.halt_code != 0)
        throw Error(o.log, "no \"demo ok\" and \"halt 0\" (boot status " + std::to_string(o.halt_status) + ")");
    check_faults(o.log, c);
    const HostDemo h = render_host_demo();
    if (!c.has_volume || c.n != FW_DEMO_N || c.kept != h.kept || c.rle_bytes != h.rle_bytes ||
        c.workspace != h.workspace)
        throw Error(o.log, "volume line differs from the host's: " + std::to_string(FW_DEMO_N) + "^3 kept=" +
                               std::to_string(h.kept) + " rle_bytes=" + std::to_string(h.rle_bytes) +
                               " workspace=" + std::to_string(h.workspace));
    const std::string size = std::to_string(XC_FRAME_WIDTH) + "x" + std::to_string(XC_FRAME_WIDTH);
    if (c.frame_crc.size() != FW_DEMO_FRAMES || c.frame_size != size)
        throw Error(o.log, "expected " + std::to_string(FW_DEMO_FRAMES) + " frames of " + size + ", found " +
                               std::to_string(c.frame_crc.size()) + " of " + c.frame_size);
    for (uint32_t f = 0; f < FW_DEMO_FRAMES; ++f) {
        const auto it = c.frame_crc.find(f);
        if (it == c.frame_crc.end() || it->second != h.crc[f])
            throw Error(o.log, "frame " + std::to_string(f) + ": crc32 differs from the host's " + hex(h.crc[f]));
    }
    if (!c.has_image || c.image_frame != FW_DEMO_SHOWN_FRAME || c.image_w != XC_FRAME_WIDTH ||
        c.image_h != XC_FRAME_WIDTH)
        throw Error(o.log, "no full image of frame " + std::to_string(FW_DEMO_SHOWN_FRAME));
    if (c.image != h.shown) {
        size_t i = 0;
        while (c.image[i] == h.shown[i])
            ++i;
        throw Error(o.log, "the full frame differs from the host's first at pixel (" +
                               std::to_string(i / 3 % XC_FRAME_WIDTH) + ", " + std::to_string(i / 3 / XC_FRAME_WIDTH) +
                               ")");
    }
    if (o.stack_bound >= 0 && (!c.stack_reported || long(c.stack_used) > o.stack_bound))
        throw Error(o.log, "stack high-water mark " + std::to_string(c.stack_used) + " bytes above the static bound " +
                               std::to_string(o.stack_bound));
    const std::string placed = o.placement ? check_placement(o.log, c) : std::string();
    if (!o.png.empty()) {
        RgbImage png(c.image_w, c.image_h);
        png.rgb = c.image;
        write_png(png, o.png);
    }
    std::cout << "fwcheck: " << o.log << ": " << c.banner << ": " << FW_DEMO_FRAMES
              << " frames and the full frame equal to the host's, 3 faults refused";
    if (c.stack_reported)
        std::cout << ", stack high-water " << c.stack_used << " of " << c.stack_size << " bytes"
                  << (o.stack_bound >= 0 ? " (bound " + std::to_string(o.stack_bound) + ")" : "");
    // The Malta boots run under qemu -icount shift=0 (port/targets.mk), where the counter's rate
    // against instructions is fixed: the calibration loop of known length gives it, so ticks
    // become instructions (to within the counter's resolution, about 6 instructions).
    for (const auto &[f, ticks] : c.frame_count) {
        std::cout << (f == 0 ? ", Count ticks per frame " : " ") << ticks;
        if (c.calibration_ticks != 0)
            std::cout << " (" << uint64_t(double(ticks) * c.calibration_instructions / c.calibration_ticks + 0.5)
                      << " instructions)";
    }
    std::cout << (placed.empty() ? "" : ", " + placed) << (o.png.empty() ? "" : ", PNG " + o.png) << "\n";
}

void add_options(CLI::App *c, FwCheckOptions &o)
{
    c->add_option("--log", o.log, "The console log tools/firmware/boot.sh wrote")->required();
    c->add_option("--halt-status", o.halt_status, "boot.sh's exit status: the image's \"halt N\"")->required();
    c->add_option("--stack-bound", o.stack_bound,
                  "The static stack bound in bytes: fail if the painted high-water mark is above it");
    c->add_flag("--placement", o.placement,
                "Require the placement line and check its addresses against port/vsh_placement.h's rule");
    c->add_option("--png", o.png, "Write the full frame here as a PNG (after every check passed)");
    c->add_option("--exception-at", o.exception_at,
                  "Check the bad-pointer build instead: its exception's bad address must be in this address's 4 KiB page (hex)");
}

void run_fwcheck(const FwCheckOptions &o)
{
    const FwConsole c = read_fw_console(o.log);
    if (!o.exception_at.empty())
        check_exception(o, c);
    else
        check_demo(o, c);
}

} // namespace
} // namespace vsh

int main(int argc, char **argv)
{
    CLI::App app{"fwcheck - check a bare-metal demo's console log (tools/firmware) against the host library's frames"};
    vsh::FwCheckOptions options;
    vsh::add_options(&app, options);
    try {
        app.parse(argc, argv);
        vsh::run_fwcheck(options);
        return 0;
    } catch (const CLI::ParseError &e) {
        // --help is a "parse error" whose exit code is 0: print it; any other is one line
        if (e.get_exit_code() != 0)
            std::cerr << "vsh: command line: " << e.what() << "\n";
        return e.get_exit_code() == 0 ? app.exit(e) : 1;
    } catch (const vsh::Error &e) {
        std::cerr << "vsh: " << e.subject() << ": " << e.what() << "\n";
    } catch (const std::exception &e) {
        std::cerr << "vsh: internal error: " << e.what() << "\n";
    }
    return 1;
}
