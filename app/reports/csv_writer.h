#pragma once
// Writes RFC 4180 CSV: comma separated, CRLF-free ("\n" line ends, which every reader accepts), fields
// quoted when they contain a comma, quote or line break, and numbers always with '.' as the decimal
// separator whatever the locale.

#include <QFile>
#include <QString>
#include <QStringList>
#include <QTextStream>

namespace reachstim::reports {

class CsvWriter {
 public:
  // Opens `path` for writing; check ok() and error().
  explicit CsvWriter(const QString& path);

  bool ok() const { return ok_; }
  QString error() const { return error_; }

  void writeRow(const QStringList& fields);
  // Flushes and closes; false (with error()) when anything failed, e.g. a full disk.
  bool finish();

  static QString quote(const QString& field);
  // Locale-independent number text; NaN becomes an empty field.
  static QString number(double value, int decimals);

 private:
  QFile file_;
  QTextStream out_;
  bool ok_ = false;
  QString error_;
};

}  // namespace reachstim::reports
