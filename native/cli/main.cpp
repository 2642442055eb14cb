// manifold-uv: the command-line tool. Exit status: 0 success, 2 bad input (message starting
// "error:" on stderr), 3 a map that could not be verified bijective, 1 anything else.
#include <iostream>
#include <vector>

#include "commands.h"
#include "manifold_uv/error.h"
#include "manifold_uv/huge_pages.h"

int main(int argc, char** argv) {
  manifold_uv::use_huge_pages(argv);
  CLI::App app{"manifold_uv: parameterization of meshes of any topology by manifolds"};
  app.require_subcommand(1);
  std::vector<std::pair<CLI::App*, manifold_uv::cli::Action>> commands;
  namespace cli = manifold_uv::cli;
  for (auto add : {cli::add_analyze, cli::add_map, cli::add_embed, cli::add_points, cli::add_regions,
                   cli::add_lines, cli::add_segment}) {
    auto action = add(app);
    commands.emplace_back(app.get_subcommands({}).back(), action);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  try {
    for (auto& [sub, action] : commands)
      if (sub->parsed()) return action();
  } catch (const manifold_uv::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: internal: " << e.what() << "\n";
    return 1;
  }
  return 1;
}
