// The same virtual patient from session to session: the same date gives the same person; another date
// moves each muscle's recruitment curve (electrodes placed again) within the documented bound and
// changes how soon the muscles tire; earlier sessions make the muscles stronger, up to the plateau.
#include "devices/sim/session_variation.h"
#include "devices/sim/virtual_patient.h"

#include <QtTest>

#include <cmath>

using namespace reachstim;
using namespace reachstim::sim;

class TstSimSessionVariation : public QObject {
  Q_OBJECT

  SubjectParams s3() { return subjectPreset("S3").value(); }

 private slots:
  void theSameDateIsTheSamePerson() {
    const SubjectParams a = sessionSubject(s3(), 2461000, 4);
    const SubjectParams b = sessionSubject(s3(), 2461000, 4);
    for (Muscle m : kAllMuscles) {
      QCOMPARE(a.muscles[index(m)].recruitment_threshold_uC, b.muscles[index(m)].recruitment_threshold_uC);
      QCOMPARE(a.max_tolerated_uC[index(m)], b.max_tolerated_uC[index(m)]);
    }
  }

  void anotherDateShiftsTheThresholdsWithinTheBound() {
    const SubjectParams base = s3();
    const SessionVariation v;
    int changed = 0;
    for (std::int64_t day = 2461000; day < 2461030; ++day) {
      const SubjectParams s = sessionSubject(base, day, 0);
      for (Muscle m : kAllMuscles) {
        const double ratio =
            s.muscles[index(m)].recruitment_threshold_uC / base.muscles[index(m)].recruitment_threshold_uC;
        QVERIFY(ratio >= 1.0 - v.electrode_limit - 1e-12 && ratio <= 1.0 + v.electrode_limit + 1e-12);
        // The whole curve moves: saturation by the same factor, so the truth is derived anew.
        QVERIFY(std::abs(s.muscles[index(m)].recruitment_saturation_uC /
                             base.muscles[index(m)].recruitment_saturation_uC -
                         ratio) < 1e-12);
        changed += std::abs(ratio - 1.0) > 0.01 ? 1 : 0;
        QVERIFY(s.motion_threshold_uC[index(m)] < s.max_tolerated_uC[index(m)]);
      }
    }
    QVERIFY2(changed > 60,
             qPrintable(QString("only %1 of 120 thresholds moved by more than 1 %").arg(changed)));
  }

  void trainingMakesTheMusclesStrongerUpToAPlateau() {
    const SubjectParams base = s3();
    const SessionVariation v;
    const auto torque = [&](int earlier) {
      return sessionSubject(base, 2461000, earlier).muscles[index(Muscle::DeltoidMedial)].max_torque_Nm;
    };
    QVERIFY(torque(5) > torque(0));
    QVERIFY(torque(v.training_sessions_max) > torque(5));
    QCOMPARE(torque(v.training_sessions_max + 10), torque(v.training_sessions_max));
    QVERIFY(std::abs(torque(0) - base.muscles[index(Muscle::DeltoidMedial)].max_torque_Nm) < 1e-12);
  }

  // The GUI's session dialog hands the day to a running patient (SessionDay): the muscles become that
  // day's, varied from the created subject (not from the previous day), and never while a channel is
  // stimulated or its contraction still decays.
  void aRunningPatientTakesTheDayOverOnlyWithNothingStimulated() {
    const SubjectParams base = s3();
    auto created = VirtualPatient::create(base);
    QVERIFY(created.ok());
    VirtualPatient& patient = **created;
    const SubjectParams day = sessionSubject(base, 2461000, 6);
    const std::size_t biceps = index(Muscle::Biceps);
    QVERIFY(std::abs(day.max_tolerated_uC[biceps] - base.max_tolerated_uC[biceps]) > 1e-6);

    MuscleArray charge{};
    charge[biceps] = base.max_tolerated_uC[biceps];
    QVERIFY(patient.send(charge));
    patient.advance(0.5);
    patient.beginSessionDay(2461000, 6);
    patient.advance(0.5);
    QCOMPARE(patient.toleratedCharge_uC(Muscle::Biceps), base.max_tolerated_uC[biceps]);  // stimulated

    QVERIFY(patient.send(MuscleArray{}));
    patient.advance(0.05);  // the zero is on, the contraction still decays
    QCOMPARE(patient.toleratedCharge_uC(Muscle::Biceps), base.max_tolerated_uC[biceps]);
    patient.advance(2.0);
    QCOMPARE(patient.toleratedCharge_uC(Muscle::Biceps), day.max_tolerated_uC[biceps]);
    QCOMPARE(patient.subject().muscles[biceps].recruitment_threshold_uC,
             day.muscles[biceps].recruitment_threshold_uC);
    QCOMPARE(patient.fitness(Muscle::Biceps), 1.0);  // a new day: rested

    // Another day is varied from the created subject again, not from the day before.
    patient.beginSessionDay(2461001, 7);
    patient.advance(0.1);
    QCOMPARE(patient.toleratedCharge_uC(Muscle::Biceps),
             sessionSubject(base, 2461001, 7).max_tolerated_uC[biceps]);
  }
};

QTEST_APPLESS_MAIN(TstSimSessionVariation)
#include "tst_sim_session_variation.moc"
