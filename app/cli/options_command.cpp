// `pfslam options [--json | --markdown]`: every option of the schema (core/slam:
// slamOptionTable()) with its type, default, range or choices, unit, engines and help;
// --markdown prints docs/options.md.
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "slam/options_reference.h"

namespace pfslam::cli {

void registerOptionsCommand(CLI::App& app, int& exitCode) {
  auto json = std::make_shared<bool>(false);
  auto markdown = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand(
      "options", "List every option (key, type, default, range, unit, engines, help)");
  auto* jsonFlag = cmd->add_flag("--json", *json, "print a JSON array instead of text");
  cmd->add_flag("--markdown", *markdown, "print the options reference (docs/options.md)")
      ->excludes(jsonFlag);
  cmd->callback([json, markdown, &exitCode] {
    if (*json)
      std::cout << optionsJson().dump(2) << '\n';
    else if (*markdown)
      std::cout << optionsMarkdown();
    else
      std::cout << optionsText();
    exitCode = 0;
  });
}

}  // namespace pfslam::cli
