#pragma once
// A trial's CSV files (timeseries.csv, events.csv) as rows of named columns, and the safe-state check on a
// timeseries row (every charge 0, every brake locked). For tests only.

#include <QFile>
#include <QString>
#include <QStringList>

#include <vector>

namespace reachstim::testing {

struct Table {
  QStringList header;
  std::vector<QStringList> rows;
  int column(const char* name) const { return static_cast<int>(header.indexOf(name)); }
  QString at(std::size_t row, const char* name) const { return rows[row][column(name)]; }
  double number(std::size_t row, const char* name) const { return at(row, name).toDouble(); }
};

inline Table readCsv(const QString& path) {
  Table t;
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly | QIODevice::Text)) {
    return t;
  }
  const QStringList lines = QString::fromUtf8(f.readAll()).split('\n', Qt::SkipEmptyParts);
  for (qsizetype i = 0; i < lines.size(); ++i) {
    (i == 0 ? t.header : t.rows.emplace_back()) = lines[i].split(',');
  }
  return t;
}

inline const char* const kChargeColumns[] = {"q_biceps", "q_deltoid_ant", "q_deltoid_med", "q_deltoid_post"};
inline const char* const kBrakeColumns[] = {"brake_theta_u", "brake_phi_u", "brake_theta_f"};

inline bool safeRow(const Table& ts, std::size_t row) {
  for (const char* q : kChargeColumns) {
    if (ts.number(row, q) != 0.0) {
      return false;
    }
  }
  for (const char* b : kBrakeColumns) {
    if (ts.at(row, b) != "1") {
      return false;
    }
  }
  return true;
}

inline std::size_t firstRowAtOrAfter(const Table& ts, double t) {
  std::size_t i = 0;
  while (i < ts.rows.size() && ts.number(i, "time_s") < t - 1e-6) {
    ++i;
  }
  return i;
}

}  // namespace reachstim::testing
