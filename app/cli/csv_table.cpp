#include "app/cli/csv_table.h"

#include <QFile>
#include <QTextStream>

#include <cmath>

namespace reachstim::cli {

std::vector<double> CsvTable::columnValues(int column) const {
  std::vector<double> values;
  values.reserve(rows.size());
  for (const auto& row : rows) {
    values.push_back(row[static_cast<size_t>(column)]);
  }
  return values;
}

Result<CsvTable> readNumericCsv(const QString& path, const QStringList& requiredColumns) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) {
    return Error{"cannot read '" + path.toStdString() + "': " + file.errorString().toStdString()};
  }
  return parseNumericCsv(file.readAll(), path, requiredColumns);
}

Result<CsvTable> parseNumericCsv(const QByteArray& text, const QString& source,
                                 const QStringList& requiredColumns) {
  const std::string where = "'" + source.toStdString() + "'";
  QTextStream in(text);
  CsvTable table;
  int lineNumber = 0;
  while (!in.atEnd()) {
    const QString line = in.readLine().trimmed();
    ++lineNumber;
    if (line.isEmpty()) {
      continue;
    }
    const QStringList cells = line.split(',');
    if (table.header.isEmpty()) {
      for (const QString& cell : cells) {
        table.header << cell.trimmed();
      }
      if (table.header.mid(0, requiredColumns.size()) != requiredColumns) {
        return Error{where + " must have the header '" + requiredColumns.join(',').toStdString() +
                     "', found '" + line.toStdString() + "'"};
      }
      continue;
    }
    if (cells.size() != table.header.size()) {
      return Error{where + " line " + std::to_string(lineNumber) + " has " + std::to_string(cells.size()) +
                   " cells, the header has " + std::to_string(table.header.size())};
    }
    std::vector<double> row;
    row.reserve(static_cast<size_t>(cells.size()));
    for (int c = 0; c < cells.size(); ++c) {
      bool ok = false;
      const double v = cells[c].trimmed().toDouble(&ok);
      if (!ok || !std::isfinite(v)) {
        return Error{where + " line " + std::to_string(lineNumber) + " column '" +
                     table.header[c].toStdString() + "': '" + cells[c].trimmed().toStdString() +
                     "' is not a finite number"};
      }
      row.push_back(v);
    }
    table.rows.push_back(std::move(row));
  }
  if (table.header.isEmpty()) {
    return Error{where + " is empty"};
  }
  return table;
}

}  // namespace reachstim::cli
