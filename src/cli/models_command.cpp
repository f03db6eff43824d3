#include "commands.hpp"
#include "table_writer.hpp"

#include <splash/splash.hpp>

#include <CLI/CLI.hpp>

#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>

namespace splash::cli {
namespace {

struct ModelsOptions {
  std::string format = "table";
  std::string model;  // a model file to describe instead of the built-ins
};

/// A calibrated range, in degrees for angles, rounded to a millionth: 90 deg reads 90, not the
/// 90.00000000000001 that radians converted back give.
NumberRange range_cell(const Interval& iv, double scale = 1.0) {
  const auto rounded = [](double x) { return std::round(x * 1e6) / 1e6; };
  return {rounded(iv.lo * scale), rounded(iv.hi * scale)};
}

void run_models(const ModelsOptions& o) {
  const Format format = parse_format(o.format);
  std::vector<Model> models;
  if (o.model.empty()) {
    for (const auto& name : Model::builtin_names()) models.push_back(Model::builtin(name));
  } else {
    models.push_back(Model::load(o.model));
  }
  TableWriter table({"name", "kind", "cohesion", "distributions", "Fr", "theta_deg", "Co", "Omega", "doi", "origin", "citation"});
  for (const Model& m : models) {
    const CalibratedRange& r = m.range();
    // The [distributions] family (docs/model-format.md), or none: a model of means.
    const Cell distributions = m.event_laws()     ? Cell{std::string("splash")}
                               : m.comsalt_laws() ? Cell{std::string("kok-renno-2009")}
                                                  : Cell{NoValue{}};
    table.add_row({m.name(), m.source().kind, m.cohesion_law().has_value(), distributions, range_cell(r.fr),
                   range_cell(r.theta, 180.0 / std::numbers::pi), range_cell(r.co), range_cell(r.omega),
                   m.source().doi.empty() ? Cell{NoValue{}} : Cell{m.source().doi}, m.origin(), m.source().citation});
  }
  table.write(std::cout, format);
}

}  // namespace

void add_models_command(CLI::App& app) {
  auto options = std::make_shared<ModelsOptions>();
  CLI::App* models = app.add_subcommand("models", "List the built-in models and where each comes from");
  models->add_option("--model", options->model, "Describe this model file (or built-in name) instead");
  models->add_option("--format", options->format, "Output: table, csv or json")->capture_default_str();
  models->callback([options] { run_models(*options); });
}

}  // namespace splash::cli
