#include "app/reports/trial_files.h"

#include "app/reports/csv_writer.h"
#include "engine/trials/lock_metrics.h"

#include <cmath>

namespace reachstim::reports {

namespace {

constexpr int kTimeDecimals = 3;
constexpr int kAngleDecimals = 6;     // rad; 1e-6 rad is far below the encoder's 0.1 deg
constexpr int kPositionDecimals = 5;  // m; 10 um
constexpr int kChargeDecimals = 4;    // uC
constexpr int kLockDecimals = 3;      // deg/s and deg; the encoder resolves 0.1 deg

QStringList header(const char* text) {
  return QString(text).split(',');
}

QString str(const std::string& s) {
  return QString::fromStdString(s);
}

bool finish(CsvWriter& writer, QString* error) {
  if (writer.finish()) {
    return true;
  }
  if (error) {
    *error = writer.error();
  }
  return false;
}

}  // namespace

QString phaseText(int activeJoint, int phase) {
  static const char* const kPhases[] = {"idle", "ramp_up", "active", "locking", "done"};
  if (activeJoint < 0 || activeJoint >= static_cast<int>(kJointCount) || phase <= 0 || phase > 4) {
    return "idle";
  }
  return QString("%1:%2")
      .arg(kPhases[phase])
      .arg(QString::fromUtf8(name(static_cast<Joint>(activeJoint)).data()));
}

bool writeMovementsCsv(const QString& path, const std::vector<trials::TrialRecord>& trials, QString* error) {
  CsvWriter csv(path);
  csv.writeRow(header(kMovementsHeader));
  for (const auto& trial : trials) {
    for (const auto& m : trial.movements) {
      QStringList row{str(trial.subject),
                      QString::number(trial.trial),
                      str(m.name),
                      CsvWriter::number(m.start_s, kTimeDecimals),
                      CsvWriter::number(m.end_s, kTimeDecimals),
                      CsvWriter::number(m.active_s, kTimeDecimals)};
      for (const Eigen::Vector3d* p : {&m.target_g, &m.exo_g}) {
        for (int i = 0; i < 3; ++i) {
          row << CsvWriter::number((*p)[i], kPositionDecimals);
        }
      }
      for (int i = 0; i < 3; ++i) {
        row << (m.tracker_valid ? CsvWriter::number(m.tracker_g[i], kPositionDecimals) : QString());
      }
      row << QString::number(m.slips) << CsvWriter::number((m.exo_g - m.target_g).norm(), kPositionDecimals)
          << (m.tracker_valid ? CsvWriter::number((m.tracker_g - m.target_g).norm(), kPositionDecimals)
                              : QString())
          << trials::name(m.outcome) << QString::number(m.corrections);
      for (const trials::JointLock& lock : trials::movementLocks(trial, m)) {
        row << (lock.locked ? CsvWriter::number(lock.speed_deg_s, kLockDecimals) : QString())
            << (lock.locked ? CsvWriter::number(lock.slide_deg, kLockDecimals) : QString());
      }
      csv.writeRow(row);
    }
  }
  return finish(csv, error);
}

bool writeTimeseriesCsv(const QString& path, const std::vector<trials::TrialRecord>& trials, QString* error) {
  CsvWriter csv(path);
  csv.writeRow(header(kTimeseriesHeader));
  for (const auto& trial : trials) {
    for (const auto& s : trial.samples) {
      QStringList row{str(trial.subject), QString::number(trial.trial),
                      CsvWriter::number(s.time_s, kTimeDecimals)};
      for (double a : s.angles) {
        row << CsvWriter::number(a, kAngleDecimals);
      }
      for (double r : s.reference) {
        row << CsvWriter::number(r, kAngleDecimals);  // NaN -> empty: joint not controlled
      }
      // Column order of the contract: biceps, anterior, medial, posterior.
      for (Muscle m :
           {Muscle::Biceps, Muscle::DeltoidAnterior, Muscle::DeltoidMedial, Muscle::DeltoidPosterior}) {
        row << CsvWriter::number(s.charge_uC[index(m)], kChargeDecimals);
      }
      for (bool locked : s.brakes_locked) {
        row << (locked ? "1" : "0");
      }
      row << phaseText(s.active_joint, s.phase);
      const bool inMovement = s.movement >= 0 && s.movement < static_cast<int>(trial.movements.size());
      row << (inMovement ? str(trial.movements[static_cast<size_t>(s.movement)].name) : QString());
      for (double v : s.tracker_k) {
        row << (s.tracker_valid ? CsvWriter::number(v, kPositionDecimals) : QString());
      }
      csv.writeRow(row);
    }
  }
  return finish(csv, error);
}

bool writeEventsCsv(const QString& path, const std::vector<trials::TrialRecord>& trials, QString* error) {
  CsvWriter csv(path);
  csv.writeRow(header(kEventsHeader));
  for (const auto& trial : trials) {
    for (const auto& e : trial.events) {
      csv.writeRow({str(trial.subject), QString::number(trial.trial),
                    CsvWriter::number(e.time_s, kTimeDecimals), name(e.kind),
                    QString::fromUtf8(e.detail.data())});
    }
  }
  return finish(csv, error);
}

}  // namespace reachstim::reports
