#pragma once
// Subcommand registration. Each subcommand lives in its own file and registers itself
// on the app; its callback runs the command and stores the exit status in `exitCode`.
// Errors are thrown (pfslam::DataError/ConfigError → exit 2, others → 1) and caught
// in runCli().
#include <CLI/CLI.hpp>

namespace pfslam::cli {

// Add one line per subcommand here and in cli_app.cpp's registerCommands().
}  // namespace pfslam::cli
