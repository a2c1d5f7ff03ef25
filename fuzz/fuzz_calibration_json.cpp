// calibration.json as `trial --calibration` and the database read it. Property: a file that reads
// is written back and reads again to the same stimulation limits (a limit can never change on the way).
#include "app/bedside/files/calibration_json.h"

#include <QJsonDocument>

#include <cstdint>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const QJsonDocument document =
      QJsonDocument::fromJson(QByteArray(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size)));
  auto setup = reachstim::bedside::calibrationFromJson(document.object());
  if (!setup) {
    return 0;
  }
  auto again = reachstim::bedside::calibrationFromJson(reachstim::bedside::calibrationToJson(*setup));
  if (!again) {
    std::abort();  // what was read must be writable and readable again
  }
  for (reachstim::Muscle m : reachstim::kAllMuscles) {
    const auto& a = reachstim::muscle(setup->stimulation, m);
    const auto& b = reachstim::muscle(again->stimulation, m);
    if (a.max_uC != b.max_uC || a.threshold_uC != b.threshold_uC || !(a.threshold_uC <= a.max_uC)) {
      std::abort();
    }
  }
  return 0;
}
