// adem — adhesive discrete-element packings of micro-particles. The command line is thin: it parses, calls the
// libraries and prints. Every error is one line on stderr and a non-zero exit.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "adem_version.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "dem/common/error.hpp"
#include "dem/common/format.hpp"
#include "dem/common/spelling.hpp"

int main(int argc, char** argv) {
  CLI::App app{"adem: adhesive DEM for random loose packings of micro-particles (JKR, sliding, rolling, twisting)"};
  app.set_version_flag("--version", std::string("adem ") + ADEM_VERSION + " (" + ADEM_GIT_REVISION + ")");
  app.require_subcommand(1);
  adem::cli::attach_all(app);
  std::vector<std::string> names;
  for (const auto* sub : app.get_subcommands({})) names.push_back(sub->get_name());
  const auto known = [&](const std::string& w) { return std::find(names.begin(), names.end(), w) != names.end(); };
  // The first word names the command: `adem help [CMD]` is `adem [CMD] --help`, and an unknown word is named
  // with the closest command instead of CLI11's "a subcommand is required".
  char help_flag[] = "--help";
  std::vector<char*> help_argv = {argv[0], help_flag};
  if (argc > 1 && std::string(argv[1]) == "help") {
    if (argc > 2) help_argv.insert(help_argv.begin() + 1, argv[2]);
    argc = static_cast<int>(help_argv.size());
    argv = help_argv.data();
  }
  const std::string word = argc > 1 ? argv[1] : "";
  if (!word.empty() && word[0] != '-' && !known(word)) {
    std::cerr << "adem: error: unknown command '" << word << "'" << adem::spelling::did_you_mean(word, names)
              << " (see adem --help)\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "adem: error: " << e.what() << " (see --help)\n";
    return 2;
  } catch (const adem::InputError& e) {
    // Option keys are printed as options (--out); dotted scene keys (material.restitution) as they are written,
    // except for the two-particle commands, which take the material as options (--restitution).
    bool options = false;
    for (const auto* sub : app.get_subcommands())
      options = options || sub->get_name() == "contact" || sub->get_name() == "equilibrium" || sub->get_name() == "demo";
    const bool scene_key = e.key().find('.') != std::string::npos && !options;
    const std::string key = e.key().empty() ? "" : (scene_key ? e.key() : adem::common::option_name(e.key())) + ": ";
    std::cerr << "adem: error: " << key << e.detail() << "\n";
    return 2;
  } catch (const adem::NumericalError& e) {
    std::cerr << "adem: numerical failure: " << e.what() << "\n";
    return 3;
  } catch (const adem::IncompleteRun& e) {
    std::cerr << "adem: incomplete: " << e.what() << "\n";
    return adem::exit_incomplete;
  } catch (const std::exception& e) {
    std::cerr << "adem: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
