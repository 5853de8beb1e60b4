// glidepath info: describe a tile file.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>

#include "cli/commands.hpp"
#include "ingest/tile_file.hpp"
#include "ingest/tile_summary.hpp"

namespace glidepath {

void add_info_command(CLI::App& app) {
    auto path = std::make_shared<std::string>();
    CLI::App* command = app.add_subcommand("info", "Validate a tile file and print its header, coverage and errors");
    command->add_option("tile", *path, "tile file")->required();
    command->callback([path] {
        const LoadedTile loaded = load_tile_file(*path);
        std::fputs(summarise_tile(loaded, *path).c_str(), stdout);
    });
}

}  // namespace glidepath
