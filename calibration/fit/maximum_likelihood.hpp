// Maximum likelihood behind a small interface: the negative log-likelihood as a function of an Eigen
// vector, GSL's BFGS (gsl_multimin vector_bfgs2, gradients by central differences) to minimise it,
// and the covariance from the inverse of its Hessian (central differences) at the minimum. GSL stays
// in calibration/.
#ifndef FIT_MAXIMUM_LIKELIHOOD_HPP
#define FIT_MAXIMUM_LIKELIHOOD_HPP

#include <Eigen/Dense>

#include <functional>

namespace fit {

/// -ln L at parameters p; may return +infinity where p is impossible.
using NegativeLogLikelihood = std::function<double(const Eigen::VectorXd& p)>;

struct LikelihoodFit {
  Eigen::VectorXd value;
  Eigen::VectorXd standard_error;  ///< sqrt(diag(covariance))
  Eigen::MatrixXd covariance;      ///< inverse Hessian of -ln L
  double log_likelihood = 0.0;     ///< at the maximum
};

/// Minimises `nll` from `start`; `step` gives each parameter's scale (its units for the search and the
/// finite differences: a tenth of its expected uncertainty range is about right). Throws FitError if the minimum is not found or its Hessian is not positive
/// definite (a parameter the data do not constrain).
LikelihoodFit maximise_likelihood(const NegativeLogLikelihood& nll, const Eigen::VectorXd& start,
                                  const Eigen::VectorXd& step);

}  // namespace fit

#endif
