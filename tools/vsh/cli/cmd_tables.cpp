// cmd_tables.cpp - `vsh tables`: registers the subcommand and writes fig. 3 through write_tables_figure.
#include "cli/cmd_tables.hpp"

#include <iostream>

#include "render/figures.hpp"

namespace vsh {

CLI::App *add_tables_command(CLI::App &app, TablesOptions &o)
{
    CLI::App *t = app.add_subcommand("tables", "Draw the F and G tables (the paper's fig. 3) as one PNG, delta-theta horizontal");
    t->add_option("-o,--output", o.output, "PNG to write (written under a temporary name, then renamed)")->required();
    return t;
}

void run_tables(const TablesOptions &o) { write_tables_figure(o.output, std::cout); }

} // namespace vsh
