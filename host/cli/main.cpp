// glidepath: host tools of the glider mission planner.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include "cli/commands.hpp"
#include "common/input_error.hpp"

int main(int argc, char** argv) {
    CLI::App app{"glidepath: mission planning for underwater gliders in time-varying ocean currents"};
    app.require_subcommand(1);
    glidepath::add_tiles_command(app);
    glidepath::add_info_command(app);
    glidepath::add_plan_command(app);
    glidepath::add_sim_command(app);
    glidepath::add_study_command(app);
    glidepath::add_glider_command(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
        // Help prints and succeeds; every usage error is bad input (exit 2).
        return app.exit(error) == 0 ? 0 : 2;
    } catch (const glidepath::InputError& error) {
        std::fprintf(stderr, "glidepath: error: %s\n", error.what());
        return 2;
    } catch (const std::exception& error) {
        std::fprintf(stderr, "glidepath: internal error: %s\n", error.what());
        return 3;
    }
    return 0;
}
