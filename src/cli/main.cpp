// The splash CLI: parses the command line and runs one subcommand. Bad input of any kind gives one
// line on stderr and exit status 2; an output that cannot be written, exit 1; --help exits 0.
#include "commands.hpp"
#include "parse_command_line.hpp"

#include "provenance.hpp"

#include <splash/errors.hpp>

#include <CLI/CLI.hpp>

#include <cerrno>
#include <cstring>
#include <iostream>

namespace {

/// `status`, or 1 with a message when what went to stdout (a table, --help) did not all get there.
/// errno holds the failed write's reason: a stream that failed makes no further calls.
int checked_stdout(int status) {
  if (std::cout.flush()) return status;
  std::cerr << "splash: error: cannot write stdout: " << (errno != 0 ? std::strerror(errno) : "the stream failed") << '\n';
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"splash: splash functions (rebound and ejecta laws) for aeolian transport models\n"
               "Laws of Ralaiarisoa et al., Phys. Rev. E 105, 054902 (2022), for dry and moist beds."};
  app.set_version_flag("--version", splash::cli::program_version);
  app.require_subcommand(1);
  splash::cli::add_eval_command(app);
  splash::cli::add_models_command(app);
  splash::cli::add_sample_command(app);
  splash::cli::add_moments_command(app);
  errno = 0;
  try {
    // CLI11 would only say that a subcommand is required; name the word it did not know.
    const auto known = app.get_subcommands([&](const CLI::App* sub) { return argc > 1 && sub->check_name(argv[1]); });
    if (argc > 1 && argv[1][0] != '-' && known.empty()) {
      std::cerr << "splash: error: unknown command '" << argv[1] << "' (commands: eval, models, sample, moments)\n";
      return 2;
    }
    // Subcommand callbacks run inside the parse: their splash::Error lands below.
    if (const auto status = splash::cli::parse_command_line(app, argc, argv, "splash")) return checked_stdout(*status);
  } catch (const splash::cli::WriteError& e) {
    std::cerr << "splash: error: " << e.what() << '\n';
    return 1;
  } catch (const splash::Error& e) {
    std::cerr << "splash: error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "splash: internal error: " << e.what() << '\n';
    return 1;
  }
  return checked_stdout(0);
}
