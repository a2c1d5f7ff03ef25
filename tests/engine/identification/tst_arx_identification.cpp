// ARX model of paper eq. (7) identified from a 20 % -> 80 % step response by instrumental variables.
// The recordings are simulated here with an independent difference-equation loop.
#include "engine/identification/arx_identification.h"

#include <QtTest>

#include <cmath>
#include <complex>
#include <limits>
#include <random>
#include <vector>

using namespace reachstim::identification;

namespace {

struct Plant {
  double b0, a1, a2;
  int delay;
};

// Poles 0.9 +- 0.05 i: A = z^2 - 1.8 z + 0.8125; static gain 0.004 / 0.0125 = 0.32 rad/uC.
constexpr Plant kShoulder{0.004, -1.8, 0.8125, 6};
constexpr double kRestAngle = 0.3;  // rad, arm settled at the 20 % charge
// Thresholds v_low = 8 uC, v_high = 12 uC: the step goes from 8.8 uC to 11.2 uC (section 2.5.2).
constexpr double kLow = 8.0 + 0.2 * (12.0 - 8.0);
constexpr double kHigh = 8.0 + 0.8 * (12.0 - 8.0);

struct Recording {
  std::vector<double> u, y;
};

// 2 s at the 20 % charge, then 8 s at 80 %; output noise e filtered by 1/(1 - colour q^-1).
Recording stepResponse(const Plant& p, double sigma, double colour, unsigned seed, int pre = 50,
                       int post = 200) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> white(0.0, sigma);
  Recording r;
  std::vector<double> x;
  double noise = white(rng) / std::sqrt(1.0 - colour * colour);  // start in the noise's steady state
  for (int k = 0; k < pre + post; ++k) {
    r.u.push_back(k < pre ? kLow : kHigh);
    const double x1 = k >= 1 ? x[k - 1] : 0.0;
    const double x2 = k >= 2 ? x[k - 2] : 0.0;
    const double du = k >= p.delay ? r.u[k - p.delay] - kLow : 0.0;
    x.push_back(-p.a1 * x1 - p.a2 * x2 + p.b0 * du);
    noise = colour * noise + white(rng);
    r.y.push_back(kRestAngle + x.back() + (sigma > 0.0 ? noise : 0.0));
  }
  return r;
}

std::complex<double> upperPole(const ArxModel& m) {
  const std::complex<double> disc = std::sqrt(std::complex<double>(m.a1 * m.a1 - 4.0 * m.a2));
  const std::complex<double> z = (-m.a1 + disc) / 2.0;
  return z.imag() >= 0.0 ? z : std::conj(z);
}

}  // namespace

class TstArxIdentification : public QObject {
  Q_OBJECT

 private slots:
  void recoversNoiseFreeModelExactly() {
    const Recording r = stepResponse(kShoulder, 0.0, 0.0, 1);
    auto fit = identifyArxIv(r.u, r.y);
    QVERIFY2(fit.ok(), fit.error().c_str());
    QVERIFY(std::abs(fit->model.b0 - kShoulder.b0) < 1e-9);
    QVERIFY(std::abs(fit->model.a1 - kShoulder.a1) < 1e-9);
    QVERIFY(std::abs(fit->model.a2 - kShoulder.a2) < 1e-9);
    QCOMPARE(fit->model.delay, 6);
    QVERIFY(fit->fit_percent > 99.999);
    QVERIFY(std::abs(fit->output_offset_rad - kRestAngle) < 1e-9);
    QCOMPARE(fit->input_offset_uC, kLow);
  }

