#include "impact_fits.hpp"

#include "common/random.hpp"

#include <splash/laws.hpp>
#include <splash/units.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <tuple>

namespace fit {
double sin_deg(double deg) { return std::sin(deg * std::numbers::pi / 180.0); }

Impacts all_of(const std::vector<results::ImpactRecord>& records) {
  Impacts out;
  for (const auto& r : records) out.push_back(&r);
  return out;
}

Impacts rebounds_of(const Impacts& impacts) {
  Impacts out;
  for (const auto* r : impacts) {
    if (r->outcome.rebound) out.push_back(r);
  }
  return out;
}

// Eqs. 8 and 9 as the runtime evaluates them (splash::restitution_mean and vertical_restitution_mean).
Result fit_restitution(const Impacts& rebounds) {
  return least_squares({{"A", 0.8}, {"B", 0.6}}, rebounds.size(), [&](const Eigen::VectorXd& p, Eigen::VectorXd& res) {
    const splash::ReboundLaw law{p[0], p[1], 0.0, 0.0};
    for (std::size_t i = 0; i < rebounds.size(); ++i) {
      res[static_cast<Eigen::Index>(i)] =
          rebounds[i]->outcome.e - splash::restitution_mean(law, splash::radians(rebounds[i]->theta_deg));
    }
  });
}

Result fit_vertical_restitution(const Impacts& rebounds) {
  return least_squares({{"A_z", 0.3}, {"B_z", 0.15}}, rebounds.size(), [&](const Eigen::VectorXd& p, Eigen::VectorXd& res) {
    const splash::ReboundLaw law{0.0, 0.0, p[0], p[1]};
    for (std::size_t i = 0; i < rebounds.size(); ++i) {
      res[static_cast<Eigen::Index>(i)] =
          rebounds[i]->outcome.e_z - splash::vertical_restitution_mean(law, splash::radians(rebounds[i]->theta_deg));
    }
  });
}

double bond_covariate_of(const results::ImpactRecord& r, double omega0) {
  splash::CohesionLaw reference;
  reference.omega0 = omega0;
  return splash::bond_covariate(reference, r.co, r.omega);
}

namespace {
/// The rebound law of a fit of e (A, B, then bond_energy and e_floor where fitted), e_z's terms given.
splash::ReboundLaw law_of_e(const Result& e, double a_z, double b_z) {
  const auto at = [&](Eigen::Index i) { return e.value.size() > i ? e.value[i] : 0.0; };
  return {at(0), at(1), a_z, b_z, at(2), at(3)};
}
}  // namespace

splash::ReboundLaw WetRebound::law() const { return law_of_e(e, e_z.value[0], e_z.value[1]); }

WetRebound fit_wet_rebound(const Impacts& rebounds, double omega0) {
  std::vector<double> x(rebounds.size());
  for (std::size_t i = 0; i < rebounds.size(); ++i) x[i] = bond_covariate_of(*rebounds[i], omega0);
  WetRebound out;
  out.e = fit_restitution(rebounds);
  // The law with p = (A, B, c[, floor]), c and the floor clamped to their ranges inside (a fit that
  // ends outside is refused below).
  const auto fit_with = [&](std::vector<Parameter> start) {
    return least_squares(start, rebounds.size(), [&](const Eigen::VectorXd& p, Eigen::VectorXd& res) {
      const splash::ReboundLaw law{p[0], p[1], 0.0, 0.0, std::max(0.0, p[2]), p.size() > 3 ? std::clamp(p[3], 0.0, 1.0) : 0.0};
      for (std::size_t i = 0; i < rebounds.size(); ++i) {
        const auto* r = rebounds[i];
        res[static_cast<Eigen::Index>(i)] = r->outcome.e - splash::restitution_on_bed(law, splash::radians(r->theta_deg), r->fr, x[i]);
      }
    });
  };
  try {
    const Result bonded = fit_with({{"A", out.e.value[0]}, {"B", out.e.value[1]}, {"bond_energy", 0.1}});
    if (bonded.value[2] > 0.0) {
      out.e = bonded;
      // The floor only where it binds: enough rebounds whose bed the bonds' loss takes below it, else
      // nothing in the rebounds determines it.
      const Result floored = fit_with({{"A", bonded.value[0]}, {"B", bonded.value[1]}, {"bond_energy", bonded.value[2]}, {"e_floor", 0.3}});
      const splash::ReboundLaw no_floor{floored.value[0], floored.value[1], 0.0, 0.0, floored.value[2]};
      std::size_t below = 0;
      for (std::size_t i = 0; i < rebounds.size(); ++i) {
        const auto* r = rebounds[i];
        below += splash::restitution_on_bed(no_floor, splash::radians(r->theta_deg), r->fr, x[i]) < floored.value[3];
      }
      if (floored.value[2] > 0.0 && floored.value[3] > 0.0 && floored.value[3] < 1.0 && below >= min_rebounds_at_floor) {
        out.e = floored;
      }
    }
  } catch (const FitError&) {
  }
  const splash::ReboundLaw e_law = law_of_e(out.e, 0.0, 0.0);
  out.e_z = least_squares({{"A_z", 0.3}, {"B_z", 0.15}}, rebounds.size(), [&](const Eigen::VectorXd& p, Eigen::VectorXd& res) {
    splash::ReboundLaw law = e_law;
    law.A_z = p[0];
    law.B_z = p[1];
    for (std::size_t i = 0; i < rebounds.size(); ++i) {
      const auto* r = rebounds[i];
      res[static_cast<Eigen::Index>(i)] =
          r->outcome.e_z - splash::vertical_restitution_on_bed(law, splash::radians(r->theta_deg), r->fr, x[i]);
    }
  });
  return out;
}

Hinge fit_hinge(const Impacts& impacts) {
  Hinge h;
  for (const auto* r : impacts) {
    if (std::find(h.angles.begin(), h.angles.end(), r->theta_deg) == h.angles.end()) h.angles.push_back(r->theta_deg);
  }
  std::sort(h.angles.begin(), h.angles.end());
  std::vector<Eigen::Index> slope_of(impacts.size());
  for (std::size_t i = 0; i < impacts.size(); ++i) {
    slope_of[i] = 1 + (std::find(h.angles.begin(), h.angles.end(), impacts[i]->theta_deg) - h.angles.begin());
  }
  // The hinge's sum of squares has several local minima in Fr_c (one between each pair of Froude
  // numbers): profile it first, the slopes in closed form at each threshold on a fine grid, then refine
  // all parameters from the best threshold.
  double fr_hi = -HUGE_VAL;
  bool any_ejecta = false;
  for (const auto* r : impacts) {
    fr_hi = std::max(fr_hi, r->fr);
    any_ejecta = any_ejecta || !r->outcome.ejecta.empty();
  }
  if (!any_ejecta) throw FitError("no impact ejected a grain: the threshold is above every Fr");
  const std::size_t k = h.angles.size();
  auto profile = [&](double fr_c, std::vector<double>* slopes) {
    std::vector<double> nh(k, 0.0), hh(k, 0.0);
    for (std::size_t i = 0; i < impacts.size(); ++i) {
      const double excess = std::max(0.0, impacts[i]->fr - fr_c);
      const auto j = static_cast<std::size_t>(slope_of[i] - 1);
      nh[j] += static_cast<double>(impacts[i]->outcome.ejecta.size()) * excess;
      hh[j] += excess * excess;
    }
    std::vector<double> n0(k);
    for (std::size_t j = 0; j < k; ++j) n0[j] = hh[j] > 0.0 ? nh[j] / hh[j] : 0.0;
    double chi2 = 0.0;
    for (std::size_t i = 0; i < impacts.size(); ++i) {
      const double excess = std::max(0.0, impacts[i]->fr - fr_c);
      const double r = static_cast<double>(impacts[i]->outcome.ejecta.size()) - n0[static_cast<std::size_t>(slope_of[i] - 1)] * excess;
      chi2 += r * r;
    }
    if (slopes) *slopes = n0;
    return chi2;
  };
  double best_fr_c = 0.0, best_chi2 = HUGE_VAL;
  constexpr int steps = 1000;
  for (int i = 0; i < steps; ++i) {  // from 0 to just below the largest Fr (which must stay above it)
    const double fr_c = fr_hi * i / steps;
    const double chi2 = profile(fr_c, nullptr);
    if (chi2 < best_chi2) {
      best_chi2 = chi2;
      best_fr_c = fr_c;
    }
  }
  std::vector<double> start;
  profile(best_fr_c, &start);
  std::vector<Parameter> params{{"Fr_c", best_fr_c}};
  for (std::size_t j = 0; j < k; ++j) params.push_back({"N0_" + std::to_string(h.angles[j]), start[j]});
  h.result = least_squares(params, impacts.size(), [&](const Eigen::VectorXd& p, Eigen::VectorXd& res) {
    for (std::size_t i = 0; i < impacts.size(); ++i) {
      const double excess = std::max(0.0, impacts[i]->fr - p[0]);
      res[static_cast<Eigen::Index>(i)] = static_cast<double>(impacts[i]->outcome.ejecta.size()) - p[slope_of[i]] * excess;
    }
  });
  return h;
}

std::vector<double> bootstrap_spread(const Impacts& impacts, int refits, std::uint64_t seed,
                                     const std::function<std::vector<double>(const Impacts&)>& statistic, int* kept) {
  std::map<std::tuple<double, double, double, double>, Impacts> groups;
  for (const auto* r : impacts) groups[{r->co, r->omega, r->theta_deg, r->fr}].push_back(r);
  common::Random rng(seed);
  std::vector<std::vector<double>> rows;
  for (int b = 0; b < refits; ++b) {
    Impacts sample;
    sample.reserve(impacts.size());
    for (const auto& [key, members] : groups) {
      for (std::size_t i = 0; i < members.size(); ++i) {
        sample.push_back(members[static_cast<std::size_t>(rng.uniform() * static_cast<double>(members.size()))]);
      }
    }
    try {
      rows.push_back(statistic(sample));
    } catch (const FitError&) {
      // e.g. a resample without enough rebounds at some angle: skipped, and counted out of `kept`
    }
  }
  if (kept) *kept = rows.size() >= 2 ? static_cast<int>(rows.size()) : 0;
  std::vector<double> sd(rows.empty() ? 0 : rows.front().size(), 0.0);
  if (rows.size() < 2) return sd;
  for (std::size_t j = 0; j < sd.size(); ++j) {
    double mean = 0.0;
    for (const auto& r : rows) mean += r[j];
    mean /= static_cast<double>(rows.size());
    double ss = 0.0;
    for (const auto& r : rows) ss += (r[j] - mean) * (r[j] - mean);
    sd[j] = std::sqrt(ss / static_cast<double>(rows.size() - 1));
  }
  return sd;
}

}  // namespace fit
