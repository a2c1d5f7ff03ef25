// Tables 2-4 figures from recorded trials: the norm of the mean error vector hides errors of opposite
// sign, the mean distance does not; durations count active controller time per movement and per trial.
#include "engine/trials/trial_statistics.h"

#include <QtTest>

using namespace reachstim::trials;

namespace {

MovementResult movement(const char* name, Eigen::Vector3d exoError, double active_s, bool tracker = true) {
  MovementResult m;
  m.name = name;
  m.target_g = {0.4, 0.0, -0.2};
  m.exo_g = m.target_g + exoError;
  m.tracker_valid = tracker;
  m.tracker_g = m.target_g + 2 * exoError;
  m.active_s = active_s;
  return m;
}

}  // namespace

class TstTrialStatistics : public QObject {
  Q_OBJECT
 private slots:
  void oppositeErrorsCancelInTheMeanVectorButNotInTheDistance() {
    TrialRecord a, b;
    a.movements = {movement("object", {0.03, 0, 0}, 5.0), movement("mouth", {0, 0.01, 0}, 4.0)};
    b.movements = {movement("object", {-0.03, 0, 0}, 7.0), movement("mouth", {0, 0.01, 0}, 6.0, false)};
    const auto object = summarizeErrors({a, b}, ErrorSource::Exoskeleton, {"object"});
    QCOMPARE(object.count, 2);
    QVERIFY(object.mean_norm_m < 1e-12);
    QVERIFY(std::abs(object.mean_distance_m - 0.03) < 1e-12);
    QVERIFY(std::abs(object.sd.x() - std::sqrt(2 * 0.03 * 0.03)) < 1e-12);  // sample SD of +-0.03

    const auto all = summarizeErrors({a, b}, ErrorSource::Exoskeleton);
    QCOMPARE(all.count, 4);
    QVERIFY(std::abs(all.mean.y() - 0.005) < 1e-12);

    // A movement without a tracker sample does not enter the tracker figures.
    const auto mouthTracker = summarizeErrors({a, b}, ErrorSource::Tracker, {"mouth"});
    QCOMPARE(mouthTracker.count, 1);
    QVERIFY(std::abs(mouthTracker.mean_norm_m - 0.02) < 1e-12);
    QCOMPARE(summarizeErrors({a, b}, ErrorSource::Tracker, {"nothing"}).count, 0);
  }

  void durationsPerMovementAndTotal() {
    TrialRecord a, b;
    a.movements = {movement("object", {}, 5.0), movement("mouth", {}, 4.0)};
    b.movements = {movement("object", {}, 7.0), movement("mouth", {}, 6.0)};
    const auto d = summarizeDurations({a, b});
    QCOMPARE(d.movements, (std::vector<std::string>{"object", "mouth"}));
    QCOMPARE(d.mean_s[0], 6.0);
    QCOMPARE(d.mean_s[1], 5.0);
    QCOMPARE(d.total_mean_s, 11.0);
    QVERIFY(std::abs(d.total_sd_s - std::sqrt(8.0)) < 1e-12);  // totals 9 and 13
  }
};

QTEST_GUILESS_MAIN(TstTrialStatistics)
#include "tst_trial_statistics.moc"
