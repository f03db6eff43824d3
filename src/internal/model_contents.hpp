// What a model file says (schemas splash-model/1 and /2, docs/model-format.md), as plain data: the reader
// (src/model/model_file.cpp) fills it and the writer (src/model/model_writer.cpp) writes it back, so the format lives in
// one place and the calibration only assembles these values. A model adds to it the constants its
// sampler derives (src/model/model_impl.hpp).
#ifndef SPLASH_INTERNAL_MODEL_CONTENTS_HPP
#define SPLASH_INTERNAL_MODEL_CONTENTS_HPP

#include <splash/event.hpp>
#include <splash/laws.hpp>
#include <splash/model.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace splash::detail {

/// The schemas a model file may declare: version 1, the paper's laws, and version 2, which adds the
/// smooth onset, the angle-dependent threshold and the smooth cohesion form (docs/model-format.md).
/// Both are read; the writer declares the first that holds the model, so a file that uses none of
/// version 2's terms stays readable by a version-1 reader.
inline constexpr std::string_view model_schema_v1 = "splash-model/1";
inline constexpr std::string_view model_schema_v2 = "splash-model/2";

/// The two bands of a calibrated law ([uncertainty.band], schema 2, docs/model-format.md): the
/// covariance of its fitted parameters in the coordinates the fit used (band_coordinates.hpp), and how
/// far one packing's point mean strays from the mean over packings.
struct UncertaintyBand {
  std::int64_t packings = 1;             ///< K, the packings the law was fitted to
  std::vector<std::string> coordinates;  ///< "rebound.A", "ln ejecta.Fr_c0", ...
  std::vector<double> covariance;        ///< n x n over the coordinates, row-major
  /// One packing's mean N_ej about the mean over packings: variance n_ej_spread_poisson N_ej +
  /// (n_ej_spread_relative N_ej)^2; of e and e_z: standard deviations.
  double n_ej_spread_relative = 0.0, n_ej_spread_poisson = 0.0, e_spread = 0.0, e_z_spread = 0.0;
  /// The law's misfit, how far the mean over packings strays from the law beyond its errors, in the
  /// same forms; in the mean band (docs/theory.md, "Two bands"). Optional in a file: absent, 0.
  double n_ej_misfit_relative = 0.0, n_ej_misfit_poisson = 0.0, e_misfit = 0.0, e_z_misfit = 0.0;
};

/// Whether the laws (and a band) need schema version 2.
inline bool needs_schema_v2(const ReboundLaw& rebound, const EjectaLaw& ejecta, const std::optional<CohesionLaw>& cohesion,
                            bool band) {
  return rebound.bond_energy != 0.0 || ejecta.onset_width != 0.0 || ejecta.threshold_angle_exponent != 0.0 ||
         ejecta.cohesive_threshold_angle_shift != 0.0 || ejecta.onset_scale != OnsetScale::threshold ||
         (cohesion && cohesion->form == CohesionForm::smooth_power_laws) || band;
}

/// A provenance value of [source]: a string, a number, a boolean, or an array of one of them.
using ProvenanceValue = std::variant<std::string, std::int64_t, double, bool, std::vector<std::string>,
                                     std::vector<std::int64_t>, std::vector<double>>;

/// One entry of [source] besides kind, citation and doi, by its key path ("tool", "dem.k_n",
/// "fit.ks.e"); the reader gives them in key order, table by table.
struct ProvenanceEntry {
  std::string path;
  ProvenanceValue value;
};

struct ModelContents {
  std::string name;
  std::string description;  ///< empty: none
  ModelSource source;       ///< kind, citation, doi; its `details` are `provenance` as text
  std::vector<ProvenanceEntry> provenance;
  ReboundLaw rebound;
  EjectaLaw ejecta;
  std::optional<CohesionLaw> cohesion;
  /// The families of its splash events ([distributions]): none (a model of means), this project's
  /// (family "splash") or COMSALT's (family "kok-renno-2009"). events/family_kinds.hpp dispatches on it.
  std::variant<std::monostate, EventLaws, ComsaltLaws> families;
  CalibratedRange range;                   ///< its theta in radians
  Interval range_theta_deg;                ///< the same angles as the file gives them, degrees
  /// Standard errors by key path: "ejecta.alpha", and "distributions.ejecta.ln_speed[1]" for a
  /// predictor's coefficient.
  std::vector<std::pair<std::string, double>> uncertainties;
  std::optional<UncertaintyBand> band;  ///< [uncertainty.band]: what Model::uncertainty_bands needs

  const EventLaws* event_laws() const noexcept { return std::get_if<EventLaws>(&families); }
  const ComsaltLaws* comsalt_laws() const noexcept { return std::get_if<ComsaltLaws>(&families); }
  bool has_distributions() const noexcept { return !std::holds_alternative<std::monostate>(families); }
};

/// Reads and checks model text (TOML, schema splash-model/1 or /2); `origin` names it in errors. Throws
/// ModelFileError naming the file, line and key of a bad entry.
ModelContents read_model_toml(std::string_view text, const std::string& origin);

/// The text of a model file holding `contents` (TOML, written by toml++): reading it back gives the same
/// contents. Comments are not kept: what a file must say is in its keys ([source.fit] for a fit's
/// diagnostics).
std::string write_model_toml(const ModelContents& contents);

/// A provenance value as text: strings as they are, numbers as their shortest exact text, arrays as
/// TOML writes them (ModelSource::details).
std::string provenance_text(const ProvenanceValue& value);

}  // namespace splash::detail

#endif
