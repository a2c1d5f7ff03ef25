// FixationDetector: reports once the dwell is reached and not before, at the centroid; a sample beyond
// the dispersion restarts the dwell; blinks up to max_gap_s are bridged, longer gaps restart, and
// invalid samples never report.
#include "engine/gaze/fixation_detector.h"

#include <QtTest>

#include <cmath>
#include <limits>

using namespace reachstim::gaze;

namespace {

constexpr double kPeriod = 0.02;  // a 50 Hz tracker

FixationSettings settings() {
  return FixationSettings{0.05, 1.0, 0.2};
}

GazeSample at(double t, double x, double y) {
  return GazeSample{t, x, y, true};
}
GazeSample blink(double t) {
  return GazeSample{t, 0.0, 0.0, false};
}

// Feeds samples at (x, y) from t0 (inclusive) to t1 (exclusive); returns how many reported.
int hold(FixationDetector& d, double t0, double t1, double x, double y, double* report_time = nullptr) {
  int reports = 0;
  for (int i = 0; t0 + i * kPeriod < t1 - 1e-9; ++i) {
    const double t = std::round((t0 + i * kPeriod) * 1000.0) / 1000.0;  // whole milliseconds
    if (d.add(at(t, x, y))) {
      ++reports;
      if (report_time) {
        *report_time = t;
      }
    }
  }
  return reports;
}

}  // namespace

class TstFixationDetector : public QObject {
  Q_OBJECT
 private slots:
  void reportsAfterTheDwellAndNotBefore() {
    FixationDetector d(settings());
    QCOMPARE(hold(d, 0.0, 0.99, 0.5, 0.5), 0);  // last sample at 0.98 s: 20 ms short
    auto f = d.add(at(1.0, 0.5, 0.5));
    QVERIFY(f.has_value());
    QCOMPARE(f->start_s, 0.0);
    QCOMPARE(f->duration_s, 1.0);
  }

  void reportsOnceWhileTheGazeStays() {
    FixationDetector d(settings());
    QCOMPARE(hold(d, 0.0, 5.0, 0.3, 0.3), 1);
    QVERIFY(d.reported());
  }

  void reportsTheCentroid() {
    FixationDetector d(settings());
    std::optional<Fixation> f;
    for (int i = 0; !f && i < 100; ++i) {
      const double dx = (i % 2 == 0) ? -0.01 : 0.01;  // jitter around (0.4, 0.6)
      f = d.add(at(i * kPeriod, 0.4 + dx, 0.6 - dx));
    }
    QVERIFY(f.has_value());
    // 51 samples (0..1 s), 26 at -0.01 and 25 at +0.01
    QVERIFY(std::abs(f->x - (0.4 - 0.01 / 51.0)) < 1e-12);
    QVERIFY(std::abs(f->y - (0.6 + 0.01 / 51.0)) < 1e-12);
  }

  void aSampleBeyondTheDispersionRestartsTheDwell() {
    FixationDetector d(settings());
    QCOMPARE(hold(d, 0.0, 0.8, 0.5, 0.5), 0);
    // one sample 0.06 away (dispersion 0.05): the window restarts there
    QVERIFY(!d.add(at(0.8, 0.56, 0.5)));
    QCOMPARE(d.candidate()->start_s, 0.8);
    double when = -1.0;
    QCOMPARE(hold(d, 0.82, 1.79, 0.56, 0.5), 0);  // 0.98 s after the restart: not yet
    QCOMPARE(hold(d, 1.8, 2.0, 0.56, 0.5, &when), 1);
    QCOMPARE(when, 1.8);
  }

  void dispersionAddsBothAxes() {
    FixationDetector d(settings());
    d.add(at(0.0, 0.50, 0.50));
    d.add(at(0.02, 0.53, 0.50));  // D = 0.03
    QCOMPARE(d.candidate()->start_s, 0.0);
    d.add(at(0.04, 0.53, 0.53));  // D = 0.06 > 0.05: restart although each axis alone fits
    QCOMPARE(d.candidate()->start_s, 0.04);
  }

  void aShortBlinkIsBridged() {
    FixationDetector d(settings());
    QCOMPARE(hold(d, 0.0, 0.5, 0.5, 0.5), 0);
    for (double t = 0.5; t < 0.65; t += kPeriod) {  // 150 ms of invalid samples
      QVERIFY(!d.add(blink(t)));
    }
    QCOMPARE(d.candidate()->start_s, 0.0);
    double when = -1.0;
    QCOMPARE(hold(d, 0.66, 1.2, 0.5, 0.5, &when), 1);
    QVERIFY(std::abs(when - 1.0) < 1e-9);  // the dwell ran through the blink
  }

  void aLongGapRestarts() {
    FixationDetector d(settings());
    QCOMPARE(hold(d, 0.0, 0.9, 0.5, 0.5), 0);
    for (double t = 0.9; t < 1.3; t += kPeriod) {  // 400 ms: eyes closed, not a blink
      QVERIFY(!d.add(blink(t)));
    }
    QVERIFY(!d.candidate().has_value());
    double when = -1.0;
    QCOMPARE(hold(d, 1.3, 2.5, 0.5, 0.5, &when), 1);
    QVERIFY(std::abs(when - 2.3) < 1e-9);
  }

  void aGapWithoutInvalidSamplesCountsAsWell() {
    FixationDetector d(settings());
    QCOMPARE(hold(d, 0.0, 0.5, 0.5, 0.5), 0);
    QVERIFY(!d.add(at(1.5, 0.5, 0.5)));  // the tracker was silent for a second
    QCOMPARE(d.candidate()->start_s, 1.5);
  }

  void invalidSamplesNeverReport() {
    FixationDetector d(FixationSettings{0.05, 0.0, 0.2});
    QVERIFY(!d.add(blink(0.0)));
    const double nan = std::numeric_limits<double>::quiet_NaN();
    QVERIFY(!d.add(GazeSample{0.02, nan, 0.5, true}));  // a "valid" sample without coordinates
    QVERIFY(!d.candidate().has_value());
    QVERIFY(d.add(at(0.04, 0.5, 0.5)).has_value());  // zero dwell: the first real sample reports
  }

  void timeGoingBackRestarts() {
    FixationDetector d(settings());
    QCOMPARE(hold(d, 10.0, 10.9, 0.5, 0.5), 0);
    QVERIFY(!d.add(at(1.0, 0.5, 0.5)));
    QCOMPARE(d.candidate()->start_s, 1.0);
  }

  void resetAndNewSettingsStartAFreshWindow() {
    FixationDetector d(settings());
    QCOMPARE(hold(d, 0.0, 0.9, 0.5, 0.5), 0);
    d.reset();
    QVERIFY(!d.candidate().has_value());
    QCOMPARE(hold(d, 0.9, 1.5, 0.5, 0.5), 0);  // 0.58 s since the reset
    d.setSettings(FixationSettings{0.05, 0.3, 0.2});
    QCOMPARE(hold(d, 1.5, 1.79, 0.5, 0.5), 0);
    QCOMPARE(hold(d, 1.8, 1.9, 0.5, 0.5), 1);
  }
};

QTEST_GUILESS_MAIN(TstFixationDetector)
#include "tst_fixation_detector.moc"
