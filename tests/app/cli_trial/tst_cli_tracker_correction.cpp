// The tracker's final correction end to end (engine/motion/tracker_correction.h, issue 14): one drinking
// trial on S1 with it ends more movements within 3 cm of their targets via the tracker than the same trial
// with --no-tracker-correction, recomputed from movements.csv's target and tracker columns; every
// correction is on record as an info event of an error above the threshold; the paper's controller never
// makes one. The set-up records its poses held by the hands (--calibration-poses held, the paper's way),
// so the tracker sees the paper's 2-3 cm between hand and exoskeleton: with our own resting poses the
// gap is under 1 cm and corrections are rare (README "Results").
#include <QDir>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

#include "tests/support/cli_process.h"
#include "tests/support/trial_table.h"

namespace {

using reachstim::testing::readCsv;
using reachstim::testing::runCli;
using reachstim::testing::Table;

constexpr double kThreshold_cm = 2.5;  // TrackerCorrectionConfig::threshold_m

// Movements whose tracker position (valid: the columns are filled) lies within 3 cm of the target.
int withinByTracker(const Table& movements) {
  int within = 0;
  for (std::size_t i = 0; i < movements.rows.size(); ++i) {
    if (movements.at(i, "tracker_x").isEmpty()) {
      continue;
    }
    double squared = 0.0;
    for (const char* axis : {"x", "y", "z"}) {
      const double d = movements.number(i, (QByteArray("tracker_") + axis).constData()) -
                       movements.number(i, (QByteArray("target_") + axis).constData());
      squared += d * d;
    }
    within += std::sqrt(squared) <= 0.03 ? 1 : 0;
  }
  return within;
}

// The "tracker correction of movement N: X cm, ..." events' X; -1 for one that is not of kind info.
QList<double> corrections(const Table& events) {
  QList<double> made;
  for (std::size_t i = 0; i < events.rows.size(); ++i) {
    QString detail = events.rows[i].mid(events.column("detail")).join(',');
    detail.remove('"');  // quoted when it holds a comma
    if (detail.startsWith("tracker correction of movement")) {
      made << (events.at(i, "kind") == "info" ? detail.section(": ", 1).section(' ', 0, 0).toDouble() : -1.0);
    }
  }
  return made;
}

}  // namespace

class TstCliTrackerCorrection : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

  Table run(const QStringList& extra, const char* file) {
    const QString out = dir_.filePath(extra.join('_').remove('-') + "out");
    const auto cli = runCli(
        QStringList{"trial", "--subject", "S1", "--calibration-poses", "held", "--out", out} + extra, 60000);
    if (cli.exitCode != 0) {
      qWarning("%s", cli.err.constData());
      return {};
    }
    return readCsv(QDir(out).filePath(file));
  }

 private slots:
  void moreMovementsWithinThreeCentimetres() {
    const Table with = run({}, "movements.csv");
    const Table without = run({"--no-tracker-correction"}, "movements.csv");
    QCOMPARE(with.rows.size(), std::size_t{8});  // the trial completed all eight movements
    QCOMPARE(without.rows.size(), std::size_t{8});
    const int a = withinByTracker(with);
    const int b = withinByTracker(without);
    QVERIFY2(a > b, qPrintable(QString("within 3 cm via the tracker: %1 with, %2 without").arg(a).arg(b)));
  }

  void correctionsAreEventsAboveTheThreshold() {
    const QList<double> made = corrections(run({}, "events.csv"));
    QVERIFY(!made.isEmpty());
    for (double cm : made) {
      QVERIFY2(cm >= kThreshold_cm,  // the event prints 0.1 cm: 2.504 cm reads 2.5
               qPrintable(QString("a correction of %1 cm").arg(cm)));
    }
    QVERIFY(corrections(run({"--no-tracker-correction"}, "events.csv")).isEmpty());
    QVERIFY(corrections(run({"--controller", "paper"}, "events.csv")).isEmpty());
  }

  // A hand target of a later repetition is placed where the earlier ones needed the exoskeleton for the
  // tracker to see the hand on target (movement_learning.h LearnedOffset): its corrections go, unless the
  // learning is off.
  void laterRepetitionsNeedFewerCorrectionsOfTheirHandTargets() {
    const auto handTargetCorrections = [](const Table& events) {
      QList<int> perTrial(4, 0);
      for (std::size_t i = 0; i < events.rows.size(); ++i) {
        const QString detail = events.rows[i].mid(events.column("detail")).join(',');
        // The drinking task's hand targets: above_object, object, above_table, place.
        if (QRegularExpression("tracker correction of movement [0145]:").match(detail).hasMatch()) {
          ++perTrial[events.at(i, "trial").toInt() - 1];
        }
      }
      return perTrial;
    };
    const QList<int> learned = handTargetCorrections(run({"--repeat", "4"}, "events.csv"));
    const QList<int> fresh = handTargetCorrections(run({"--repeat", "4", "--no-learning"}, "events.csv"));
    const int laterLearned = learned[1] + learned[2] + learned[3];
    const int laterFresh = fresh[1] + fresh[2] + fresh[3];
    QVERIFY2(
        learned[0] > 0 && laterLearned < laterFresh,
        qPrintable(QString("corrections of the hand targets per repetition: %1 %2 %3 %4 learned, %5 %6 %7 %8 "
                           "without learning")
                       .arg(learned[0])
                       .arg(learned[1])
                       .arg(learned[2])
                       .arg(learned[3])
                       .arg(fresh[0])
                       .arg(fresh[1])
                       .arg(fresh[2])
                       .arg(fresh[3])));
  }
};

QTEST_GUILESS_MAIN(TstCliTrackerCorrection)
#include "tst_cli_tracker_correction.moc"
