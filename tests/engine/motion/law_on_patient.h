#pragma once
// Shared by the joint-law tests on the virtual patient (tst_shoulder_law_on_patient,
// tst_rotation_law_on_patient, tst_elbow_law_on_patient): the subjects they run on, calibrated once per
// executable, and the checks more than one law needs. Test thread only; allocates.

#include "tests/engine/motion/patient_bench.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace reachstim::motion_test {

// The peak of a series from index `from` on.
inline double maxFrom(const std::vector<double>& v, std::size_t from) {
  return *std::max_element(v.begin() + static_cast<std::ptrdiff_t>(from), v.end());
}

// The |error| < 1 deg rule as MotionConfig configures it for the sign-integral joints: the last Active
// sample was inside the band, or -- with the velocity lead -- the angle extrapolated `lead` seconds
// ahead from the last three samples was inside it or past the target.
inline bool metTheErrorRule(const ActivationRun& run, double target, double lead, double tolerance) {
  std::size_t last = 0;
  for (std::size_t i = 0; i < run.ticks.size(); ++i) {
    if (run.ticks[i].phase == JointPhase::Active) {
      last = i;
    }
  }
  const double y = run.measured[last];
  if (std::abs(target - y) < tolerance) {
    return true;
  }
  if (lead <= 0.0 || last < 3) {
    return false;
  }
  const double predicted = y + (y - run.measured[last - 3]) / (3 * kSamplePeriod) * lead;
  return std::abs(target - predicted) < tolerance || (target - y > 0) != (target - predicted > 0);
}

inline const MuscleCalibration& stim(const CalibratedSubject& s, Muscle m) {
  return muscle(s.calibration.stimulation, m);
}

// S1 and S3: one data row each, calibrated in initTestCase.
class LawSubjects {
 public:
  static void addRows() {
    QTest::addColumn<QByteArray>("name");
    QTest::newRow("S1") << QByteArray("S1");
    QTest::newRow("S3") << QByteArray("S3");
  }
  // False, naming the subject, when one cannot be calibrated or got no shoulder controller.
  bool calibrateAll(QByteArray* failed) {
    for (const char* name : {"S1", "S3"}) {
      subjects_[name] = calibrate(name);
      if (!subjects_[name].patient || subjects_[name].calibration.shoulder.design.R.size() < 2) {
        *failed = name;
        return false;
      }
    }
    return true;
  }
  CalibratedSubject& operator[](const QByteArray& name) { return subjects_.at(name.toStdString()); }

 private:
  std::map<std::string, CalibratedSubject> subjects_;
};

}  // namespace reachstim::motion_test
