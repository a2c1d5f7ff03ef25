// The numeric CSV inputs of reachstim-cli (calibrate --poses, identify --step). Property: a table that
// reads has the required columns first, rows as wide as the header, and only finite numbers.
#include "app/cli/csv_table.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const QStringList required{"charge_uC", "theta_u_rad"};
  auto table = reachstim::cli::parseNumericCsv(
      QByteArray(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size)), "fuzz.csv", required);
  if (!table) {
    return 0;
  }
  if (table->header.mid(0, required.size()) != required) {
    std::abort();
  }
  for (const auto& row : table->rows) {
    if (row.size() != static_cast<std::size_t>(table->header.size())) {
      std::abort();
    }
    for (double v : row) {
      if (!std::isfinite(v)) {
        std::abort();
      }
    }
  }
  return 0;
}
