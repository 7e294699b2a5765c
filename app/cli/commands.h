#pragma once
// Subcommand registration. Each subcommand lives in its own file and registers itself
// on the app; its callback runs the command and stores the exit status in `exitCode`.
// Errors are thrown (pfslam::DataError/ConfigError → exit 2, others → 1) and caught
// in runCli().
#include <CLI/CLI.hpp>

namespace pfslam::cli {

// Add one line per subcommand here and in cli_app.cpp's registerCommands().
void registerRunCommand(CLI::App& app, int& exitCode);      // run_command.cpp
void registerEvalCommand(CLI::App& app, int& exitCode);     // eval_command.cpp
void registerSimCommand(CLI::App& app, int& exitCode);      // sim_command.cpp
void registerInfoCommand(CLI::App& app, int& exitCode);     // info_command.cpp
void registerSweepCommand(CLI::App& app, int& exitCode);    // sweep_command.cpp
void registerOptionsCommand(CLI::App& app, int& exitCode);  // options_command.cpp
}  // namespace pfslam::cli
