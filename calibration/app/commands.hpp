// The subcommands of splash-calibrate. Each registers its options on the app and a callback that runs
// it and sets `status` (the process's exit status); bad input is thrown (common::InputError, one line
// and exit 2 in main()).
#ifndef CALIBRATE_COMMANDS_HPP
#define CALIBRATE_COMMANDS_HPP

namespace CLI {
class App;
}

namespace calibrate {

/// `splash-calibrate run`: a campaign's impacts on all cores, resumable (130 when stopped early).
void add_run_command(CLI::App& app, int& status);
/// `splash-calibrate merge`: the parts of a campaign run with --part K/N joined into one folder.
void add_merge_command(CLI::App& app, int& status);
/// `splash-calibrate fit`: the laws fitted to results folders, written as a model file.
void add_fit_command(CLI::App& app, int& status);

}  // namespace calibrate

#endif
