// adem — adhesive discrete-element packings of micro-particles. The command line is thin: it parses, calls the
// libraries and prints. Every error is one line on stderr and a non-zero exit.
#include <CLI/CLI.hpp>
#include <iostream>

#include "adem_version.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "dem/common/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"adem: adhesive DEM for random loose packings of micro-particles (JKR, sliding, rolling, twisting)"};
  app.set_version_flag("--version", std::string("adem ") + ADEM_VERSION + " (" + ADEM_GIT_REVISION + ")");
  app.require_subcommand(1);
  adem::cli::attach_all(app);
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
    const std::string key = e.key().empty() ? "" : (scene_key ? e.key() : adem::cli::option_name(e.key())) + ": ";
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
