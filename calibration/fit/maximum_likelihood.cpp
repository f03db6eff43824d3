#include "maximum_likelihood.hpp"

#include "least_squares.hpp"  // FitError

#include <gsl/gsl_multimin.h>

#include <cmath>
#include <string>

namespace fit {
namespace {

double gsl_objective(const gsl_vector* x, void* params) {
  const auto& nll = *static_cast<const NegativeLogLikelihood*>(params);
  Eigen::VectorXd p(x->size);
  for (std::size_t i = 0; i < x->size; ++i) p[i] = gsl_vector_get(x, i);
  const double f = nll(p);
  return std::isfinite(f) ? f : GSL_POSINF;
}

/// Nelder-Mead from p with steps `step`, until the simplex is smaller than 1e-7 of them.
Eigen::VectorXd simplex_minimum(const NegativeLogLikelihood& nll, const Eigen::VectorXd& start, const Eigen::VectorXd& step) {
  const std::size_t n = static_cast<std::size_t>(start.size());
  gsl_multimin_function f{&gsl_objective, n, const_cast<NegativeLogLikelihood*>(&nll)};
  gsl_vector* x = gsl_vector_alloc(n);
  gsl_vector* s = gsl_vector_alloc(n);
  for (std::size_t i = 0; i < n; ++i) {
    gsl_vector_set(x, i, start[i]);
    gsl_vector_set(s, i, step[i]);
  }
  gsl_multimin_fminimizer* m = gsl_multimin_fminimizer_alloc(gsl_multimin_fminimizer_nmsimplex2, n);
  gsl_multimin_fminimizer_set(m, &f, x, s);
  const double scale = step.cwiseAbs().maxCoeff();
  int status = GSL_CONTINUE;
  for (int iteration = 0; iteration < 20000 && status == GSL_CONTINUE; ++iteration) {
    if (gsl_multimin_fminimizer_iterate(m) != GSL_SUCCESS) break;
    status = gsl_multimin_test_size(gsl_multimin_fminimizer_size(m), 1e-7 * scale);
  }
  Eigen::VectorXd out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = gsl_vector_get(m->x, i);
  const bool converged = status == GSL_SUCCESS;
  gsl_multimin_fminimizer_free(m);
  gsl_vector_free(x);
  gsl_vector_free(s);
  if (!converged) throw FitError("maximum likelihood: the simplex did not converge");
  return out;
}

}  // namespace

LikelihoodFit maximise_likelihood(const NegativeLogLikelihood& nll, const Eigen::VectorXd& start,
                                  const Eigen::VectorXd& step) {
  // Two restarts from the found minimum: Nelder-Mead can stall on a ridge.
  Eigen::VectorXd p = start;
  for (int round = 0; round < 3; ++round) p = simplex_minimum(nll, p, step);
  const Eigen::Index n = p.size();
  Eigen::MatrixXd hessian(n, n);
  const Eigen::VectorXd h = (step.cwiseAbs() * 1e-3).cwiseMax(1e-7);
  const double f0 = nll(p);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = i; j < n; ++j) {
      Eigen::VectorXd pp = p, pm = p, mp = p, mm = p;
      pp[i] += h[i]; pp[j] += h[j];
      pm[i] += h[i]; pm[j] -= h[j];
      mp[i] -= h[i]; mp[j] += h[j];
      mm[i] -= h[i]; mm[j] -= h[j];
      hessian(i, j) = hessian(j, i) = (nll(pp) - nll(pm) - nll(mp) + nll(mm)) / (4.0 * h[i] * h[j]);
    }
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(hessian);
  if (llt.info() != Eigen::Success) {
    throw FitError("maximum likelihood: the Hessian at the minimum is not positive definite (a parameter the data do "
                   "not constrain)");
  }
  LikelihoodFit out;
  out.value = p;
  out.covariance = llt.solve(Eigen::MatrixXd::Identity(n, n));
  out.standard_error = out.covariance.diagonal().cwiseSqrt();
  out.log_likelihood = -f0;
  return out;
}

}  // namespace fit
