#include "cli/cli_app.h"

#include <iostream>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "common/error.h"
#include "common/version.h"

namespace pfslam::cli {
namespace {

void registerCommands(CLI::App& app, int& exitCode) {
  registerInfoCommand(app, exitCode);
  registerRunCommand(app, exitCode);
  registerEvalCommand(app, exitCode);
  registerSimCommand(app, exitCode);
  registerSweepCommand(app, exitCode);
}

int reportError(const char* what, int status) {
  std::cerr << "pfslam: error: " << what << '\n';
  return status;
}

}  // namespace

int runCli(int argc, char** argv) {
  CLI::App app{"pfslam — particle-filter SLAM for 2D LiDAR, headless"};
  app.set_version_flag("--version", "pfslam " + versionString());
  app.require_subcommand(0, 1);
  int exitCode = 0;
  registerCommands(app, exitCode);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const DataError& e) {
    return reportError(e.what(), 2);
  } catch (const ConfigError& e) {
    return reportError(e.what(), 2);
  } catch (const std::exception& e) {
    return reportError(e.what(), 1);
  }
  if (app.get_subcommands().empty()) std::cout << app.help();
  return exitCode;
}

}  // namespace pfslam::cli
