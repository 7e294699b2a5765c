#pragma once
// The `pfslam` command line: subcommands are registered on one CLI11 app.
#include <string>
#include <vector>

namespace pfslam::cli {

// Parses argv and runs the chosen subcommand. Returns the process exit status:
// 0 success, 1 runtime failure, 2 bad input (unreadable data, unknown preset key,
// wrong arguments).
int runCli(int argc, char** argv);

}  // namespace pfslam::cli
