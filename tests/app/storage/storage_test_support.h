#pragma once
// Shared by the storage tests: a TrialRecord with every field set to a distinct value, and file helpers.

#include "engine/trials/trial_record.h"

#include <QByteArray>
#include <QFile>
#include <QString>

#include <cmath>

namespace storage_test {

using namespace reachstim;

// Every field of every record differs from its default and from its neighbours, so a dropped or swapped
// column shows up. Some references are NaN (joint not controlled), one tracker sample is invalid.
inline trials::TrialRecord richTrial(int samples = 60) {
  trials::TrialRecord t;
  t.subject = "P-0042";
  t.trial = 3;
  t.task = "drinking";
  t.outcome = trials::TrialOutcome::EmergencyStop;
  for (int i = 0; i < samples; ++i) {
    TelemetryRecord s;
    s.time_s = i * kSamplePeriod;
    s.angles = {0.1 + i * 1e-3, -0.2 - i * 2e-3, 1.0 + std::sin(i * 0.1)};
    s.reference = {i % 3 == 0 ? kNoReference : 0.5 + i * 1e-4, i % 2 ? 0.25 : kNoReference, 1.0 / 3.0};
    s.charge_uC = {1.5 + i, 2.25, 3.125 * i, 4.0625};
    s.brakes_locked = {i % 2 == 0, i % 3 == 0, false};
    s.tracker_k = {0.3 + i * 1e-5, -0.1, 0.7 - i * 1e-5};
    s.tracker_valid = i % 5 != 0;
    s.movement = i / 20;
    s.active_joint = i % 4 - 1;
    s.phase = i % 5;
    t.samples.push_back(s);
  }
  t.events.push_back(Event::make(0.04, EventKind::Info, "trial started"));
  t.events.push_back(Event::make(0.8, EventKind::PhaseChange, "ramp_up:theta_u"));
  t.events.push_back(Event::make(1.2, EventKind::BrakeSlip, "phi_u drifted 1.5 deg, \"corrected\""));
  t.events.push_back(Event::make(2.0, EventKind::EmergencyStop, "button, then gaze"));
  const char* names[] = {"object", "mouth", "rest"};
  for (int m = 0; m < 3; ++m) {
    trials::MovementResult r;
    r.name = names[m];
    r.start_s = 0.04 + m * 0.8;
    r.end_s = 0.76 + m * 0.8;
    r.active_s = 0.5 + m * 0.125;
    r.target_g = {0.3 + m, 0.1, -0.2};
    r.exo_g = {0.31 + m, 0.09, -0.17};
    r.tracker_g = {0.29 + m, 0.11, -0.18};
    r.tracker_valid = m != 1;
    r.slips = m;
    r.corrections = 2 * m;
    r.outcome = m == 2 ? motion::MovementOutcome::Aborted : motion::MovementOutcome::Saturated;
    t.movements.push_back(r);
  }
  return t;
}

inline QByteArray fileBytes(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

inline bool writeBytes(const QString& path, const QByteArray& bytes) {
  QFile f(path);
  return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(bytes) == bytes.size();
}

// Bitwise equality that treats NaN as equal to NaN.
inline bool same(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || a == b;
}

}  // namespace storage_test
