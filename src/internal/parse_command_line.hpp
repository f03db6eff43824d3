// Command-line parsing shared by the project's CLIs (splash, splash-calibrate): --help and --version
// exit 0, any parse error is one line on stderr and exit 2.
#ifndef SPLASH_CLI_PARSE_COMMAND_LINE_HPP
#define SPLASH_CLI_PARSE_COMMAND_LINE_HPP

#include <CLI/CLI.hpp>

#include <iostream>
#include <optional>
#include <string>

namespace splash::cli {

/// Parses argv into `app`. Returns nothing when the program should go on, or the exit status.
inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv, const std::string& program) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << program << ": error: " << e.what() << " (see " << program << " --help)\n";
    return 2;
  }
  return std::nullopt;
}

}  // namespace splash::cli

#endif
