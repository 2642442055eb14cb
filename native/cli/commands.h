#pragma once
// One file per command; main.cpp registers them and maps errors to exit statuses.
#include <CLI/CLI.hpp>
#include <functional>

namespace manifold_uv::cli {

/// Each command adds its subcommand and returns the action that runs it (its exit status).
using Action = std::function<int()>;

Action add_analyze(CLI::App& app);
Action add_map(CLI::App& app);
Action add_embed(CLI::App& app);
Action add_points(CLI::App& app);
Action add_regions(CLI::App& app);
Action add_lines(CLI::App& app);
Action add_segment(CLI::App& app);

}  // namespace manifold_uv::cli
