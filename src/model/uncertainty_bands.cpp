// Model::uncertainty_bands: the fitted parameters' covariance ([uncertainty.band]) propagated to the
// means by central differences in the fit's own coordinates, and the packings' spread of a point mean
// (docs/theory.md, "Two bands").
#include <splash/errors.hpp>
#include <splash/model.hpp>

#include "band_coordinates.hpp"
#include "elementary.hpp"
#include "laws/law_kernels.hpp"
#include "model_impl.hpp"

#include <array>
#include <cmath>

namespace splash {
namespace {

using Means = std::array<double, 3>;  // N_ej, e, e_z

Means means_of(const detail::LawSet& laws, double fr, double theta, double co, double omega) {
  const CohesionFactors f = laws.cohesion ? detail::cohesion(*laws.cohesion, co, omega) : CohesionFactors{};
  const EjectaMean ej = detail::evaluate_ejecta(laws.rebound, laws.ejecta, f, fr, theta);
  const double s = detail::sin_impact_angle(theta);
  const double x = laws.cohesion ? detail::bond_covariate(co, omega, laws.cohesion->omega0) : 0.0;
  return {ej.n_ej, detail::restitution_bonded(laws.rebound, s, fr, x), detail::vertical_restitution_bonded(laws.rebound, s, fr, x)};
}

/// The means with the coordinate at `c` moved by `step` in its own scale (the logarithm's, or the
/// value's), then put back.
Means means_moved(detail::LawSet& laws, const detail::BandCoordinate& c, double step, double fr, double theta, double co,
                  double omega) {
  const double value = *c.field;
  *c.field = c.logarithm ? value * std::exp(step) : value + step;
  const Means out = means_of(laws, fr, theta, co, omega);
  *c.field = value;
  return out;
}

}  // namespace

bool Model::has_uncertainty_bands() const noexcept { return impl_->data.band.has_value(); }

UncertaintyBands Model::uncertainty_bands(double fr, double theta, double co, double omega) const {
  const detail::ModelData& data = impl_->data;
  if (!data.band) {
    throw Error("model '" + data.name + "' states no uncertainty bands (its file has no [uncertainty.band]; models "
                "calibrated by splash-calibrate fit of wet beds have them)");
  }
  // The checks and range policy of the means themselves.
  const EjectaMean ej = ejecta(fr, theta, co, omega);
  const ReboundMean rb = bed(co, omega).rebound(fr, theta);
  const detail::UncertaintyBand& band = *data.band;
  const std::size_t n = band.coordinates.size();
  // d(means)/d(coordinate) by central differences, a thousandth of the coordinate's own sd wide: well
  // inside the range over which the laws are linear in it (a hinge's kink is averaged over).
  std::vector<Means> gradient(n, Means{0.0, 0.0, 0.0});
  detail::LawSet laws{data.rebound, data.ejecta, data.cohesion};  // one copy, each coordinate moved and put back
  for (std::size_t i = 0; i < n; ++i) {
    const double sd = std::sqrt(band.covariance[i * n + i]);
    if (!(sd > 0.0)) continue;
    const double h = 1e-3 * sd;
    const detail::BandCoordinate c = detail::band_coordinate(laws, band.coordinates[i]);  // the reader checked it
    const Means up = means_moved(laws, c, h, fr, theta, co, omega);
    const Means down = means_moved(laws, c, -h, fr, theta, co, omega);
    for (int q = 0; q < 3; ++q) gradient[i][q] = (up[q] - down[q]) / (2.0 * h);
  }
  Means parameter_variance{0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      for (int q = 0; q < 3; ++q) parameter_variance[q] += gradient[i][q] * band.covariance[i * n + j] * gradient[j][q];
    }
  }
  const double relative = band.n_ej_spread_relative * ej.n_ej;
  const Means spread_variance{band.n_ej_spread_poisson * ej.n_ej + relative * relative, band.e_spread * band.e_spread,
                              band.e_z_spread * band.e_z_spread};
  const double misfit = band.n_ej_misfit_relative * ej.n_ej;
  const Means misfit_variance{band.n_ej_misfit_poisson * ej.n_ej + misfit * misfit, band.e_misfit * band.e_misfit,
                              band.e_z_misfit * band.e_z_misfit};
  const double k = static_cast<double>(band.packings);
  Means mean_sd{}, bed_sd{};
  for (int q = 0; q < 3; ++q) {
    const double mean_variance = parameter_variance[q] + spread_variance[q] / k + misfit_variance[q];
    mean_sd[q] = std::sqrt(mean_variance);
    bed_sd[q] = std::sqrt(mean_variance + spread_variance[q]);
  }
  UncertaintyBands out;
  out.n_ej = ej.n_ej;
  out.e = rb.e;
  out.e_z = rb.e_z;
  out.n_ej_mean_sd = mean_sd[0];
  out.e_mean_sd = mean_sd[1];
  out.e_z_mean_sd = mean_sd[2];
  out.n_ej_bed_sd = bed_sd[0];
  out.e_bed_sd = bed_sd[1];
  out.e_z_bed_sd = bed_sd[2];
  return out;
}

}  // namespace splash
