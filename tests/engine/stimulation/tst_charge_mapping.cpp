// Paper section 2.3: a charge is split equally (normalised) between pulse width and current.
#include "engine/stimulation/charge_mapping.h"

#include <QtTest>

#include <cmath>
#include <limits>

using namespace reachstim::stimulation;

class TstChargeMapping : public QObject {
  Q_OBJECT

 private slots:
  void maximumIs127mATimes500us() {
    QCOMPARE(maxCharge_uC(), 63.5);  // 127 mA * 500 us = 63500 nC
    const PulseParams p = chargeToPulse(63.5);
    QCOMPARE(p.pulse_width_us, 500.0);
    QCOMPARE(p.current_mA, 127.0);
  }

  void productEqualsChargeAndBothAreNormalisedEqually_data() {
    QTest::addColumn<double>("charge_uC");
    for (double v : {0.01, 0.5, 3.0, 10.0, 22.2, 40.0, 63.4}) {
      QTest::addRow("%g uC", v) << v;
    }
  }
  void productEqualsChargeAndBothAreNormalisedEqually() {
    QFETCH(double, charge_uC);
    const PulseParams p = chargeToPulse(charge_uC);
    // mA * us = nC
    QVERIFY(std::abs(p.pulse_width_us * p.current_mA - charge_uC * 1000.0) < 1e-9 * 63500.0);
    QVERIFY(std::abs(p.pulse_width_us / 500.0 - p.current_mA / 127.0) < 1e-12);
    QVERIFY(std::abs(p.pulse_width_us / 500.0 - std::sqrt(charge_uC / 63.5)) < 1e-12);
  }

  void worked10uC() {
    // 10 uC = 10000 nC: pw = sqrt(10000 * 500 / 127) = 198.4 us, I = sqrt(10000 * 127 / 500) = 50.40 mA
    const PulseParams p = chargeToPulse(10.0);
    QVERIFY(std::abs(p.pulse_width_us - 198.4189) < 1e-3);
    QVERIFY(std::abs(p.current_mA - 50.3984) < 1e-3);
  }

  void boundsAreEnforced() {
    const PulseParams over = chargeToPulse(1000.0);
    QCOMPARE(over.pulse_width_us, 500.0);
    QCOMPARE(over.current_mA, 127.0);
    const PulseParams negative = chargeToPulse(-3.0);
    QCOMPARE(negative.pulse_width_us, 0.0);
    QCOMPARE(negative.current_mA, 0.0);
    const PulseParams nan = chargeToPulse(std::numeric_limits<double>::quiet_NaN());
    QCOMPARE(nan.pulse_width_us, 0.0);
    QCOMPARE(nan.current_mA, 0.0);
    const PulseParams inf = chargeToPulse(std::numeric_limits<double>::infinity());
    QCOMPARE(inf.pulse_width_us, 500.0);
  }

  void inverseRoundTrip() {
    for (double v = 0.0; v <= 63.5; v += 0.37) {
      QVERIFY(std::abs(pulseToCharge(chargeToPulse(v)) - v) < 1e-12);
    }
    QCOMPARE(pulseToCharge({200.0, 50.0}), 10.0);  // 200 us * 50 mA = 10000 nC
    QCOMPARE(pulseToCharge({-1.0, 50.0}), 0.0);
    QCOMPARE(pulseToCharge({std::numeric_limits<double>::quiet_NaN(), 50.0}), 0.0);
  }
};

QTEST_GUILESS_MAIN(TstChargeMapping)
#include "tst_charge_mapping.moc"
