// Pole placement of paper eqs. (8)-(12). Every check recomputes what it needs from the returned
// polynomials with its own code: the closed loop (1 - q) R_bar A + S B, its roots, the continuous
// rise time (by RK4) and closed-loop step responses.
#include "engine/control/pole_placement.h"

#include <Eigen/Eigenvalues>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <vector>

using namespace reachstim::control;
using Eigen::VectorXd;
using reachstim::identification::ArxModel;
using cplx = std::complex<double>;

namespace {

const ArxModel kShoulder{0.004, -1.8, 0.8125, 6};  // poles 0.9 +- 0.05i
constexpr double kH = 0.04;

VectorXd poly(std::initializer_list<double> c) {
  VectorXd v(static_cast<Eigen::Index>(c.size()));
  Eigen::Index i = 0;
  for (double x : c) {
    v[i++] = x;
  }
  return v;
}

VectorXd conv(const VectorXd& a, const VectorXd& b) {
  VectorXd c = VectorXd::Zero(a.size() + b.size() - 1);
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    for (Eigen::Index j = 0; j < b.size(); ++j) {
      c[i + j] += a[i] * b[j];
    }
  }
  return c;
}

// a + b, aligned at the lowest power
VectorXd add(const VectorXd& a, const VectorXd& b) {
  VectorXd c = VectorXd::Zero(std::max(a.size(), b.size()));
  c.tail(a.size()) += a;
  c.tail(b.size()) += b;
  return c;
}

double at(const VectorXd& p, double x) {
  double y = 0.0;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    y = y * x + p[i];
  }
  return y;
}

// The plant of eq. (7) with n = max(d, 2): A = (q^2 + a1 q + a2) q^(n-2), B = b0 q^(n-d).
void plant(const ArxModel& m, VectorXd& a, VectorXd& b) {
  const int n = std::max(m.delay, 2);
  a = VectorXd::Zero(n + 1);
  a.head(3) << 1.0, m.a1, m.a2;
  b = VectorXd::Zero(n - m.delay + 1);
  b[0] = m.b0;
}

VectorXd closedLoop(const RstDesign& d, const ArxModel& m) {
  VectorXd a, b;
  plant(m, a, b);
  return add(conv(conv(poly({-1.0, 1.0}), d.R_bar), a), conv(d.S, b));
}

// Roots of a monic polynomial (companion matrix), sorted by falling real part.
std::vector<cplx> roots(const VectorXd& p) {
  const Eigen::Index n = p.size() - 1;
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(n, n);
  c.row(0) = -p.tail(n).transpose() / p[0];
  c.bottomLeftCorner(n - 1, n - 1).setIdentity();
  const Eigen::VectorXcd ev = Eigen::EigenSolver<Eigen::MatrixXd>(c).eigenvalues();
  std::vector<cplx> r(ev.data(), ev.data() + n);
  std::sort(r.begin(), r.end(),
            [](cplx x, cplx y) { return x.real() != y.real() ? x.real() > y.real() : x.imag() > y.imag(); });
  return r;
}

// 10 % -> 90 % rise time of w0^2 / (s^2 + 2 D w0 s + w0^2) by RK4 integration.
double riseTimeRk4(double w0, double damping) {
  const double dt = 1e-5 / w0;
  double x = 0.0, v = 0.0, t = 0.0, t10 = -1.0;
  const auto acc = [&](double xx, double vv) { return w0 * w0 * (1.0 - xx) - 2.0 * damping * w0 * vv; };
  while (true) {
    const double k1x = v, k1v = acc(x, v);
    const double k2x = v + 0.5 * dt * k1v, k2v = acc(x + 0.5 * dt * k1x, v + 0.5 * dt * k1v);
    const double k3x = v + 0.5 * dt * k2v, k3v = acc(x + 0.5 * dt * k2x, v + 0.5 * dt * k2v);
    const double k4x = v + dt * k3v, k4v = acc(x + dt * k3x, v + dt * k3v);
    const double xn = x + dt / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += dt / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    for (double level : {0.1, 0.9}) {
      if (x < level && xn >= level) {
        const double tc = t + dt * (level - x) / (xn - x);
        if (level == 0.1) {
          t10 = tc;
        } else {
          return tc - t10;
        }
      }
    }
    x = xn;
    t += dt;
  }
}

// Continuous (w0, D) behind a discrete pole z = exp(s h).
void continuousOf(cplx z, double& w0, double& damping) {
  const cplx s = std::log(z) / kH;
  w0 = std::abs(s);
  damping = -s.real() / w0;
}

}  // namespace

class TstPolePlacement : public QObject {
  Q_OBJECT

