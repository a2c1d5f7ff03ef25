#pragma once
// `reachstim-cli emulate` as a child process, and the calibration of a virtual-patient trial to start a
// hardware trial from. For the emulator's tests only.

#include "tests/support/cli_process.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QThread>

#include <memory>

namespace reachstim::testing {

inline QString readLine(const QString& path) {
  QFile file(path);
  return file.open(QIODevice::ReadOnly) ? QString::fromUtf8(file.readLine()).trimmed() : QString();
}

// Starts the emulator with its links in `links` and waits (up to 60 s: a loaded machine) for both files.
inline std::unique_ptr<QProcess> startEmulator(const QString& links, const QString& subject = "S1") {
  auto process = std::make_unique<QProcess>();
  process->setProcessEnvironment(englishEnvironment());
  process->start(REACHSTIM_BINARY_DIR "/reachstim-cli", {"emulate", "--subject", subject, "--links", links});
  QElapsedTimer timer;
  timer.start();
  while (timer.elapsed() < 60000 && process->state() != QProcess::NotRunning) {
    if (!readLine(QDir(links).filePath("rehastim1")).isEmpty() &&
        !readLine(QDir(links).filePath("exoboard")).isEmpty()) {
      return process;
    }
    QThread::msleep(50);
  }
  return process;
}

// Rows of a CSV file (header first), split at commas (the files hold no quoted commas in these columns).
inline QList<QStringList> csvRows(const QString& path) {
  QList<QStringList> rows;
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) {
    return rows;
  }
  while (!file.atEnd()) {
    const QString line = QString::fromUtf8(file.readLine()).trimmed();
    if (!line.isEmpty()) {
      rows << line.split(',');
    }
  }
  return rows;
}

// The cup's position (global frame) as the virtual-patient trial in `dir` saw it: its `object` movement's
// target.
inline QString cupOf(const QString& dir) {
  const QList<QStringList> rows = csvRows(QDir(dir).filePath("movements.csv"));
  for (const QStringList& row : rows) {
    if (row.value(2) == "object") {
      return row.value(6) + "," + row.value(7) + "," + row.value(8);
    }
  }
  return {};
}

}  // namespace reachstim::testing
