// The glidepath command-line subcommands; each registers itself on the app
// and runs when chosen. A command reports bad input by throwing InputError.
#pragma once

namespace CLI {
class App;
}

namespace glidepath {

void add_tiles_command(CLI::App& app);
void add_info_command(CLI::App& app);
void add_plan_command(CLI::App& app);
void add_sim_command(CLI::App& app);
void add_study_command(CLI::App& app);
void add_glider_command(CLI::App& app);

}  // namespace glidepath
