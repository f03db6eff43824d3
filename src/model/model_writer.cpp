// Writes model files (docs/model-format.md): the one writer of the format that model_file.cpp reads.
// Sections come in the reader's order, each a toml++ table written as text by toml_writer (keys sorted).
#include "model_contents.hpp"
#include "toml.hpp"
#include "toml_writer.hpp"

#include <map>
#include <sstream>

namespace splash::detail {
namespace {

toml::array numbers(std::initializer_list<double> values) {
  toml::array a;
  for (double v : values) a.push_back(v);
  return a;
}

toml::array interval(Interval i) { return numbers({i.lo, i.hi}); }

/// [c0, c_ln_Fr, c_sin_theta], with c_cohesion when the predictor has one.
toml::array predictor(const LinearPredictor& p) {
  toml::array a = numbers({p.c0, p.c_ln_fr, p.c_sin});
  if (p.c_cohesion != 0.0) a.push_back(p.c_cohesion);
  return a;
}

/// The table that holds key path "a.b.key" below `root` (made as needed), and "key" in `leaf`.
toml::table& parent_of(toml::table& root, const std::string& path, std::string& leaf) {
  toml::table* table = &root;
  std::size_t begin = 0;
  for (std::size_t dot; (dot = path.find('.', begin)) != std::string::npos; begin = dot + 1) {
    table = table->emplace<toml::table>(path.substr(begin, dot - begin)).first->second.as_table();
  }
  leaf = path.substr(begin);
  return *table;
}

void insert_value(toml::table& root, const std::string& path, const ProvenanceValue& value) {
  std::string leaf;
  toml::table& table = parent_of(root, path, leaf);
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::vector<std::string>> || std::is_same_v<T, std::vector<std::int64_t>> ||
                      std::is_same_v<T, std::vector<double>>) {
          toml::array a;
          for (const auto& x : v) a.push_back(x);
          table.insert_or_assign(leaf, std::move(a));
        } else {
          table.insert_or_assign(leaf, v);
        }
      },
      value);
}

toml::table source_table(const ModelContents& m) {
  toml::table t{{"kind", m.source.kind}, {"citation", m.source.citation}};
  if (!m.source.doi.empty()) t.insert("doi", m.source.doi);
  for (const ProvenanceEntry& e : m.provenance) insert_value(t, e.path, e.value);
  return t;
}

toml::table cohesion_table(const CohesionLaw& c) {
  if (c.form == CohesionForm::effective_gravity) return toml::table{{"form", "effective_gravity"}};
  toml::table t{{"Co_c0", c.co_c0},         {"Omega0", c.omega0},       {"beta_Frc", c.beta_frc},
                {"beta_N0", c.beta_n0},     {"delta_Frc", c.delta_frc}, {"delta_N0", c.delta_n0}};
  if (c.co_c0_n0 > 0.0) t.insert("Co_c0_N0", c.co_c0_n0);
  if (c.form == CohesionForm::smooth_power_laws) t.insert("form", "smooth_power_laws");
  return t;
}

toml::table rebound_table(const ReboundLaw& r) {
  toml::table t{{"A", r.A}, {"B", r.B}, {"A_z", r.A_z}, {"B_z", r.B_z}};
  if (r.bond_energy != 0.0) t.insert("bond_energy", r.bond_energy);
  if (r.e_floor != 0.0) t.insert("e_floor", r.e_floor);
  return t;
}

toml::table ejecta_table(const EjectaLaw& e) {
  toml::table t{{"Fr_c0", e.fr_c0}, {"alpha", e.alpha}};
  if (e.onset_width != 0.0) t.insert("onset_width", e.onset_width);
  if (e.threshold_angle_exponent != 0.0) t.insert("threshold_angle_exponent", e.threshold_angle_exponent);
  if (e.cohesive_threshold_angle_shift != 0.0) t.insert("cohesive_threshold_angle_shift", e.cohesive_threshold_angle_shift);
  if (e.onset_scale == OnsetScale::cohesionless_threshold) t.insert("onset_scale", "cohesionless_threshold");
  return t;
}

toml::table event_laws_table(const EventLaws& l) {
  toml::table rebound{{"probability_logit", predictor(l.rebound_logit)},
                      {"e_cv", l.e_cv},
                      {"angle_deg", predictor(l.rebound_angle_deg)},
                      {"angle_sd_deg", l.rebound_angle_sd_deg},
                      {"e_angle_correlation", l.e_angle_correlation}};
  toml::table ejecta{{"count", l.count == CountFamily::poisson ? "poisson" : "negative_binomial"},
                     {"ln_speed", predictor(l.ln_speed)},
                     {"ln_speed_sd", l.ln_speed_sd},
                     {"angle_deg", predictor(l.ejection_angle_deg)},
                     {"angle_sd_deg", l.ejection_angle_sd_deg},
                     {"speed_angle_correlation", l.speed_angle_correlation}};
  if (l.count == CountFamily::negative_binomial) ejecta.insert("count_shape", l.count_shape);
  if (l.ejecta_rise > 0.0) ejecta.insert("rise", l.ejecta_rise);
  return toml::table{{"rebound", std::move(rebound)}, {"ejecta", std::move(ejecta)}};
}

