// splash-calibrate: runs DEM impact campaigns and fits the laws to their results. Parses the command
// line and calls the campaign, fit and report libraries; bad input gives one line on stderr and exit 2.
#include "commands.hpp"

#include "common/input_error.hpp"
#include "common/write_error.hpp"
#include "dem/error.hpp"
#include "fit/least_squares.hpp"  // FitError
#include "report/report.hpp"

#include "parse_command_line.hpp"  // src/internal: shared with the splash CLI

#include <splash/errors.hpp>
#include <splash/version.hpp>

#include "splash_build_id.hpp"  // SPLASH_BUILD_COMMIT, generated at build time

#include <CLI/CLI.hpp>

#include <iostream>

int main(int argc, char** argv) {
  CLI::App app{"splash-calibrate: DEM impact campaigns that calibrate splash models"};
  app.set_version_flag("--version", "splash-calibrate " SPLASH_VERSION_STRING " (commit " SPLASH_BUILD_COMMIT ")");
  app.require_subcommand(1);
  int status = 0;
  calibrate::add_run_command(app, status);
  calibrate::add_merge_command(app, status);
  calibrate::add_fit_command(app, status);
  try {
    // Subcommand callbacks run inside the parse: their errors land below.
    if (const auto parse_status = splash::cli::parse_command_line(app, argc, argv, "splash-calibrate")) return *parse_status;
  } catch (const common::InputError& e) {  // a campaign file or results folder that cannot be used
    std::cerr << "splash-calibrate: error: " << e.what() << "\n";
    return 2;
  } catch (const common::WriteError& e) {  // a full disk or a size limit: what was written is kept
    std::cerr << "splash-calibrate: write failed: " << e.what() << "\n";
    return 74;
  } catch (const fit::FitError& e) {
    std::cerr << "splash-calibrate: fit failed: " << e.what() << "\n";
    return 1;
  } catch (const splash::Error& e) {
    std::cerr << "splash-calibrate: the fitted model does not load: " << e.what() << "\n";
    return 1;
  } catch (const report::ReportError& e) {
    std::cerr << "splash-calibrate: report failed: " << e.what() << "\n";
    return 1;
  } catch (const dem::Error& e) {
    std::cerr << "splash-calibrate: DEM stopped: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "splash-calibrate: internal error: " << e.what() << "\n";
    return 1;
  }
  return status;
}
