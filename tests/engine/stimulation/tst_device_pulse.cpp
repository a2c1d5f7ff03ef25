// A charge as a device delivers it: the paper 2.3 split rounded down to the device's steps, never more
// than asked, with the refusals every stimulator backend makes (docs/SCIENCEMODE.md 5.6, 6.4).
#include "engine/stimulation/device_pulse.h"

#include <QtTest>

#include <cmath>

using namespace reachstim::stimulation;

class TstDevicePulse : public QObject {
  Q_OBJECT

 private slots:
  void roundsDownToTheSteps() {
    const DeviceSteps rehastim{20, 1, 2, 126, 500};
    // 10 uC -> sqrt(10000 * 500 / 127) = 198.4 us, sqrt(10000 * 127 / 500) = 50.4 mA.
    auto p = devicePulseForCharge(10.0, 63.5, rehastim);
    QVERIFY(p.ok());
    QCOMPARE(p->pulse_width_us, 198.0);
    QCOMPARE(p->current_mA, 50.0);
    // Other ranges give other steps: 5 mA steps, at most 40 mA, at most 300 us.
    const DeviceSteps coarse{10, 1, 5, 40, 300};
    auto q = devicePulseForCharge(63.5, 63.5, coarse);
    QCOMPARE(q->pulse_width_us, 300.0);
    QCOMPARE(q->current_mA, 40.0);
    auto r = devicePulseForCharge(10.0, 63.5, coarse);
    QCOMPARE(r->pulse_width_us, 198.0);
    QCOMPARE(r->current_mA, 40.0);  // 50.4 mA is above this device's 40 mA
  }

  void neverMoreThanAsked() {
    for (const DeviceSteps& steps : {DeviceSteps{20, 1, 2, 126, 500}, DeviceSteps{10, 1, 1, 130, 500},
                                     DeviceSteps{100, 1, 0.5, 150, 500}}) {
      for (double q = 0.0; q <= 63.5; q += 0.1) {
        auto p = devicePulseForCharge(q, 63.5, steps);
        QVERIFY(p.ok());
        QVERIFY(p->pulse_width_us * p->current_mA / 1000.0 <= q + 1e-9);
        QVERIFY(p->pulse_width_us == 0.0 || p->pulse_width_us >= steps.pulse_width_min_us);
        QVERIFY(p->pulse_width_us <= steps.pulse_width_max_us);
        QVERIFY(p->current_mA <= steps.current_max_mA);
        QCOMPARE(std::fmod(p->current_mA, steps.current_step_mA), 0.0);
        QCOMPARE(p->pulse_width_us == 0.0, p->current_mA == 0.0);
      }
    }
  }

  void tooSmallIsNoPulse() {
    // 0.05 uC -> 14 us: shorter than the shortest pulse.
    auto p = devicePulseForCharge(0.05, 63.5, DeviceSteps{20, 1, 2, 126, 500});
    QCOMPARE(p->pulse_width_us, 0.0);
    QCOMPARE(p->current_mA, 0.0);
  }

  void refusals() {
    const DeviceSteps steps;
    QVERIFY(!devicePulseForCharge(std::nan(""), 63.5, steps).ok());
    QVERIFY(!devicePulseForCharge(1.0, std::nan(""), steps).ok());
    QVERIFY(!devicePulseForCharge(-0.1, 63.5, steps).ok());
    auto above = devicePulseForCharge(20.5, 20.0, steps);
    QVERIFY(!above.ok());
    QCOMPARE(QString::fromStdString(above.error()),
             QString("charge 20.5 uC is above the calibrated maximum 20 uC"));
    auto device = devicePulseForCharge(64.0, 100.0, steps);
    QVERIFY(device.error().find("device limit 63.5 uC") != std::string::npos);
  }
};

QTEST_GUILESS_MAIN(TstDevicePulse)
#include "tst_device_pulse.moc"