 private slots:
  void defaultsAreThePapers() {
    const PolePlacementSpec spec;
    QCOMPARE(spec.tr1, 0.6);
    QCOMPARE(spec.tr2, 0.5);
    QCOMPARE(spec.d1, 0.999);
    QCOMPARE(spec.d2, 0.999);
    QCOMPARE(spec.sample_period, 0.04);
  }

  void riseTimeIsThe10To90PercentTime() {
    for (double damping : {0.3, 0.7, 0.999, 1.0, 2.0}) {
      QVERIFY2(std::abs(normalisedRiseTime(damping) - riseTimeRk4(1.0, damping)) < 1e-6,
               qPrintable(QString("D = %1").arg(damping)));
    }
    QVERIFY(std::abs(normalisedRiseTime(1.0) - 3.3579) < 1e-4);  // critically damped: 3.358 / w0
    QVERIFY(std::isnan(normalisedRiseTime(0.0)));
  }

  void degreesFollowThePaper() {
    auto d = designPolePlacement(kShoulder);
    QVERIFY2(d.ok(), d.error().c_str());
    QCOMPARE(d->R_bar.size(), 6);  // deg 5
    QCOMPARE(d->S.size(), 7);      // deg 6
    QCOMPARE(d->T.size(), 7);
    QCOMPARE(d->R.size(), 7);
    QCOMPARE(d->A_aw.size(), 7);
    QCOMPARE(d->A_cl.size(), 13);  // deg 12
    QCOMPARE(d->closed_loop_poles.size(), size_t(12));
    // R = (1 - q) R_bar: monic, with the integrator R(1) = 0
    QVERIFY(std::abs(d->R[0] - 1.0) < 1e-12);
    QVERIFY(std::abs(at(d->R, 1.0)) < 1e-12);
    QVERIFY((conv(poly({-1.0, 1.0}), d->R_bar) - d->R).norm() < 1e-12);
  }

  // (1 - q) R_bar A + S B has 8 roots at 0 and the four requested ones: each pair is a continuous
  // second-order system with the requested damping and 10-90 % rise time.
  void closedLoopHasExactlyTheRequestedPoles() {
    const PolePlacementSpec spec;
    auto d = designPolePlacement(kShoulder, spec);
    QVERIFY2(d.ok(), d.error().c_str());
    const VectorXd acl = closedLoop(*d, kShoulder);
    QCOMPARE(acl.size(), 13);
    QVERIFY(std::abs(acl[0] - 1.0) < 1e-9);
    QVERIFY(acl.tail(8).cwiseAbs().maxCoeff() < 1e-9);  // q^8 divides A_cl
    QVERIFY((acl - d->A_cl).norm() < 1e-9);
    const auto r = roots(acl.head(5));
    const double tr[2] = {spec.tr1, spec.tr2};  // the slower pair (larger real part) is A_cl1
    for (int pair = 0; pair < 2; ++pair) {
      QVERIFY(std::abs(r[2 * pair] - std::conj(r[2 * pair + 1])) < 1e-9);
      for (int i = 0; i < 2; ++i) {
        double w0 = 0.0, damping = 0.0;
        continuousOf(r[2 * pair + i], w0, damping);
        QVERIFY2(std::abs(damping - 0.999) < 1e-7, qPrintable(QString("D = %1").arg(damping)));
        QVERIFY2(std::abs(riseTimeRk4(w0, damping) - tr[pair]) < 1e-6,
                 qPrintable(QString("tr = %1").arg(riseTimeRk4(w0, damping))));
      }
    }
    // the reported poles are the same
    auto reported = d->closed_loop_poles;
    std::sort(reported.begin(), reported.end(), [](cplx x, cplx y) {
      return x.real() != y.real() ? x.real() > y.real() : x.imag() > y.imag();
    });
    for (int i = 0; i < 4; ++i) {
      QVERIFY(std::abs(reported[i] - r[i]) < 1e-9);
    }
    for (int i = 4; i < 12; ++i) {
      QCOMPARE(std::abs(reported[i]), 0.0);
    }
  }

  void unityDcGain() {
    auto d = designPolePlacement(kShoulder);
    QVERIFY2(d.ok(), d.error().c_str());
    const double gain = at(d->T, 1.0) * kShoulder.b0 / at(closedLoop(*d, kShoulder), 1.0);
    QVERIFY(std::abs(gain - 1.0) < 1e-9);
  }

