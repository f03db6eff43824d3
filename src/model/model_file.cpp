// Reads model files (docs/model-format.md). toml++ is compiled header-only (src/internal/toml.hpp), so
// hosts never link it.

#include "band_coordinates.hpp"
#include "model_impl.hpp"
#include "model_contents.hpp"
#include "toml_reader.hpp"
#include "validate.hpp"

#include <cmath>
#include <functional>
#include <sstream>

namespace splash::detail {
namespace {

using ModelReader = TableReader<ModelFileError>;

bool positive(double x) { return x > 0.0; }
bool non_negative(double x) { return x >= 0.0; }
bool any_finite(double) { return true; }
bool correlation(double r) { return r > -1.0 && r < 1.0; }

/// An array of one kind of value (strings, integers or floats), or nullopt.
template <typename T>
std::optional<std::vector<T>> array_of(const toml::array& array) {
  std::vector<T> out;
  for (const toml::node& item : array) {
    const toml::value<T>* v = item.as<T>();
    if (!v) return std::nullopt;
    out.push_back(v->get());
  }
  return out;
}

/// A provenance value: a string, number or boolean, or an array of strings, integers or numbers.
ProvenanceValue provenance_value(const ModelReader& reader, const toml::node& node, std::string_view key) {
  if (const auto* v = node.as_string()) return v->get();
  if (const auto* v = node.as_integer()) return v->get();
  if (const auto* v = node.as_floating_point()) return v->get();
  if (const auto* v = node.as_boolean()) return v->get();
  if (const toml::array* a = node.as_array()) {
    if (auto strings = array_of<std::string>(*a)) return *strings;
    if (auto integers = array_of<std::int64_t>(*a)) return *integers;
    std::vector<double> reals;
    for (const toml::node& item : *a) {
      if (!item.is_number()) {
        reader.fail(&node, key, "a provenance array holds strings or numbers of one kind");
      }
      reals.push_back(*item.value<double>());
    }
    return reals;
  }
  reader.fail(&node, key, "a provenance value is a string, a number, a boolean or an array of them");
}

/// Every entry of [source] but kind, citation and doi, by key path, in key order.
void read_provenance(const ModelReader& reader, const toml::table& table, const std::string& prefix,
                     std::vector<ProvenanceEntry>& out) {
  for (auto&& [key, node] : table) {
    const std::string path = prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
    if (prefix.empty() && (key.str() == "kind" || key.str() == "citation" || key.str() == "doi")) continue;
    if (const toml::table* sub = node.as_table()) {
      read_provenance(reader, *sub, path, out);
    } else {
      out.push_back({path, provenance_value(reader, node, path)});
    }
  }
}

ModelSource read_source(ModelReader& root, std::vector<ProvenanceEntry>& provenance) {
  const toml::table* table = root.subtable("source", true);
  ModelReader reader(root.origin(), *table, "source");
  ModelSource source;
  source.kind = reader.string("kind");
  if (source.kind != "publication" && source.kind != "experiment" && source.kind != "calibration") {
    reader.fail(reader.find("kind"), "kind",
                "unknown source kind \"" + source.kind + "\" (expected publication, experiment or calibration)");
  }
  source.citation = reader.string("citation");
  source.doi = reader.optional_string("doi");
  read_provenance(reader, *table, "", provenance);  // free-form provenance: any further keys are kept
  for (const ProvenanceEntry& e : provenance) source.details.emplace_back(e.path, provenance_text(e.value));
  return source;
}

/// Refuses a key of schema version 2 in a file that declares version 1.
void require_v2(ModelReader& reader, int schema, std::string_view key) {
  if (schema < 2) {
    reader.fail(reader.find(key), key, "needs schema = \"" + std::string(model_schema_v2) + "\" (this file declares \"" +
                                           std::string(model_schema_v1) + "\")");
  }
}

ReboundLaw read_rebound(ModelReader& root, int schema) {
  ModelReader reader(root.origin(), *root.subtable("rebound", true), "rebound");
  ReboundLaw law;
  law.A = reader.number("A", positive, "> 0");
  law.B = reader.number("B", non_negative, ">= 0");
  if (law.A - law.B < 0.0) {
    reader.fail(reader.find("B"), "B", "A - B = " + format_number(law.A - law.B) +
                                           " would give a negative restitution at normal incidence; need B <= A");
  }
  law.A_z = reader.number("A_z", positive, "> 0");
  law.B_z = reader.number("B_z", any_finite, "finite");
  if (law.A_z - law.B_z < 0.0) {
    reader.fail(reader.find("B_z"), "B_z", "A_z - B_z = " + format_number(law.A_z - law.B_z) +
                                               " would give a negative e_z at normal incidence; need B_z <= A_z");
  }
  if (reader.find("bond_energy")) {
    require_v2(reader, schema, "bond_energy");
    law.bond_energy = reader.number("bond_energy", [](double x) { return x >= 0.0 && x <= 1e3; }, "in [0, 1000]");
  }
  if (reader.find("e_floor")) {
    require_v2(reader, schema, "e_floor");
    if (!(law.bond_energy > 0.0)) reader.fail(reader.find("e_floor"), "e_floor", "needs bond_energy > 0 (it bounds the bonds' loss)");
    law.e_floor = reader.number("e_floor", [](double x) { return x >= 0.0 && x <= 1.0; }, "in [0, 1]");
  }
  reader.reject_unknown({"A", "B", "A_z", "B_z", "bond_energy", "e_floor"});
  return law;
}

EjectaLaw read_ejecta(ModelReader& root, int schema) {
  ModelReader reader(root.origin(), *root.subtable("ejecta", true), "ejecta");
  EjectaLaw law;
  law.fr_c0 = reader.number("Fr_c0", non_negative, ">= 0");
  law.alpha = reader.number("alpha", positive, "> 0");
  for (const auto& [key, field] : {std::pair{"onset_width", &EjectaLaw::onset_width},
                                   std::pair{"threshold_angle_exponent", &EjectaLaw::threshold_angle_exponent}}) {
    if (!reader.find(key)) continue;
    require_v2(reader, schema, key);
    law.*field = reader.number(key, [](double x) { return x >= 0.0 && x <= 100.0; }, "in [0, 100]");
  }
  if (reader.find("cohesive_threshold_angle_shift")) {
    require_v2(reader, schema, "cohesive_threshold_angle_shift");
    law.cohesive_threshold_angle_shift =
        reader.number("cohesive_threshold_angle_shift", [](double x) { return x >= -100.0 && x <= 100.0; }, "in [-100, 100]");
  }
  if (reader.find("onset_scale")) {
    require_v2(reader, schema, "onset_scale");
    const std::string scale = reader.string("onset_scale");
    if (scale == "cohesionless_threshold") {
      law.onset_scale = OnsetScale::cohesionless_threshold;
    } else if (scale != "threshold") {
      reader.fail(reader.find("onset_scale"), "onset_scale",
                  "unknown onset scale \"" + scale + "\" (expected threshold or cohesionless_threshold)");
    }
  }
  reader.reject_unknown({"Fr_c0", "alpha", "onset_width", "threshold_angle_exponent", "cohesive_threshold_angle_shift", "onset_scale"});
  return law;
}

std::optional<CohesionLaw> read_cohesion(ModelReader& root, int schema) {
  const toml::table* table = root.subtable("cohesion", false);
  if (!table) return std::nullopt;
  ModelReader reader(root.origin(), *table, "cohesion");
  CohesionLaw law;
  if (reader.find("form")) {
    const std::string form = reader.string("form");
    if (form == "effective_gravity") {
      law.form = CohesionForm::effective_gravity;
      reader.reject_unknown({"form"});
      return law;
    }
    if (form == "smooth_power_laws") {
      require_v2(reader, schema, "form");
      law.form = CohesionForm::smooth_power_laws;
    } else if (form != "power_laws") {
      reader.fail(reader.find("form"), "form",
                  "unknown cohesion form \"" + form + "\" (expected power_laws, smooth_power_laws or effective_gravity)");
    }
  }
  law.co_c0 = reader.number("Co_c0", positive, "> 0");
  law.omega0 = reader.number("Omega0", [](double x) { return x > 0.0 && x < 1.0; }, "in (0, 1) (a mass fraction)");
  // The smooth form's factors tend to the cohesionless law as Co -> 0 only with exponents > 0.
  const bool smooth = law.form == CohesionForm::smooth_power_laws;
  law.beta_frc = smooth ? reader.number("beta_Frc", positive, "> 0 (form smooth_power_laws)")
                        : reader.number("beta_Frc", non_negative, ">= 0");
  law.beta_n0 = smooth ? reader.number("beta_N0", positive, "> 0 (form smooth_power_laws)")
                       : reader.number("beta_N0", non_negative, ">= 0");
  law.delta_frc = reader.number("delta_Frc", non_negative, ">= 0");
  law.delta_n0 = reader.number("delta_N0", non_negative, ">= 0");
  if (reader.find("Co_c0_N0")) law.co_c0_n0 = reader.number("Co_c0_N0", positive, "> 0");
  reader.reject_unknown({"form", "Co_c0", "Co_c0_N0", "Omega0", "beta_Frc", "beta_N0", "delta_Frc", "delta_N0"});
  return law;
}

/// A linear predictor: an array [c0, c_ln_Fr, c_sin_theta] or [c0, c_ln_Fr, c_sin_theta, c_cohesion]
/// (three: no dependence on the bed's cohesion), each coefficient in [-limit, limit].
LinearPredictor read_predictor(ModelReader& reader, std::string_view key, double limit) {
  const toml::node& node = reader.require(key);
  const toml::array* array = node.as_array();
  if (!array || (array->size() != 3 && array->size() != 4)) {
    reader.fail(&node, key, "expected an array of three or four numbers [c0, c_ln_Fr, c_sin_theta(, c_cohesion)]");
  }
  const auto within = [limit](double x) { return std::fabs(x) <= limit; };
  const std::string rule = "in [-" + detail::format_number(limit) + ", " + detail::format_number(limit) + "]";
  LinearPredictor p;
  p.c0 = reader.check_number(*array->get(0), key, within, rule);
  p.c_ln_fr = reader.check_number(*array->get(1), key, within, rule);
  p.c_sin = reader.check_number(*array->get(2), key, within, rule);
  if (array->size() == 4) p.c_cohesion = reader.check_number(*array->get(3), key, within, rule);
  return p;
}

// Bounds of the [distributions] values: each far beyond what a fit gives (docs/model-format.md), so that
// a typo such as ln_speed = 1e308 is refused with its line rather than sampling nothing.
constexpr double logit_limit = 1e3;        // a rebound probability's logit coefficients
constexpr double angle_limit_deg = 1e4;    // an angle predictor's coefficients
constexpr double ln_speed_limit = 20.0;    // e^20 sqrt(g d): no grain is that fast
bool in_closed(double x, double lo, double hi) { return x >= lo && x <= hi; }

const std::initializer_list<std::string_view> rebound_distribution_keys = {"probability_logit", "e_cv", "angle_deg",
                                                                           "angle_sd_deg", "e_angle_correlation"};
/// The keys of [distributions.ejecta], with a negative binomial count and with a Poisson one (no shape).
const std::initializer_list<std::string_view> ejecta_distribution_keys = {
    "count", "count_shape", "ln_speed", "ln_speed_sd", "angle_deg", "angle_sd_deg", "speed_angle_correlation", "rise"};
const std::initializer_list<std::string_view> poisson_ejecta_distribution_keys = {
    "count", "ln_speed", "ln_speed_sd", "angle_deg", "angle_sd_deg", "speed_angle_correlation", "rise"};

EventLaws read_event_laws(ModelReader& root, ModelReader& reader) {
  EventLaws laws;
  {
    ModelReader rebound(root.origin(), *reader.subtable("rebound", true), "distributions.rebound");
    laws.rebound_logit = read_predictor(rebound, "probability_logit", logit_limit);
    laws.e_cv = rebound.number("e_cv", [](double x) { return x > 0.0 && x <= 10.0; }, "in (0, 10]");
    laws.rebound_angle_deg = read_predictor(rebound, "angle_deg", angle_limit_deg);
    laws.rebound_angle_sd_deg = rebound.number("angle_sd_deg", [](double x) { return x > 0.0 && x <= 1e3; }, "in (0, 1000] degrees");
    laws.e_angle_correlation = rebound.number("e_angle_correlation", correlation, "in (-1, 1)");
    rebound.reject_unknown(rebound_distribution_keys);
  }
  {
    ModelReader ejecta(root.origin(), *reader.subtable("ejecta", true), "distributions.ejecta");
    const std::string count = ejecta.string("count");
    if (count == "poisson") {
      laws.count = CountFamily::poisson;
    } else if (count == "negative_binomial") {
      laws.count = CountFamily::negative_binomial;
      laws.count_shape = ejecta.number("count_shape", [](double x) { return x > 0.0 && x <= 1e12; }, "in (0, 1e12]");
    } else {
      ejecta.fail(ejecta.find("count"), "count",
                  "unknown count family \"" + count + "\" (expected poisson or negative_binomial)");
    }
    laws.ln_speed = read_predictor(ejecta, "ln_speed", ln_speed_limit);
    laws.ln_speed_sd = ejecta.number("ln_speed_sd", [](double x) { return in_closed(x, 1e-6, 10.0); }, "in [1e-6, 10]");
    laws.ejection_angle_deg = read_predictor(ejecta, "angle_deg", angle_limit_deg);
    laws.ejection_angle_sd_deg = ejecta.number("angle_sd_deg", [](double x) { return x > 0.0 && x <= 1e3; }, "in (0, 1000] degrees");
    laws.speed_angle_correlation = ejecta.number("speed_angle_correlation", correlation, "in (-1, 1)");
    if (ejecta.find("rise")) {
      laws.ejecta_rise = ejecta.number("rise", [](double x) { return in_closed(x, 0.0, 1000.0); }, "in [0, 1000] (grain diameters)");
    }
    ejecta.reject_unknown(laws.count == CountFamily::poisson ? poisson_ejecta_distribution_keys : ejecta_distribution_keys);
  }
  return laws;
}

/// [low, high] with low < high, both obeying `rule`.
Interval open_interval(ModelReader& reader, std::string_view key, const std::function<bool(double)>& rule,
                       std::string_view rule_text) {
  const Interval i = reader.interval(key, rule, rule_text);
  if (!(i.lo < i.hi)) reader.fail(reader.find(key), key, "needs low < high, not an empty range");
  return i;
}

ComsaltLaws read_comsalt(ModelReader& root, ModelReader& reader) {
  ComsaltLaws laws;
  const Interval angles = open_interval(reader, "angle_clip_deg", [](double x) { return x >= 0.0 && x <= 180.0; },
                                        "in [0, 180] degrees");
  laws.angle_lo_deg = angles.lo;
  laws.angle_hi_deg = angles.hi;
  {
    ModelReader rebound(root.origin(), *reader.subtable("rebound", true), "distributions.rebound");
    laws.rebound_probability_max = rebound.number("probability_max", [](double x) { return x > 0.0 && x <= 1.0; }, "in (0, 1]");
    laws.rebound_fr_scale = rebound.number("probability_fr_scale", positive, "> 0");
    laws.e_squared_mean = rebound.number("e_squared_mean", any_finite, "finite");
    laws.e_squared_sd = rebound.number("e_squared_sd", positive, "> 0");
    const Interval clip = open_interval(rebound, "e_squared_clip", [](double x) { return x >= 0.0 && x <= 1.0; }, "in [0, 1]");
    laws.e_squared_lo = clip.lo;
    laws.e_squared_hi = clip.hi;
    laws.rebound_angle_mean_deg = rebound.number("angle_mean_deg", positive, "> 0");
    rebound.reject_unknown({"probability_max", "probability_fr_scale", "e_squared_mean", "e_squared_sd", "e_squared_clip",
                            "angle_mean_deg"});
  }
  {
    ModelReader ejecta(root.origin(), *reader.subtable("ejecta", true), "distributions.ejecta");
    laws.ejection_speed_scale = ejecta.number("speed_scale", positive, "> 0");
    laws.ejection_angle_mean_deg = ejecta.number("angle_mean_deg", positive, "> 0");
    laws.no_rebound_rule = ejecta.boolean_or("no_rebound_rule", false);
    ejecta.reject_unknown({"speed_scale", "angle_mean_deg", "no_rebound_rule"});
  }
  return laws;
}

/// [distributions]: this project's families (family = "splash", the default: EventLaws) or COMSALT's
/// (family = "kok-renno-2009": ComsaltLaws).
void read_distributions(ModelReader& root, ModelData& data) {
  const toml::table* table = root.subtable("distributions", false);
  if (!table) return;
  ModelReader reader(root.origin(), *table, "distributions");
  const std::string family = reader.find("family") ? reader.string("family") : "splash";
  if (family == "splash") {
    data.families = read_event_laws(root, reader);
    reader.reject_unknown({"family", "rebound", "ejecta"});
  } else if (family == "kok-renno-2009") {
    data.families = read_comsalt(root, reader);
    reader.reject_unknown({"family", "angle_clip_deg", "rebound", "ejecta"});
  } else {
    reader.fail(reader.find("family"), "family",
                "unknown distribution family \"" + family + "\" (expected splash or kok-renno-2009)");
  }
}

CalibratedRange read_range(ModelReader& root, Interval& theta_deg) {
  ModelReader reader(root.origin(), *root.subtable("range", true), "range");
  CalibratedRange range;
  range.fr = reader.interval("Fr", non_negative, ">= 0");
  const Interval deg = reader.interval("theta_deg", [](double x) { return x > 0.0 && x <= 90.0; }, "in (0, 90] degrees");
  theta_deg = deg;
  range.theta = {deg.lo * (half_pi / 90.0), deg.hi * (half_pi / 90.0)};
  range.co = reader.interval("Co", non_negative, ">= 0");
  range.omega = reader.interval("Omega", [](double x) { return x >= 0.0 && x < 1.0; }, "in [0, 1) (a mass fraction)");
  reader.reject_unknown({"Fr", "theta_deg", "Co", "Omega"});
  return range;
}

/// One [uncertainty...] entry: a number, or an array of numbers for a predictor (stored as "key[i]").
void read_uncertainty(ModelReader& keys, const std::string& prefix, std::string_view key,
                      std::vector<std::pair<std::string, double>>& out) {
  const toml::node* node = keys.find(key);
  if (!node) return;
  const std::string path = prefix + "." + std::string(key);
  if (const toml::array* array = node->as_array()) {
    for (std::size_t i = 0; i < array->size(); ++i) {
      out.emplace_back(path + "[" + std::to_string(i) + "]", keys.check_number(*array->get(i), key, non_negative, ">= 0"));
    }
  } else {
    out.emplace_back(path, keys.check_number(*node, key, non_negative, ">= 0"));
  }
}

/// [uncertainty.TABLE] KEY = standard error, for keys that exist in the law tables.
/// [uncertainty.band]: coordinates that name the model's parameters (a logarithm's > 0), a symmetric
/// covariance over them with variances >= 0 and correlations within [-1, 1], and the spreads.
UncertaintyBand read_band(ModelReader& root, const toml::table& table, LawSet laws) {
  ModelReader reader(root.origin(), table, "uncertainty.band");
  UncertaintyBand band;
  band.packings = static_cast<std::int64_t>(reader.number("packings", [](double x) { return x >= 1.0 && x <= 1e6 && x == std::floor(x); },
                                                          "a whole number >= 1"));
  const toml::node& names = reader.require("coordinates");
  const toml::array* list = names.as_array();
  if (!list || list->empty()) reader.fail(&names, "coordinates", "expected a non-empty array of parameter names");
  for (const toml::node& item : *list) {
    const auto* name = item.as_string();
    const BandCoordinate c = name ? band_coordinate(laws, name->get()) : BandCoordinate{};
    if (!c.field) {
      reader.fail(&item, "coordinates", "not a parameter of this model's laws: " +
                                            (name ? "\"" + name->get() + "\"" : std::string("a non-string")) +
                                            " (expected e.g. \"rebound.A\" or \"ln ejecta.Fr_c0\")");
    }
    if (c.logarithm && !(*c.field > 0.0)) reader.fail(&item, "coordinates", "the logarithm of a parameter that is not > 0");
    band.coordinates.push_back(name->get());
  }
  const std::size_t n = band.coordinates.size();
  const toml::node& matrix = reader.require("covariance");
  const toml::array* rows = matrix.as_array();
  if (!rows || rows->size() != n) reader.fail(&matrix, "covariance", "expected " + std::to_string(n) + " rows, one per coordinate");
  for (const toml::node& row_node : *rows) {
    const toml::array* row = row_node.as_array();
    if (!row || row->size() != n) reader.fail(&row_node, "covariance", "expected rows of " + std::to_string(n) + " numbers");
    for (const toml::node& x : *row) band.covariance.push_back(reader.check_number(x, "covariance", any_finite, "finite"));
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double vi = band.covariance[i * n + i];
    if (!(vi >= 0.0)) reader.fail(&matrix, "covariance", "a variance is < 0 (row " + std::to_string(i + 1) + ")");
    for (std::size_t j = 0; j < i; ++j) {
      const double cij = band.covariance[i * n + j], cji = band.covariance[j * n + i];
      const double bound = std::sqrt(vi * band.covariance[j * n + j]);
      if (std::fabs(cij - cji) > 1e-9 * bound || std::fabs(cij) > bound * (1.0 + 1e-9)) {
        reader.fail(&matrix, "covariance", "not a covariance: rows " + std::to_string(j + 1) + " and " + std::to_string(i + 1) +
                                               " are not symmetric or correlate beyond 1");
      }
    }
  }
  band.n_ej_spread_relative = reader.number("n_ej_spread_relative", non_negative, ">= 0");
  band.n_ej_spread_poisson = reader.number("n_ej_spread_poisson", non_negative, ">= 0");
  band.e_spread = reader.number("e_spread", non_negative, ">= 0");
  band.e_z_spread = reader.number("e_z_spread", non_negative, ">= 0");
  for (const auto& [key, field] : {std::pair{"n_ej_misfit_relative", &UncertaintyBand::n_ej_misfit_relative},
                                   std::pair{"n_ej_misfit_poisson", &UncertaintyBand::n_ej_misfit_poisson},
                                   std::pair{"e_misfit", &UncertaintyBand::e_misfit},
                                   std::pair{"e_z_misfit", &UncertaintyBand::e_z_misfit}}) {
    if (reader.find(key)) band.*field = reader.number(key, [](double x) { return x >= 0.0 && x <= 1e3; }, "in [0, 1000]");
  }
  reader.reject_unknown({"packings", "coordinates", "covariance", "n_ej_spread_relative", "n_ej_spread_poisson", "e_spread",
                         "e_z_spread", "n_ej_misfit_relative", "n_ej_misfit_poisson", "e_misfit", "e_z_misfit"});
  return band;
}

std::vector<std::pair<std::string, double>> read_uncertainties(ModelReader& root, ModelData& data, int schema) {
  const bool has_cohesion = data.cohesion.has_value(), has_distributions = data.event_laws() != nullptr;
  std::vector<std::pair<std::string, double>> out;
  const toml::table* table = root.subtable("uncertainty", false);
  if (!table) return out;
  ModelReader reader(root.origin(), *table, "uncertainty");
  if (const toml::table* band = reader.subtable("band", false)) {
    require_v2(reader, schema, "band");
    data.band = read_band(root, *band, LawSet{data.rebound, data.ejecta, data.cohesion});
  }
  struct Section {
    std::string_view name;
    std::initializer_list<std::string_view> keys;
  };
  const Section sections[] = {
      {"rebound", {"A", "B", "A_z", "B_z", "bond_energy", "e_floor"}},
      {"ejecta", {"Fr_c0", "alpha", "onset_width", "threshold_angle_exponent", "cohesive_threshold_angle_shift"}},
      {"cohesion", {"Co_c0", "Co_c0_N0", "Omega0", "beta_Frc", "beta_N0", "delta_Frc", "delta_N0"}},
  };
  for (const Section& section : sections) {
    const toml::table* sub = reader.subtable(section.name, false);
    if (!sub) continue;
    if (section.name == "cohesion" && !has_cohesion) {
      reader.fail(sub, section.name, "uncertainties given for a cohesion law the model does not have");
    }
    ModelReader keys(root.origin(), *sub, "uncertainty." + std::string(section.name));
    for (auto key : section.keys) read_uncertainty(keys, std::string(section.name), key, out);
    keys.reject_unknown(section.keys);
  }
  if (const toml::table* sub = reader.subtable("distributions", false)) {
    if (!has_distributions) reader.fail(sub, "distributions", "uncertainties given for distributions the model does not have");
    ModelReader dist(root.origin(), *sub, "uncertainty.distributions");
    const Section parts[] = {{"rebound", rebound_distribution_keys}, {"ejecta", ejecta_distribution_keys}};
    for (const Section& part : parts) {
      const toml::table* table = dist.subtable(part.name, false);
      if (!table) continue;
      ModelReader keys(root.origin(), *table, "uncertainty.distributions." + std::string(part.name));
      for (auto key : part.keys) read_uncertainty(keys, "distributions." + std::string(part.name), key, out);
      keys.reject_unknown(part.keys);
    }
    dist.reject_unknown({"rebound", "ejecta"});
  }
  reader.reject_unknown({"rebound", "ejecta", "cohesion", "distributions", "band"});
  return out;
}

}  // namespace

ModelData parse_model(std::string_view text, const std::string& origin) {
  toml::table root_table;
  try {
    root_table = detail::parse_toml(text, origin);
  } catch (const toml::parse_error& err) {
    throw ModelFileError(origin, static_cast<int>(err.source().begin.line), "",
                         "not valid TOML: " + std::string(err.description()));
  }
  ModelReader root(origin, root_table, "");
  const toml::node& schema_node = root.require("schema");
  const std::string schema_name = root.string("schema");
  const int schema = schema_name == model_schema_v1 ? 1 : schema_name == model_schema_v2 ? 2 : 0;
  if (schema == 0) {
    root.fail(&schema_node, "schema",
              "unknown schema \"" + schema_name + "\" (this library reads \"" + std::string(model_schema_v1) + "\" and \"" +
                  std::string(model_schema_v2) + "\")");
  }
  ModelData data;
  data.origin = origin;
  data.name = root.string("name");
  if (data.name.empty()) root.fail(root.find("name"), "name", "must not be empty");
  data.description = root.optional_string("description");
  data.source = read_source(root, data.provenance);
  data.rebound = read_rebound(root, schema);
  data.ejecta = read_ejecta(root, schema);
  data.cohesion = read_cohesion(root, schema);
  if (data.rebound.bond_energy > 0.0 && !data.cohesion) {
    const toml::node* c = root_table["rebound"]["bond_energy"].node();
    throw ModelFileError(origin, c ? line_of(*c) : 0, "rebound.bond_energy",
                         "a bond energy needs a [cohesion] table (its Omega0 sets the bond covariate)");
  }
  if (data.ejecta.cohesive_threshold_angle_shift != 0.0 && !data.cohesion) {
    const toml::node* c = root_table["ejecta"]["cohesive_threshold_angle_shift"].node();
    throw ModelFileError(origin, c ? line_of(*c) : 0, "ejecta.cohesive_threshold_angle_shift",
                         "the bonds' part of the threshold needs a [cohesion] table (without one there is none)");
  }
  read_distributions(root, data);
  if (const EventLaws* laws = data.event_laws()) {
    data.e_floor = normal_end(-1.0 / laws->e_cv);
    data.min_ejecta_vz = std::sqrt(2.0 * laws->ejecta_rise);
    data.ln_min_ejecta_vz = std::log(data.min_ejecta_vz);
    data.inv_ln_speed_sd = 1.0 / laws->ln_speed_sd;
    const double rho_e = laws->e_angle_correlation, rho_v = laws->speed_angle_correlation;
    data.rebound_angle_sd_given_e = std::sqrt(1.0 - rho_e * rho_e);
    data.ejection_angle_sd_given_speed = std::sqrt(1.0 - rho_v * rho_v);
    if (laws->count == CountFamily::negative_binomial) {
      data.count_gamma = gamma_shape(laws->count_shape);
      data.inv_count_shape = 1.0 / laws->count_shape;
    }
  }
  data.range = read_range(root, data.range_theta_deg);
  // The mean restitution may not exceed 1 anywhere in the calibrated range; e(theta) = A - B sin(theta)
  // is largest at the lowest angle.
  const double e_max = data.rebound.A - data.rebound.B * std::sin(data.range.theta.lo);
  if (e_max > 1.0) {
    const toml::node* a = root_table["rebound"]["A"].node();
    throw ModelFileError(origin, a ? line_of(*a) : 0, "rebound.A",
                         "e = A - B sin(theta) = " + format_number(e_max) +
                             " exceeds 1 at the lowest calibrated angle, " +
                             format_number(data.range.theta.lo * 90.0 / half_pi) + " deg");
  }
  data.uncertainties = read_uncertainties(root, data, schema);
  root.reject_unknown({"schema", "name", "description", "source", "rebound", "ejecta", "cohesion", "distributions", "range",
                      "uncertainty"});
  return data;
}

ModelContents read_model_toml(std::string_view text, const std::string& origin) { return parse_model(text, origin); }

}  // namespace splash::detail
