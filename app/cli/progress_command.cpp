// reachstim-cli progress --db FILE --patient CODE --out DIR
// One patient's progress over sessions (app/reports/patient_progress.h for the definitions): DIR/
// progress.csv (one row per session, units in the header) and DIR/progress.pdf (a sessions table and
// plots of positioning error, task time and stimulation level across sessions). The database is opened
// read-only and never changed. JSON on stdout; bad input: one line on stderr, exit code 2.
#include "app/cli/cli_output.h"
#include "app/cli/command_options.h"
#include "app/cli/stored_database.h"
#include "app/reports/progress_report.h"
#include "app/reports/session_report_pdf.h"
#include "app/storage/store_location.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

namespace reachstim::cli {

int runProgressCommand(CommandOptions& args) {
  const QString& command = args.command();
  args.addOption("db", "FILE", QCoreApplication::translate("Cli", "the database file, opened read-only"));
  args.addOption("patient", "CODE", QCoreApplication::translate("Cli", "the patient's (pseudonymised) code"));
  args.addOption("out", "DIR",
                 QCoreApplication::translate("Cli", "folder for progress.csv and progress.pdf"));
  if (auto exit = args.parse()) {
    return *exit;
  }
  auto db = args.required("db");
  auto patient = args.required("patient");
  auto out = args.required("out");
  if (!db || !patient || !out) {
    return fail(command, !db ? db.error() : !patient ? patient.error() : out.error());
  }
  auto store = openDatabaseForReading(*db);
  if (!store) {
    return fail(command, store.error());
  }
  auto rows = reports::patientProgress(**store, *patient);
  if (!rows) {
    return fail(command, rows.error());
  }
  if (!QDir().mkpath(*out)) {
    return fail(command, "cannot create '" + out->toStdString() + "'");
  }
  const QDir dir(*out);
  const QString csv = dir.filePath("progress.csv");
  const QString pdf = dir.filePath("progress.pdf");
  if (isDatabaseFile(csv, *db) || isDatabaseFile(pdf, *db)) {
    return fail(command, "--out would overwrite the database file");
  }
  if (auto written = reports::writeProgressCsv(csv, *rows); !written) {
    return fail(command, written.error());
  }
  auto pages = reports::writeSessionPdf(reports::progressReportTitle(*patient),
                                        reports::progressReportSections(*patient, *rows), pdf);
  if (!pages) {
    return fail(command, pages.error());
  }
  QJsonObject json;
  json["db"] = storage::absoluteLocation(*db);
  json["patient_code"] = *patient;
  json["sessions"] = static_cast<qint64>(rows->size());
  json["pages"] = *pages;
  json["out"] = QFileInfo(*out).absoluteFilePath();
  json["files"] = QJsonArray{"progress.csv", "progress.pdf"};
  return printJson(json);
}

}  // namespace reachstim::cli
