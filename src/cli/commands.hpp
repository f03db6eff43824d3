// The subcommands of the splash CLI. Each registers its options on the app and a callback that runs
// it; the callbacks throw splash::Error for bad input, which main() turns into one line and exit 2,
// and cli::WriteError when an output cannot be written (a full disk, a closed pipe): exit 1.
#ifndef SPLASH_CLI_COMMANDS_HPP
#define SPLASH_CLI_COMMANDS_HPP

#include <stdexcept>

namespace CLI {
class App;
}

namespace splash::cli {

class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// `splash eval`: the laws at a point or over sweeps of Fr, theta, Co and Omega (or SI inputs).
void add_eval_command(CLI::App& app);
/// `splash models`: the models compiled in, and where each comes from.
void add_models_command(CLI::App& app);
/// `splash sample`: splash events drawn from a model's distributions, as CSV.
void add_sample_command(CLI::App& app);
/// `splash moments`: means and variances of the splash event, per impact or over impact speeds.
void add_moments_command(CLI::App& app);

}  // namespace splash::cli

#endif
