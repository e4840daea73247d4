// cmd_gen.cpp - `vsh gen VOLUME -o FILE.{raw,nrrd,vshn}`: write a built-in volume and say how to read it back.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>

#include "base/error.hpp"
#include "base/parse.hpp"
#include "cli/commands.hpp"
#include "io/generate.hpp"
#include "io/nrrd_io.hpp"
#include "io/nvol_io.hpp"
#include "io/raw_io.hpp"
#include "scene/render_scene.hpp"

namespace vsh {
namespace {

std::string extension_of(const std::string &path)
{
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

} // namespace

CLI::App *add_gen_command(CLI::App &app, GenOptions &o)
{
    CLI::App *gen = app.add_subcommand("gen", "Write a built-in test volume (raw, NRRD or normalized .vshn) and print its parameters");
    gen->add_option("volume", o.kind,
                    "sphere: 128^3 u8 soft ball (the paper's fig. 5); "
                    "phantom: 256x256x113 s16 CT-like head, aspect 1:1:2; "
                    "hard cases, 64^3 u8: flat, planes_pole, planes_seam, noise, checkerboard")
        ->required();
    gen->add_option("-o,--output", o.output,
                    "file to write (replaced atomically): *.nrrd NRRD, *.vshn normalized voxels "
                    "(render preset auto), anything else raw")
        ->required();
    gen->add_option("--endian", o.endian, "byte order of 16-bit samples (raw, NRRD) or of the .vshn words: little or big")
        ->capture_default_str();
    return gen;
}

void run_gen(const GenOptions &o)
{
    const ByteOrder order = parse_byte_order(o.endian, "--endian");
    const Volume v = make_builtin(o.kind, "volume");
    const std::string ext = extension_of(o.output);

    if (ext == ".vshn") {
        const RenderScene scene = make_render_scene(v, "auto");
        const vsh_volume view = v.view();
        const vsh_normalize_params p = scene.params();
        NormalizedVolume n;
        n.name = v.name;
        n.nx = v.nx;
        n.ny = v.ny;
        n.nz = v.nz;
        n.file_order = order;
        n.aspect = v.aspect;
        n.words.resize(v.voxels());
        check(vsh_normalize(&view, &p, n.words.data(), n.words.size()), "vsh_normalize", v.name);
        write_nvol(n, o.output);
        std::cout << "vsh gen: wrote " << o.output << ": " << v.name << " normalized (preset " << scene.preset << ": "
                  << scene.classification << "), dims " << v.dims_string() << ", words " << byte_order_name(order)
                  << "-endian, " << (32 + 4 * n.words.size()) << " bytes\n"
                  << "render it with: vsh render " << o.output << " --preset " << scene.preset << " --aspect "
                  << v.aspect_string() << " -o " << v.name << ".png\n";
        return;
    }
    if (ext == ".nrrd") {
        write_nrrd(v, o.output, order);
        std::cout << "vsh gen: wrote " << o.output << ": " << v.name << ", NRRD, dims " << v.dims_string() << ", type "
                  << scalar_name(v.type) << ", byte order " << byte_order_name(order) << ", spacing "
                  << v.aspect_string() << "\n"
                  << "render it with: vsh render " << o.output << " -o " << v.name << ".png\n";
        return;
    }
    write_raw(v, o.output, order);
    std::cout << "vsh gen: wrote " << o.output << ": " << v.name << ", dims " << v.dims_string() << ", type "
              << scalar_name(v.type) << ", byte order " << byte_order_name(order) << ", aspect " << v.aspect_string()
              << ", " << v.bytes.size() << " bytes\n"
              << "read it back with: vsh demo --raw " << o.output << " --dims " << v.dims_string() << " --type "
              << scalar_name(v.type) << " --endian " << byte_order_name(order) << " --aspect " << v.aspect_string()
              << "\n";
}

} // namespace vsh
