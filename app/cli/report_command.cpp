// reachstim-cli report --db FILE --session ID|last --out FILE.pdf
// The PDF session report (app/reports/session_report_pdf.h): patient code, calibration summary, the
// trials table and, per trial, the movements table and plots of the joint angles and pulse charges.
// "last" is the newest session that holds a trial. The database is opened read-only and never changed.
// JSON on stdout (session, patient, trials, pages, bytes); bad input: one line on stderr, exit code 2.
#include "app/cli/cli_output.h"
#include "app/cli/command_options.h"
#include "app/cli/stored_database.h"
#include "app/reports/session_report_pdf.h"
#include "app/storage/store_location.h"

#include <QCoreApplication>
#include <QFileInfo>

#include <algorithm>

namespace reachstim::cli {

namespace {

Result<std::int64_t> sessionId(storage::SqlTrialStore& store, const QString& text) {
  if (text == "last") {
    auto trials = store.trials();
    if (!trials) {
      return Error{trials.error()};
    }
    std::int64_t newest = 0;
    for (const storage::TrialInfo& t : *trials) {
      newest = std::max(newest, t.session_id);
    }
    if (newest == 0) {
      return Error{"no session with a trial in '" + storage::displayLocation(store.path()).toStdString() +
                   "'"};
    }
    return newest;
  }
  bool ok = false;
  const qlonglong id = text.toLongLong(&ok);
  if (!ok || id <= 0) {
    return Error{"--session must be 'last' or an id (a positive whole number), not '" + text.toStdString() +
                 "'"};
  }
  return static_cast<std::int64_t>(id);
}

}  // namespace

int runReportCommand(CommandOptions& args) {
  const QString& command = args.command();
  args.addOption("db", "FILE", QCoreApplication::translate("Cli", "the database file, opened read-only"));
  args.addOption(
      "session", "ID|last",
      QCoreApplication::translate("Cli", "the session's id, or the newest session that holds a trial"));
  args.addOption("out", "FILE.pdf", QCoreApplication::translate("Cli", "the PDF file to write"));
  if (auto exit = args.parse()) {
    return *exit;
  }
  auto db = args.required("db");
  auto session = args.required("session");
  auto out = args.required("out");
  if (!db || !session || !out) {
    return fail(command, !db ? db.error() : !session ? session.error() : out.error());
  }
  if (isDatabaseFile(*out, *db)) {
    return fail(command, "--out must not be the database file");
  }
  if (QFileInfo(*out).isDir()) {
    return fail(command, "--out '" + out->toStdString() + "' is a folder; give the PDF file's name");
  }
  auto store = openDatabaseForReading(*db);
  if (!store) {
    return fail(command, store.error());
  }
  auto id = sessionId(**store, *session);
  if (!id) {
    return fail(command, id.error());
  }
  auto report = reports::loadSessionReport(**store, *id);
  if (!report) {
    return fail(command, report.error());
  }
  auto pages = reports::writeSessionPdf(*report, *out);
  if (!pages) {
    return fail(command, pages.error());
  }
  QJsonObject json;
  json["db"] = storage::absoluteLocation(*db);
  json["session_id"] = static_cast<qint64>(*id);
  json["date"] = report->session.date.toString(Qt::ISODate);
  json["patient_code"] = report->patient.code;
  json["trials"] = static_cast<qint64>(report->trials.size());
  json["pages"] = *pages;
  json["out"] = QFileInfo(*out).absoluteFilePath();
  json["bytes"] = QFileInfo(*out).size();
  return printJson(json);
}

}  // namespace reachstim::cli
