#pragma once
// A numeric CSV table with a header row, as the engineers' files use (poses.csv, step_response.csv).
// RFC 4180 quoting is not needed for numeric files; a quoted or non-numeric cell is an error.

#include "engine/common/result.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <vector>

namespace reachstim::cli {

struct CsvTable {
  QStringList header;
  std::vector<std::vector<double>> rows;  // one vector per data row, header order

  // Index of a column, -1 when absent.
  int column(const QString& name) const { return static_cast<int>(header.indexOf(name)); }
  std::vector<double> columnValues(int column) const;
};

// Reads a numeric CSV file whose header starts with `requiredColumns` (in that order; more columns may
// follow). Errors name the file, the line and the cell. Empty lines are skipped.
Result<CsvTable> readNumericCsv(const QString& path, const QStringList& requiredColumns);
// The same for text already read; `source` names it in the errors.
Result<CsvTable> parseNumericCsv(const QByteArray& text, const QString& source,
                                 const QStringList& requiredColumns);

}  // namespace reachstim::cli
