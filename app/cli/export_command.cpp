// reachstim-cli export --db FILE (--trial last|ID | --session ID) --out DIR
// A recorded trial as the files `trial --out` writes (movements.csv, timeseries.csv, events.csv, same
// headers and values) plus trial.json with its ids and outcome; trial.json's content goes to stdout.
// With --session, all trials of the session in the same three files, plus session.json.
// The file is opened read-write when it may be written (so a trial whose recorder died reads as
// interrupted and an old schema is upgraded, as the app does at start), read-only otherwise.
#include "app/cli/cli_output.h"
#include "app/cli/command_options.h"
#include "app/reports/session_export.h"
#include "app/reports/trial_export.h"
#include "app/storage/database_file.h"
#include "app/storage/schema.h"
#include "app/storage/sql_trial_store.h"
#include "app/storage/store_location.h"

#include <QCoreApplication>
#include <QFileInfo>

namespace reachstim::cli {

namespace {

Result<std::int64_t> idFrom(const QString& option, const QString& text) {
  bool ok = false;
  const qlonglong id = text.toLongLong(&ok);
  if (!ok || id <= 0) {
    return Error{"--" + option.toStdString() + " must be " + (option == "trial" ? "'last' or " : "") +
                 "an id (a positive whole number), not '" + text.toStdString() + "'"};
  }
  return static_cast<std::int64_t>(id);
}

}  // namespace

int runExportCommand(CommandOptions& args) {
  const QString& command = args.command();
  args.addOption("db", "FILE", QCoreApplication::translate("Cli", "the database file"));
  args.addOption("trial", "last|ID",
                 QCoreApplication::translate("Cli", "the trial to export: the newest, or its id"));
  args.addOption("session", "ID",
                 QCoreApplication::translate("Cli", "instead of --trial: all trials of this session"));
  args.addOption("out", "DIR", QCoreApplication::translate("Cli", "folder for the report files"));
  if (auto exit = args.parse()) {
    return *exit;
  }
  if (args.has("trial") == args.has("session")) {
    return fail(command, "give either --trial last|ID or --session ID");
  }
  const bool wholeSession = args.has("session");
  auto db = args.required("db");
  auto out = args.required("out");
  if (!db || !out) {
    return fail(command, !db ? db.error() : out.error());
  }
  const QString which = args.value(wholeSession ? "session" : "trial");
  auto requested = which == "last" && !wholeSession ? Result<std::int64_t>(0)
                                                    : idFrom(wholeSession ? "session" : "trial", which);
  if (!requested) {
    return fail(command, requested.error());
  }
  if (!storage::mayExist(*db)) {
    return fail(command, "no database at '" + db->toStdString() + "'");
  }
  storage::OpenOptions options;
  options.mode = storage::mayWrite(*db) ? storage::OpenMode::ReadWrite : storage::OpenMode::ReadOnly;
  auto store = storage::SqlTrialStore::open(*db, options);
  if (!store) {
    return fail(command, store.error());
  }
  if ((*store)->schemaVersion() < storage::kLatestSchemaVersion) {
    return fail(command, "'" + db->toStdString() + "' has the old schema version " +
                             std::to_string((*store)->schemaVersion()) +
                             " and is read-only; open it once read-write to upgrade");
  }
  auto id = *requested > 0 || wholeSession ? Result<std::int64_t>(*requested) : (*store)->lastTrialId();
  if (!id) {
    return fail(command, id.error());
  }
  auto exported =
      wholeSession ? reports::exportSession(**store, *id, *out) : reports::exportTrial(**store, *id, *out);
  if (!exported) {
    return fail(command, exported.error());
  }
  QJsonObject json = *exported;
  json["db"] = storage::absoluteLocation(*db);
  json["out"] = QFileInfo(*out).absoluteFilePath();
  return printJson(json);
}

}  // namespace reachstim::cli
