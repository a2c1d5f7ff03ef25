#include "app/reports/csv_writer.h"

#include <cmath>

namespace reachstim::reports {

CsvWriter::CsvWriter(const QString& path) : file_(path) {
  ok_ = file_.open(QIODevice::WriteOnly | QIODevice::Truncate);
  if (!ok_) {
    error_ = QString("cannot write '%1': %2").arg(path, file_.errorString());
    return;
  }
  out_.setDevice(&file_);
  out_.setEncoding(QStringConverter::Utf8);
}

QString CsvWriter::quote(const QString& field) {
  if (!field.contains(',') && !field.contains('"') && !field.contains('\n') && !field.contains('\r')) {
    return field;
  }
  QString escaped = field;
  escaped.replace("\"", "\"\"");
  return "\"" + escaped + "\"";
}

QString CsvWriter::number(double value, int decimals) {
  if (!std::isfinite(value)) {
    return {};
  }
  // QString::number is locale-independent (always '.').
  return QString::number(value, 'f', decimals);
}

void CsvWriter::writeRow(const QStringList& fields) {
  if (!ok_) {
    return;
  }
  for (int i = 0; i < fields.size(); ++i) {
    if (i > 0) {
      out_ << ',';
    }
    out_ << quote(fields[i]);
  }
  out_ << '\n';
}

bool CsvWriter::finish() {
  if (!ok_) {
    return false;
  }
  out_.flush();
  if (out_.status() != QTextStream::Ok || file_.error() != QFileDevice::NoError) {
    error_ = QString("writing '%1' failed: %2").arg(file_.fileName(), file_.errorString());
    ok_ = false;
  }
  file_.close();
  return ok_;
}

}  // namespace reachstim::reports