  // Coloured output noise (0.5 deg std) makes the equation error coloured: LS is biased, IV is not.
  void ivRemovesTheLeastSquaresBiasUnderColouredNoise() {
    const std::complex<double> truePole(0.9, 0.05);
    double ivErrorSum = 0.0, ivAbsErrorSum = 0.0;
    const int seeds = 10;
    for (int seed = 1; seed <= seeds; ++seed) {
      const Recording r = stepResponse(kShoulder, 0.004, 0.9, static_cast<unsigned>(seed));
      auto ls = identifyArxLeastSquares(r.u, r.y);
      auto iv = identifyArxIv(r.u, r.y);
      QVERIFY2(ls.ok(), ls.error().c_str());
      QVERIFY2(iv.ok(), iv.error().c_str());
      const double lsError = ls->model.b0 / kShoulder.b0 - 1.0;
      const double ivError = iv->model.b0 / kShoulder.b0 - 1.0;
      // LS overestimates b0 by more than half and moves the poles by > 0.05 on every seed.
      QVERIFY2(lsError > 0.5, qPrintable(QString("seed %1: LS b0 error %2").arg(seed).arg(lsError)));
      QVERIFY(std::abs(upperPole(ls->model) - truePole) > 0.05);
      QVERIFY2(std::abs(ivError) < 0.25,
               qPrintable(QString("seed %1: IV b0 error %2").arg(seed).arg(ivError)));
      QVERIFY(std::abs(upperPole(iv->model) - truePole) < 0.03);
      const double gain = iv->model.b0 / (1.0 + iv->model.a1 + iv->model.a2);
      QVERIFY(std::abs(gain / 0.32 - 1.0) < 0.03);
      QVERIFY(std::abs(iv->output_offset_rad - kRestAngle) < 0.03);
      QVERIFY(iv->fit_percent > ls->fit_percent);
      ivErrorSum += ivError;
      ivAbsErrorSum += std::abs(ivError);
    }
    QVERIFY(std::abs(ivErrorSum / seeds) < 0.05);  // no systematic bias
    QVERIFY(ivAbsErrorSum / seeds < 0.1);
  }

  // fit_percent is the simulation fit of the model started at rest at the first charge.
  void fitPercentIsTheSimulationFit() {
    const Recording r = stepResponse(kShoulder, 0.004, 0.9, 42);
    auto fit = identifyArxIv(r.u, r.y);
    QVERIFY2(fit.ok(), fit.error().c_str());
    const ArxModel& m = fit->model;
    std::vector<double> dev(r.y.size(), 0.0);
    double err = 0.0, spread = 0.0, mean = 0.0;
    for (double y : r.y) {
      mean += y / static_cast<double>(r.y.size());
    }
    for (size_t k = 0; k < r.y.size(); ++k) {
      const double y1 = k >= 1 ? dev[k - 1] : 0.0;
      const double y2 = k >= 2 ? dev[k - 2] : 0.0;
      const double du = k >= 6 ? r.u[k - 6] - fit->input_offset_uC : 0.0;
      dev[k] = -m.a1 * y1 - m.a2 * y2 + m.b0 * du;
      const double ySim = fit->output_offset_rad + dev[k];
      err += (r.y[k] - ySim) * (r.y[k] - ySim);
      spread += (r.y[k] - mean) * (r.y[k] - mean);
    }
    QVERIFY(std::abs(fit->fit_percent - 100.0 * (1.0 - std::sqrt(err / spread))) < 1e-9);
    QVERIFY(fit->fit_percent > 90.0);
    QVERIFY(fit->fit_percent < 100.0);
  }

  void simulateArxStartsAtRest() {
    const ArxModel m{0.5, -0.5, 0.0, 2};  // y(k) = 0.5 y(k-1) + 0.5 u(k-2)
    const auto y = simulateArx(m, {1.0, 1.0, 1.0, 1.0, 1.0}, 2.0);
    QCOMPARE(y.size(), size_t(5));
    QCOMPARE(y[0], 2.0);
    QCOMPARE(y[1], 2.0);
    QCOMPARE(y[2], 2.5);
    QCOMPARE(y[3], 2.75);
    QCOMPARE(y[4], 2.875);
    QVERIFY(isStable(kShoulderModel()));
    QVERIFY(!isStable(ArxModel{1.0, -2.05, 1.05, 6}));
  }

