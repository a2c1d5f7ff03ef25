// reachstim-cli track --replay DIR --out FILE.csv
// The colour markers of a recorded RGB-D sequence (docs/CAMERA_TRACKER.md "Replay folders"), one row per
// frame and marker: frame,time_s,marker,valid,x_k,y_k,z_k (m, the camera frame: x right, y down,
// z forward; the position empty when valid is 0).
#include "app/cli/cli_output.h"
#include "app/cli/command_options.h"
#include "devices/camera/replay_tracking.h"

#include <QCoreApplication>
#include <QFile>

#include <cstdio>

namespace reachstim::cli {

int runTrackCommand(CommandOptions& args) {
  const QString& command = args.command();
  args.addOption("replay", "DIR",
                 QCoreApplication::translate(
                     "Cli", "the recorded folder: intrinsics.json, markers.json, frames.csv and its PNGs"));
  args.addOption("out", "FILE.csv",
                 QCoreApplication::translate("Cli", "the marker positions, one row per frame and marker"));
  if (auto exit = args.parse()) {
    return *exit;
  }
  auto dir = args.required("replay");
  auto out = args.required("out");
  if (!dir || !out) {
    return fail(command, !dir ? dir.error() : out.error());
  }
  auto folder = camera::ReplayFolder::open(dir->toStdString());
  if (!folder) {
    return fail(command, folder.error());
  }
  QByteArray csv = "frame,time_s,marker,valid,x_k,y_k,z_k\n";
  int rows = 0;
  int valid = 0;
  auto tracked = camera::trackReplay(*folder, [&](const camera::FrameObservations& seen) {
    for (std::size_t m = 0; m < seen.markers.size(); ++m) {
      const camera::MarkerObservation& o = seen.markers[m];
      char row[200];
      const int n =
          o.valid ? std::snprintf(row, sizeof row, "%lld,%.4f,%s,1,%.5f,%.5f,%.5f\n",
                                  static_cast<long long>(seen.frame), seen.time_s,
                                  folder->setup().markers[m].name.c_str(), o.position_k.x(), o.position_k.y(),
                                  o.position_k.z())
                  : std::snprintf(row, sizeof row, "%lld,%.4f,%s,0,,,\n", static_cast<long long>(seen.frame),
                                  seen.time_s, folder->setup().markers[m].name.c_str());
      csv.append(row, n);
      ++rows;
      valid += o.valid ? 1 : 0;
    }
  });
  if (!tracked) {
    return fail(command, tracked.error());
  }
  QFile file(*out);
  if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate) || file.write(csv) != csv.size()) {
    return fail(command,
                out->toStdString() + ": cannot be written (" + file.errorString().toStdString() + ")");
  }
  return printJson({{"frames", static_cast<int>(folder->entries().size())},
                    {"rows", rows},
                    {"valid", valid},
                    {"out", *out}});
}

}  // namespace reachstim::cli
