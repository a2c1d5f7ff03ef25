// reachstim-cli calibrate --poses POSES.csv
// The 9-parameter kinematic calibration (Klauer et al. 2014, section 2.4.1) from a CSV with the header
// theta_u,phi_u,theta_f,x_k,y_k,z_k (rad, and the tracker's hand position in m), one pose per row.
#include "app/bedside/files/kinematics_json.h"
#include "app/cli/cli_output.h"
#include "app/cli/command_options.h"
#include "app/cli/csv_table.h"
#include "engine/kinematics/pose_calibration.h"

#include <QCoreApplication>

namespace reachstim::cli {

int runCalibrateCommand(CommandOptions& args) {
  const QString& command = args.command();
  args.addOption(
      "poses", "POSES.csv",
      QCoreApplication::translate(
          "Cli", "poses, header theta_u,phi_u,theta_f,x_k,y_k,z_k (rad; tracker's hand position, m)"));
  if (auto exit = args.parse()) {
    return *exit;
  }
  auto path = args.required("poses");
  if (!path) {
    return fail(command, path.error());
  }
  auto table = readNumericCsv(*path, {"theta_u", "phi_u", "theta_f", "x_k", "y_k", "z_k"});
  if (!table) {
    return fail(command, table.error());
  }
  std::vector<CalibrationPose> poses;
  poses.reserve(table->rows.size());
  for (const auto& row : table->rows) {
    poses.push_back({{row[0], row[1], row[2]}, {row[3], row[4], row[5]}});
  }
  auto result = calibrateKinematics(poses);
  if (!result) {
    return fail(command, "'" + path->toStdString() + "': " + result.error());
  }
  return printJson(bedside::kinematicsToJson(*result));
}

}  // namespace reachstim::cli
