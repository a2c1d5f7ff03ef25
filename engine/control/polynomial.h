#pragma once
// Small helpers for polynomials in the forward-shift operator q, stored as coefficient vectors with
// the HIGHEST power first (the convention of every polynomial in RstDesign).

#include <Eigen/Core>

#include <complex>

namespace reachstim::control {

// Product a(q) b(q). Any thread; allocates.
Eigen::VectorXd multiply(const Eigen::VectorXd& a, const Eigen::VectorXd& b);

// a(q) q^k: appends k zero coefficients. Any thread; allocates.
Eigen::VectorXd shiftUp(const Eigen::VectorXd& a, int k);

// a(x) by Horner's rule. Any thread; real-time safe.
std::complex<double> evaluate(const Eigen::VectorXd& a, std::complex<double> x);
double evaluate(const Eigen::VectorXd& a, double x);

}  // namespace reachstim::control