  // Eq. (12): the closed loop T B / A_cl behaves like A_cl1(1) B / (q^4 A_cl1 B(1)).
  void referenceResponseIsEquation12() {
    auto d = designPolePlacement(kShoulder);
    QVERIFY2(d.ok(), d.error().c_str());
    const auto r = roots(closedLoop(*d, kShoulder).head(5));
    const double c1 = -(r[0] + r[1]).real(), c2 = (r[0] * r[1]).real();  // A_cl1 from the slow pair
    const double g = 1.0 + c1 + c2;
    const int n = 300;
    std::vector<double> y(n, 0.0), u(n, 0.0), ref(n, 1.0), expected(n, 0.0);
    const VectorXd& R = d->R;
    const VectorXd& S = d->S;
    const VectorXd& T = d->T;
    double maxDiff = 0.0;
    for (int k = 0; k < n; ++k) {
      const auto past = [k](const std::vector<double>& s, int i) { return k - i >= 0 ? s[k - i] : 0.0; };
      y[k] = -kShoulder.a1 * past(y, 1) - kShoulder.a2 * past(y, 2) + kShoulder.b0 * past(u, 6);
      double acc = 0.0;  // R u = T r - S y, all of degree 6
      for (int i = 0; i <= 6; ++i) {
        acc += T[i] * past(ref, i) - S[i] * past(y, i) - (i > 0 ? R[i] * past(u, i) : 0.0);
      }
      u[k] = acc / R[0];
      expected[k] = -c1 * past(expected, 1) - c2 * past(expected, 2) + g * past(ref, 6);
      maxDiff = std::max(maxDiff, std::abs(y[k] - expected[k]));
    }
    QVERIFY2(maxDiff < 1e-9, qPrintable(QString("max difference %1").arg(maxDiff)));
    QVERIFY(std::abs(y.back() - 1.0) < 1e-9);
    QCOMPARE(y[5], 0.0);  // six samples of delay
    QVERIFY(y[7] > 0.0);
  }

  // Other delays: A = (q^2 + a1 q + a2) q^(d-2), degrees follow; the poles do not depend on the plant.
  void otherDelays() {
    auto paper = designPolePlacement(kShoulder);
    QVERIFY2(paper.ok(), paper.error().c_str());
    const auto wanted = roots(paper->A_cl.head(5));
    for (int delay : {1, 2, 3, 9}) {
      const ArxModel m{0.004, -1.8, 0.8125, delay};
      auto d = designPolePlacement(m);
      QVERIFY2(d.ok(), d.error().c_str());
      const int n = std::max(delay, 2);
      QCOMPARE(d->R_bar.size(), n);
      QCOMPARE(d->S.size(), n + 1);
      const VectorXd acl = closedLoop(*d, m);
      QCOMPARE(acl.size(), 2 * n + 1);
      if (2 * n - 4 > 0) {
        QVERIFY(acl.tail(2 * n - 4).cwiseAbs().maxCoeff() < 1e-8);
      }
      const auto got = roots(acl.head(5));
      for (int i = 0; i < 4; ++i) {
        QVERIFY2(std::abs(got[i] - wanted[i]) < 1e-8, qPrintable(QString("delay %1").arg(delay)));
      }
      VectorXd a, b;
      plant(m, a, b);
      QVERIFY(std::abs(at(d->T, 1.0) * at(b, 1.0) / at(acl, 1.0) - 1.0) < 1e-9);
    }
  }

  void refusesBadInput() {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    QVERIFY(!designPolePlacement(ArxModel{0.0, -1.8, 0.8125, 6}).ok());
    QVERIFY(designPolePlacement(ArxModel{0.0, -1.8, 0.8125, 6}).error().find("b0") != std::string::npos);
    QVERIFY(!designPolePlacement(ArxModel{nan, -1.8, 0.8125, 6}).ok());
    QVERIFY(!designPolePlacement(ArxModel{0.004, nan, 0.8125, 6}).ok());
    QVERIFY(!designPolePlacement(ArxModel{0.004, -1.8, 0.8125, 0}).ok());
    PolePlacementSpec spec;
    spec.tr1 = 0.0;
    QVERIFY(!designPolePlacement(kShoulder, spec).ok());
    spec = {};
    spec.tr2 = -0.5;
    QVERIFY(!designPolePlacement(kShoulder, spec).ok());
    spec = {};
    spec.d1 = 0.0;
    QVERIFY(!designPolePlacement(kShoulder, spec).ok());
    spec = {};
    spec.d2 = -1.0;
    QVERIFY(!designPolePlacement(kShoulder, spec).ok());
    spec = {};
    spec.sample_period = 0.0;
    QVERIFY(!designPolePlacement(kShoulder, spec).ok());
    spec = {};
    spec.tr1 = nan;
    QVERIFY(!designPolePlacement(kShoulder, spec).ok());
    // d = 1 with a2 = 0: (1 - q) A = (1 - q)(q + a1) q shares the root 0 with B = b0 q
    QVERIFY(!designPolePlacement(ArxModel{0.004, -0.9, 0.0, 1}).ok());
  }
};

QTEST_GUILESS_MAIN(TstPolePlacement)
#include "tst_pole_placement.moc"