  void delayIsSelectable() {
    const Plant fast{0.004, -1.8, 0.8125, 3};
    const Recording r = stepResponse(fast, 0.001, 0.9, 7);
    auto right = identifyArxIv(r.u, r.y, 3);
    QVERIFY2(right.ok(), right.error().c_str());
    QCOMPARE(right->model.delay, 3);
    QVERIFY(std::abs(right->model.b0 / fast.b0 - 1.0) < 0.1);
    QVERIFY(std::abs(right->model.a1 - fast.a1) < 0.01);
    auto wrong = identifyArxIv(r.u, r.y, 6);  // the paper's default cannot explain an earlier response
    QVERIFY2(wrong.ok(), wrong.error().c_str());
    QVERIFY(wrong->fit_percent < right->fit_percent - 1.0);
  }

  void refusesDataThatCannotIdentifyTheModel() {
    const Recording good = stepResponse(kShoulder, 0.002, 0.9, 3);
    const auto refused = [](const reachstim::Result<ArxFit>& r, const char* word) {
      return !r.ok() && r.error().find(word) != std::string::npos &&
             r.error().find('\n') == std::string::npos;
    };
    // constant charge: no excitation
    const std::vector<double> flat(good.u.size(), kLow);
    QVERIFY(refused(identifyArxIv(flat, good.y), "excitation"));
    // a step in the last `delay` samples never reaches the output either
    std::vector<double> late(good.u.size(), kLow);
    late.back() = kHigh;
    QVERIFY(refused(identifyArxIv(late, good.y), "excitation"));
    // too short: one sample fewer than 3 (6 + 2) + 20
    QCOMPARE(minimumSamples(6), 44);
    const std::vector<double> u43(good.u.begin() + 30, good.u.begin() + 73);
    const std::vector<double> y43(good.y.begin() + 30, good.y.begin() + 73);
    QVERIFY(refused(identifyArxIv(u43, y43), "too short"));
    // NaN and inf
    auto nanY = good.y;
    nanY[100] = std::numeric_limits<double>::quiet_NaN();
    QVERIFY(refused(identifyArxIv(good.u, nanY), "finite"));
    auto infU = good.u;
    infU[10] = std::numeric_limits<double>::infinity();
    QVERIFY(refused(identifyArxIv(infU, good.y), "finite"));
    QVERIFY(refused(identifyArxLeastSquares(infU, good.y), "finite"));
    // mismatched lengths
    const std::vector<double> shorter(good.y.begin(), good.y.end() - 1);
    QVERIFY(refused(identifyArxIv(good.u, shorter), "samples"));
    // the muscle did not respond
    const std::vector<double> still(good.y.size(), 0.2);
    QVERIFY(refused(identifyArxIv(good.u, still), "never changes"));
    // delays outside 1..50
    QVERIFY(refused(identifyArxIv(good.u, good.y, 0), "delay"));
    QVERIFY(refused(identifyArxIv(good.u, good.y, 51), "delay"));
    // a plant that drifts away (poles at 1 and 1.01); one that explodes (1.05) is refused as well
    const Recording drifting = stepResponse(Plant{0.004, -2.01, 1.01, 6}, 0.0, 0.0, 1);
    QVERIFY(refused(identifyArxIv(drifting.u, drifting.y), "unstable"));
    const Recording exploding = stepResponse(Plant{0.004, -2.05, 1.05, 6}, 0.0, 0.0, 1);
    QVERIFY(!identifyArxIv(exploding.u, exploding.y).ok());
  }

 private:
  static ArxModel kShoulderModel() { return {kShoulder.b0, kShoulder.a1, kShoulder.a2, kShoulder.delay}; }
};

QTEST_GUILESS_MAIN(TstArxIdentification)
#include "tst_arx_identification.moc"
