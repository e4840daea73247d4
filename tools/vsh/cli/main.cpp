// main.cpp - the vsh host tool: CLI11 setup, dispatch to a subcommand, and the one place errors become exit status 1.
#include <cerrno>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <new>
#include <system_error>

#include "base/error.hpp"
#include "base/exit_status.hpp"
#include "base/startup_limits.hpp"
#include "base/sys_io.hpp"
#include "cli/cmd_cacheprof.hpp"
#include "cli/cmd_framecost.hpp"
#include "cli/cmd_info.hpp"
#include "cli/cmd_plan_cost.hpp"
#include "cli/cmd_render.hpp"
#include "cli/cmd_rings.hpp"
#include "cli/cmd_tables.hpp"
#include "cli/cmd_view.hpp"
#include "cli/commands.hpp"

// Runs before any shared library's constructor (only an executable has a .preinit_array).
__attribute__((section(".preinit_array"), used)) static void (*const vsh_preinit)(int, char **, char **) =
    vsh::startup::before_libraries;

namespace {

// Leaves after out of memory without static destructors: a library that ran out of memory
// mid-call may hold a lock its destructors assert on (OpenImageIO: found by the fault sweep);
// the temporaries are already gone.
[[noreturn]] void exit_out_of_memory(const char *what)
{
    std::cerr << "vsh: out of memory: " << what << std::endl;
    std::_Exit(1);
}

} // namespace

int main(int argc, char **argv)
{
    vsh::startup::entering_main();
    vsh::sys::start_counting_allocations(); // the fault-injection build's allocation count starts here
    try {
        CLI::App app{"vsh - host tool of volshade, fixed-point volume shading without multiplications"};
        app.require_subcommand(1);
        vsh::GenOptions gen_options;
        vsh::DemoOptions demo_options;
        vsh::CrosscheckOptions crosscheck_options;
        vsh::CacheprofOptions cacheprof_options;
        vsh::PlanCostOptions plan_cost_options;
        vsh::RenderOptions render_options;
        vsh::RingsOptions rings_options;
        vsh::TablesOptions tables_options;
        vsh::TradeoffOptions tradeoff_options;
        vsh::FrameCostOptions framecost_options;
        vsh::InfoOptions info_options;
        vsh::ViewOptions view_options;
        CLI::App *gen = vsh::add_gen_command(app, gen_options);
        CLI::App *demo = vsh::add_demo_command(app, demo_options);
        CLI::App *crosscheck = vsh::add_crosscheck_command(app, crosscheck_options);
        CLI::App *cacheprof = vsh::add_cacheprof_command(app, cacheprof_options);
        CLI::App *plan_cost = vsh::add_plan_cost_command(app, plan_cost_options);
        CLI::App *render = vsh::add_render_command(app, render_options);
        CLI::App *rings = vsh::add_rings_command(app, rings_options);
        CLI::App *tables = vsh::add_tables_command(app, tables_options);
        CLI::App *tradeoff = vsh::add_tradeoff_command(app, tradeoff_options);
        CLI::App *framecost = vsh::add_framecost_command(app, framecost_options);
        CLI::App *info = vsh::add_info_command(app, info_options);
        CLI::App *view = vsh::add_view_command(app, view_options);
        try {
            app.parse(argc, argv);
        } catch (const CLI::ParseError &e) {
            if (e.get_exit_code() == 0)
                return app.exit(e); // --help
            std::cerr << "vsh: command line: " << e.what() << "\n";
            return 1;
        }
        if (gen->parsed())
            vsh::run_gen(gen_options);
        else if (demo->parsed())
            vsh::run_demo(demo_options);
        else if (crosscheck->parsed())
            vsh::run_crosscheck(crosscheck_options);
        else if (cacheprof->parsed())
            vsh::run_cacheprof(cacheprof_options);
        else if (plan_cost->parsed())
            vsh::run_plan_cost(plan_cost_options);
        else if (render->parsed())
            vsh::run_render(render_options);
        else if (rings->parsed())
            vsh::run_rings(rings_options);
        else if (tables->parsed())
            vsh::run_tables(tables_options);
        else if (tradeoff->parsed())
            vsh::run_tradeoff(tradeoff_options);
        else if (framecost->parsed())
            vsh::run_framecost(framecost_options);
        else if (info->parsed())
            vsh::run_info(info_options);
        else if (view->parsed())
            vsh::run_view(view_options);
        return 0;
    } catch (const vsh::ExitStatus &e) {
        return e.code; // the command wrote its output and said why
    } catch (const vsh::Error &e) {
        std::cerr << "vsh: " << e.subject() << ": " << e.what() << "\n";
    } catch (const std::bad_alloc &) {
        exit_out_of_memory("an allocation failed (is the address-space limit, ulimit -v, too small?)");
    } catch (const std::system_error &e) {
        const int code = e.code().value();
        if (e.code().category() == std::generic_category() && (code == EAGAIN || code == ENOMEM))
            exit_out_of_memory(e.what());
        std::cerr << "vsh: internal error: " << e.what() << "\n";
    } catch (const std::exception &e) {
        std::cerr << "vsh: internal error: " << e.what() << "\n";
    }
    return 1;
}