toml::table comsalt_table(const ComsaltLaws& l) {
  toml::table rebound{{"probability_max", l.rebound_probability_max},
                      {"probability_fr_scale", l.rebound_fr_scale},
                      {"e_squared_mean", l.e_squared_mean},
                      {"e_squared_sd", l.e_squared_sd},
                      {"e_squared_clip", numbers({l.e_squared_lo, l.e_squared_hi})},
                      {"angle_mean_deg", l.rebound_angle_mean_deg}};
  toml::table ejecta{{"speed_scale", l.ejection_speed_scale}, {"angle_mean_deg", l.ejection_angle_mean_deg}};
  if (l.no_rebound_rule) ejecta.insert("no_rebound_rule", true);
  return toml::table{{"family", "kok-renno-2009"},
                     {"angle_clip_deg", numbers({l.angle_lo_deg, l.angle_hi_deg})},
                     {"rebound", std::move(rebound)},
                     {"ejecta", std::move(ejecta)}};
}

/// [uncertainty]: "table.key" -> number, "table.key[i]" -> element i of an array.
toml::table uncertainty_table(const std::vector<std::pair<std::string, double>>& errors) {
  toml::table root;
  std::map<std::string, std::vector<double>> arrays;  // by path without the index, in index order
  std::vector<std::string> array_order;
  for (const auto& [path, se] : errors) {
    const std::size_t bracket = path.find('[');
    if (bracket == std::string::npos) {
      insert_value(root, path, se);
      continue;
    }
    const std::string base = path.substr(0, bracket);
    if (!arrays.count(base)) array_order.push_back(base);
    arrays[base].push_back(se);
  }
  for (const auto& base : array_order) insert_value(root, base, arrays[base]);
  return root;
}

/// [uncertainty.band]: the covariance as one array per row.
toml::table band_table(const UncertaintyBand& b) {
  const std::size_t n = b.coordinates.size();
  toml::array names, rows;
  for (const auto& c : b.coordinates) names.push_back(c);
  for (std::size_t i = 0; i < n; ++i) {
    toml::array row;
    for (std::size_t j = 0; j < n; ++j) row.push_back(b.covariance[i * n + j]);
    rows.push_back(std::move(row));
  }
  toml::table t{{"packings", b.packings},
                {"coordinates", std::move(names)},
                {"covariance", std::move(rows)},
                {"n_ej_spread_relative", b.n_ej_spread_relative},
                {"n_ej_spread_poisson", b.n_ej_spread_poisson},
                {"e_spread", b.e_spread},
                {"e_z_spread", b.e_z_spread}};
  // The misfit terms, where the fit found any (a file without them reads as 0).
  for (const auto& [key, value] : {std::pair{"n_ej_misfit_relative", b.n_ej_misfit_relative},
                                   std::pair{"n_ej_misfit_poisson", b.n_ej_misfit_poisson}, std::pair{"e_misfit", b.e_misfit},
                                   std::pair{"e_z_misfit", b.e_z_misfit}}) {
    if (value != 0.0) t.insert(key, value);
  }
  return t;
}

/// One top-level section: a table of one key.
void section(std::ostream& out, const char* key, toml::table table) {
  out << "\n" << toml_text(toml::table{{key, std::move(table)}}) << "\n";
}

}  // namespace

std::string write_model_toml(const ModelContents& m) {
  std::ostringstream out;
  const std::string_view schema =
      needs_schema_v2(m.rebound, m.ejecta, m.cohesion, m.band.has_value()) ? model_schema_v2 : model_schema_v1;
  out << toml_text(toml::table{{"schema", std::string(schema)}}) << "\n" << toml_text(toml::table{{"name", m.name}}) << "\n";
  if (!m.description.empty()) out << toml_text(toml::table{{"description", m.description}}) << "\n";
  section(out, "source", source_table(m));
  section(out, "rebound", rebound_table(m.rebound));
  section(out, "ejecta", ejecta_table(m.ejecta));
  if (m.cohesion) section(out, "cohesion", cohesion_table(*m.cohesion));
  if (const EventLaws* l = m.event_laws()) section(out, "distributions", event_laws_table(*l));
  if (const ComsaltLaws* l = m.comsalt_laws()) section(out, "distributions", comsalt_table(*l));
  section(out, "range", toml::table{{"Fr", interval(m.range.fr)},
                                    {"theta_deg", interval(m.range_theta_deg)},
                                    {"Co", interval(m.range.co)},
                                    {"Omega", interval(m.range.omega)}});
  if (!m.uncertainties.empty() || m.band) {
    toml::table uncertainty = uncertainty_table(m.uncertainties);
    if (m.band) uncertainty.insert("band", band_table(*m.band));
    section(out, "uncertainty", std::move(uncertainty));
  }
  return out.str();
}

std::string provenance_text(const ProvenanceValue& value) {
  if (const auto* s = std::get_if<std::string>(&value)) return *s;
  toml::table t;
  insert_value(t, "v", value);
  return toml_value_text(*t.get("v"));
}

}  // namespace splash::detail
