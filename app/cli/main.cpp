#include "cli/cli_app.h"

int main(int argc, char** argv) { return pfslam::cli::runCli(argc, argv); }
