#include "commands.hpp"
#include "table_writer.hpp"

#include <splash/splash.hpp>

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <numbers>

namespace splash::cli {
namespace {

struct ModelsOptions {
  std::string format = "table";
  std::string model;  // a model file to describe instead of the built-ins
};

std::string interval_text(const Interval& iv, double scale = 1.0) {
  auto fmt = [](double x) {
    std::string s = std::to_string(x);
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  };
  return "[" + fmt(iv.lo * scale) + ", " + fmt(iv.hi * scale) + "]";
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
    table.add_row({m.name(), m.source().kind, std::string(m.cohesion_law() ? "yes" : "no"),
                   std::string(m.event_laws() ? "yes" : (m.comsalt_laws() ? "comsalt" : "no")), interval_text(r.fr),
                   interval_text(r.theta, 180.0 / std::numbers::pi), interval_text(r.co), interval_text(r.omega),
                   m.source().doi.empty() ? std::string("-") : m.source().doi, m.origin(), m.source().citation});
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
