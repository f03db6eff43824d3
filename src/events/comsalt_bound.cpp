// COMSALT's bound in the moments (comsalt_bound.hpp). In units of the ejecta's mean speed, with l the
// speed left, a draw fits with probability 1 - exp(-l), and the ejectum launched is the first of at
// most R + 1 draws that fits: its speed has the density w(l) exp(-x) on [0, l], w(l) = sum_(j <= R)
// exp(-j l) (j draws missed first), and with probability exp(-(R + 1) l) none fits and the event stops.
// The state after k ejecta is the sub-density p_k(u) of the speed used u = budget - l (its mass is
// P(K >= k)); from p_0, all mass at u = 0,
//   p_(k+1)(u') = integral over u < u' of p_k(u) w(budget - u) exp(-(u' - u)) du,
// and the (k + 1)-th ejectum adds to E[K], E[sum x], E[sum x^2] the integrals of p_k against
//   m_j(l) = w(l) integral_0^l x^j exp(-x) dx:  m_0 = 1 - exp(-(R + 1) l), m_1, m_2.
// p_k is smooth in u: it is carried at Gauss-Legendre nodes of panels of u, and the integral up to each
// node by the rule's integration matrix (exact for the degree-19 polynomials of a panel).
#include "comsalt_bound.hpp"

#include "rise_cut.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace splash::detail {
namespace {

constexpr int nodes = 20;

/// Gauss-Legendre on [-1, 1] in ascending order, and partial[i][j], the integral from -1 to t[i] of
/// the Lagrange polynomial of node j (by the same rule mapped to [-1, t[i]], exact at degree 19).
struct PanelRule {
  double t[nodes], w[nodes];
  double partial[nodes][nodes];
  PanelRule() {
    const auto& x = GaussRule::abscissa();  // Boost lists the 10 positive abscissae, ascending
    const auto& wx = GaussRule::weights();
    for (int i = 0; i < nodes / 2; ++i) {
      t[nodes / 2 + i] = x[i], w[nodes / 2 + i] = wx[i];
      t[nodes / 2 - 1 - i] = -x[i], w[nodes / 2 - 1 - i] = wx[i];
    }
    for (int i = 0; i < nodes; ++i) {
      const double half = 0.5 * (t[i] + 1.0);
      for (int j = 0; j < nodes; ++j) {
        double sum = 0.0;
        for (int m = 0; m < nodes; ++m) sum += w[m] * lagrange(j, -1.0 + half * (t[m] + 1.0));
        partial[i][j] = half * sum;
      }
    }
  }
  double lagrange(int j, double s) const {
    double value = 1.0;
    for (int k = 0; k < nodes; ++k) {
      if (k != j) value *= (s - t[k]) / (t[j] - t[k]);
    }
    return value;
  }
};

const PanelRule& panel_rule() {
  static const PanelRule rule;
  return rule;
}

// Panels of half a mean speed: w's steepest term exp(-R l), R = 16, varies by e^8 over one. Panels
// eight times shorter move no sum by more than 1.4e-14 (budgets 0.05 to 30, up to 6 ejecta).
constexpr double panel_length = 0.5;

}  // namespace

std::array<BoundedEjecta, 2> bounded_ejecta(double budget, int n, int redraws) {
  const PanelRule& rule = panel_rule();
  const double r1 = redraws + 1.0;
  auto w_of = [r1](double l) { return l > 0.0 ? std::expm1(-r1 * l) / std::expm1(-l) : r1; };
  struct Terms {
    double m0, m1, m2;
  };
  auto terms = [r1](double l, double w) {  // m_0, m_1, m_2 at l, with w = w(l)
    const double q = std::exp(-l);
    return Terms{-std::expm1(-r1 * l), w * (-std::expm1(-l) - l * q), w * (-2.0 * std::expm1(-l) - (2.0 * l + l * l) * q)};
  };

  std::array<BoundedEjecta, 2> out{};
  BoundedEjecta sum;
  auto add_step = [&sum](int k, const Terms& t) {
    sum.count += t.m0;
    sum.count_squared += (2.0 * k - 1.0) * t.m0;  // K^2 = sum over k <= K of 2k - 1
    sum.speed_sum += t.m1;
    sum.speed_square_sum += t.m2;
  };
  auto store = [&](int k) {
    if (k == n) out[0] = sum;
    if (k == n + 1) out[1] = sum;
  };
  store(0);
  if (!(budget > 0.0)) return out;  // nothing fits: the first draw stops the event
  const double w_budget = w_of(budget);
  add_step(1, terms(budget, w_budget));  // from p_0, all at u = 0
  store(1);
  if (n + 1 < 2) return out;

  // The speed used by n + 1 ejecta stays below that of n + 1 unit exponentials (each launched speed is
  // one truncated), which exceeds (n + 1) + 40 + 12 sqrt(n + 1) with odds below 1e-17: the panels end
  // there, or at the budget.
  const double reach = std::fmin(budget, (n + 1.0) + 40.0 + 12.0 * std::sqrt(n + 1.0));
  const int panels = std::max(1, static_cast<int>(std::ceil(reach / panel_length)));
  const double h = reach / panels, half = 0.5 * h;
  const int size = panels * nodes;
  double growth[nodes], decay[nodes];  // exp(+-(u - the panel's start)) at a panel's nodes
  for (int j = 0; j < nodes; ++j) {
    const double local = half * (rule.t[j] + 1.0);
    growth[j] = std::exp(local);
    decay[j] = std::exp(-local);
  }
  // At each node: the step's factor, the functionals' integrands times the node's weight, the density p_k.
  std::vector<double> grow(size), p(size), next(size);
  std::vector<Terms> at(size);
  for (int q = 0; q < panels; ++q) {
    for (int j = 0; j < nodes; ++j) {
      const double u = q * h + half * (rule.t[j] + 1.0), l = budget - u, w = w_of(l);
      const int i = q * nodes + j;
      grow[i] = growth[j] * w;
      const Terms m = terms(l, w);
      const double weight = half * rule.w[j];
      at[i] = {weight * m.m0, weight * m.m1, weight * m.m2};
      p[i] = w_budget * std::exp(-u);  // p_1
    }
  }
  const double panel_decay = std::exp(-h);
  for (int k = 2; k <= n + 1; ++k) {
    Terms t{0.0, 0.0, 0.0};
    for (int i = 0; i < size; ++i) {
      t.m0 += p[i] * at[i].m0;
      t.m1 += p[i] * at[i].m1;
      t.m2 += p[i] * at[i].m2;
    }
    add_step(k, t);
    store(k);
    if (k == n + 1) break;
    double start = 0.0;  // p_(k+1) at the start of the panel
    for (int q = 0; q < panels; ++q) {
      const int first = q * nodes;
      double g[nodes];
      double whole = 0.0;
      for (int j = 0; j < nodes; ++j) {
        g[j] = grow[first + j] * p[first + j];
        whole += rule.w[j] * g[j];
      }
      for (int i = 0; i < nodes; ++i) {
        double partial = 0.0;
        for (int j = 0; j < nodes; ++j) partial += rule.partial[i][j] * g[j];
        next[first + i] = decay[i] * (start + half * partial);
      }
      start = panel_decay * (start + half * whole);
    }
    p.swap(next);
  }
  return out;
}

}  // namespace splash::detail
