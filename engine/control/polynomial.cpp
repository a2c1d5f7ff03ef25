#include "engine/control/polynomial.h"

namespace reachstim::control {

Eigen::VectorXd multiply(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  if (a.size() == 0 || b.size() == 0) {
    return {};
  }
  Eigen::VectorXd c = Eigen::VectorXd::Zero(a.size() + b.size() - 1);
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    c.segment(i, b.size()) += a[i] * b;
  }
  return c;
}

Eigen::VectorXd shiftUp(const Eigen::VectorXd& a, int k) {
  Eigen::VectorXd c = Eigen::VectorXd::Zero(a.size() + k);
  c.head(a.size()) = a;
  return c;
}

std::complex<double> evaluate(const Eigen::VectorXd& a, std::complex<double> x) {
  std::complex<double> y = 0.0;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    y = y * x + a[i];
  }
  return y;
}

double evaluate(const Eigen::VectorXd& a, double x) {
  double y = 0.0;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    y = y * x + a[i];
  }
  return y;
}

}  // namespace reachstim::control
