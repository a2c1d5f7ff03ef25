// The simulated subjects: the S1-S5 presets and seeded random cohorts (VIRTUAL_PATIENT.md section 4).
#include "sim_test_support.h"

#include <QtTest>

using namespace reachstim;
using namespace reachstim::sim;
using namespace reachstim::sim::test;

class TstSimSubjects : public QObject {
  Q_OBJECT
 private slots:
  void presetsCarryTheCohortTable() {
    QCOMPARE(cohortS1toS5().size(), std::size_t(5));
    const SubjectParams s3 = preset("s3");  // case-insensitive
    QCOMPARE(s3.name, std::string("S3"));
    QCOMPARE(s3.body_mass_kg, 70.0);
    QCOMPARE(s3.crosstalk_kx, 0.40);
    QCOMPARE(s3.muscles[index(Muscle::DeltoidMedial)].max_torque_Nm, 8.0);
    QCOMPARE(s3.brake_holding_Nm[index(Joint::ShoulderRotation)], 2.5 * 0.9);  // wear 0.9
    QVERIFY(!subjectPreset("S9").ok());
    QVERIFY(subjectPreset("S9").error().find("S1") != std::string::npos);
    for (const SubjectParams& s : cohortS1toS5()) {
      for (Muscle m : kAllMuscles) {
        const MuscleParams& p = s.muscles[index(m)];
        // Motion onset lies just above the recruitment threshold; the comfort limit below saturation.
        QVERIFY(s.motion_threshold_uC[index(m)] > p.recruitment_threshold_uC);
        QVERIFY(s.motion_threshold_uC[index(m)] < s.max_tolerated_uC[index(m)]);
        QVERIFY(s.max_tolerated_uC[index(m)] < p.recruitment_saturation_uC);
      }
    }
  }

  void randomCohortsAreReproducibleAndInRange() {
    const auto a = randomCohort(42, 20), b = randomCohort(42, 20), c = randomCohort(43, 20);
    QCOMPARE(a.size(), std::size_t(20));
    bool differs = false;
    for (std::size_t i = 0; i < a.size(); ++i) {
      QCOMPARE(a[i].body_mass_kg, b[i].body_mass_kg);
      QCOMPARE(a[i].crosstalk_kx, b[i].crosstalk_kx);
      differs = differs || a[i].body_mass_kg != c[i].body_mass_kg;
      const SubjectParams& s = a[i];
      QVERIFY(s.body_mass_kg >= 55 && s.body_mass_kg <= 95);
      QVERIFY(s.height_m >= 1.60 && s.height_m <= 1.90);
      QVERIFY(std::abs(s.crosstalk_kx) <= 0.4);
      QVERIFY(s.pure_delay_s >= 0.060 && s.pure_delay_s <= 0.110);
      const MuscleParams& dm = s.muscles[index(Muscle::DeltoidMedial)];
      QVERIFY(dm.max_torque_Nm >= 4 && dm.max_torque_Nm <= 12);
      const double ratio = dm.recruitment_saturation_uC / dm.recruitment_threshold_uC;
      QVERIFY(ratio >= 3 && ratio <= 5);
      QVERIFY(s.brake_holding_Nm[0] >= 0.8 * 5.0 && s.brake_holding_Nm[0] <= 1.1 * 5.0);
    }
    QVERIFY(differs);
  }

  void randomSubjectsAreNamedAndFoundByName() {
    const auto three = randomCohort(9, 3);
    QCOMPARE(three[0].name, std::string("R01"));
    QCOMPARE(three[2].name, std::string("R03"));
    const auto many = randomCohort(9, 100);
    QCOMPARE(many[0].name, std::string("R001"));
    QCOMPARE(many[99].name, std::string("R100"));
    QCOMPARE(many[2].body_mass_kg, three[2].body_mass_kg);  // subject i is the same for every count
    QCOMPARE(many[2].seed, three[2].seed);
    auto byName = subjectByName("random:9");
    QVERIFY(byName);
    QCOMPARE(byName->name, std::string("random:9"));
    QCOMPARE(byName->body_mass_kg, three[0].body_mass_kg);
    QCOMPARE(byName->crosstalk_kx, three[0].crosstalk_kx);
    QCOMPARE(byName->seed, three[0].seed);
    QVERIFY(subjectByName("s3") && subjectByName("s3")->name == "S3");
    for (const char* bad : {"random:", "random:-1", "random:+1", "random:1x", "random: 1", "S9", "random"}) {
      const auto refused = subjectByName(bad);
      QVERIFY2(!refused && refused.error().find(bad) != std::string::npos, bad);
    }
  }

  void everyRandomSubjectIsAWorkingPatient() {
    for (const SubjectParams& s : randomCohort(7, 10)) {
      auto vp = makePatient(s);
      QVERIFY(vp);
      vp->setPose({45 * kDeg, 10 * kDeg, 60 * kDeg});
      vp->advance(2.0);  // locked: the brakes carry the arm's residual weight
      QVERIFY2(std::abs(vp->trueAngles()[0] - 45 * kDeg) < 0.01 * kDeg, s.name.c_str());
      QVERIFY2(std::abs(vp->trueAngles()[2] - 60 * kDeg) < 0.01 * kDeg, s.name.c_str());
      vp->setBrakes({false, true, true});
      vp->advance(3.0);  // released without stimulation: under-compensated, the shoulder sinks
      QVERIFY2(vp->trueAngles()[0] < 40 * kDeg, s.name.c_str());
    }
  }
};

QTEST_GUILESS_MAIN(TstSimSubjects)
#include "tst_sim_subjects.moc"
