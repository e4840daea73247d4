// cmd_gen.cpp - `vsh gen sphere|phantom -o FILE.raw`: write a built-in volume as raw and say how to read it back.
#include <iostream>

#include "commands.hpp"
#include "error.hpp"
#include "generate.hpp"
#include "parse.hpp"
#include "raw_io.hpp"

namespace vsh {

CLI::App *add_gen_command(CLI::App &app, GenOptions &o)
{
    CLI::App *gen = app.add_subcommand("gen", "Write a built-in test volume as a raw file and print its parameters");
    gen->add_option("volume", o.kind,
                    "sphere: 128^3 u8 soft ball (the paper's fig. 5); "
                    "phantom: 256x256x113 s16 CT-like head, aspect 1:1:2")
        ->required();
    gen->add_option("-o,--output", o.output, "raw file to write (replaced atomically)")->required();
    gen->add_option("--endian", o.endian, "byte order of 16-bit samples in the file: little or big")
        ->capture_default_str();
    return gen;
}

void run_gen(const GenOptions &o)
{
    const ByteOrder order = parse_byte_order(o.endian, "--endian");
    Volume v;
    if (o.kind == "sphere")
        v = make_sphere();
    else if (o.kind == "phantom")
        v = make_phantom();
    else
        throw Error("volume", "unknown volume '" + o.kind + "' (known: sphere, phantom)");

    write_raw(v, o.output, order);
    std::cout << "vsh gen: wrote " << o.output << ": " << v.name << ", dims " << v.dims_string() << ", type "
              << scalar_name(v.type) << ", byte order " << byte_order_name(order) << ", aspect " << v.aspect_string()
              << ", " << v.bytes.size() << " bytes\n"
              << "read it back with: vsh demo --raw " << o.output << " --dims " << v.dims_string() << " --type "
              << scalar_name(v.type) << " --endian " << byte_order_name(order) << " --aspect " << v.aspect_string()
              << "\n";
}

} // namespace vsh
