#include "cli/cli_app.h"

#include <iostream>
#include <new>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "common/error.h"
#include "common/version.h"
#include "io/unpack_limit.h"

namespace pfslam::cli {
namespace {

void registerCommands(CLI::App& app, int& exitCode) {
  registerInfoCommand(app, exitCode);
  registerRunCommand(app, exitCode);
  registerEvalCommand(app, exitCode);
  registerSimCommand(app, exitCode);
  registerSweepCommand(app, exitCode);
  registerOptionsCommand(app, exitCode);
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
  app.add_option_function<double>(
         "--max-unpack-ratio",
         [](double ratio) {
           UnpackLimit limit = unpackLimit();
           limit.ratio = ratio;
           setUnpackLimit(limit);
         },
         "Refuse gzip/bzip2 files and npz members that unpack to more than this many times "
         "their compressed size (default 50, at least 64 MiB; 0 = no limit)")
      ->check(CLI::NonNegativeNumber)
      ->trigger_on_parse();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const DataError& e) {
    return reportError(e.what(), 2);
  } catch (const ConfigError& e) {
    return reportError(e.what(), 2);
  } catch (const ResourceError& e) {
    return reportError(e.what(), 2);
  } catch (const std::bad_alloc&) {
    return reportError("out of memory (std::bad_alloc)", 1);
  } catch (const std::exception& e) {
    return reportError(e.what(), 1);
  }
  if (app.get_subcommands().empty()) std::cout << app.help();
  return exitCode;
}

}  // namespace pfslam::cli
