// The subcommands of the splash CLI. Each registers its options on the app and a callback that runs
// it; the callbacks throw splash::Error for bad input, which main() turns into one line and exit 2.
#ifndef SPLASH_CLI_COMMANDS_HPP
#define SPLASH_CLI_COMMANDS_HPP

namespace CLI {
class App;
}

namespace splash::cli {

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
