// reachstim-cli export --db FILE --trial last|ID --out DIR
// A recorded trial as the files `trial --out` writes (movements.csv, timeseries.csv, events.csv, same
// headers and values) plus trial.json with its ids and outcome; trial.json's content goes to stdout.
// The file is opened read-write when it may be written (so a trial whose recorder died reads as
// interrupted and an old schema is upgraded, as the app does at start), read-only otherwise.
#include "app/cli/cli_args.h"
#include "app/cli/cli_output.h"
#include "app/storage/database_file.h"
#include "app/storage/schema.h"
#include "app/storage/sqlite_trial_store.h"
#include "app/storage/trial_export.h"

#include <QFileInfo>

namespace reachstim::cli {

namespace {

Result<std::int64_t> trialIdFrom(const QString& text, storage::SqliteTrialStore& store) {
  if (text == "last") {
    return store.lastTrialId();
  }
  bool ok = false;
  const qlonglong id = text.toLongLong(&ok);
  if (!ok || id <= 0) {
    return Error{"--trial must be 'last' or a trial id (a positive whole number), not '" +
                 text.toStdString() + "'"};
  }
  return static_cast<std::int64_t>(id);
}

}  // namespace

int runExportCommand(const QStringList& arguments) {
  const QString command = "export";
  auto args = CliArgs::parse(arguments);
  if (!args) {
    return fail(command, args.error());
  }
  if (const QStringList unknown = args->unknown({"db", "trial", "out"}); !unknown.isEmpty()) {
    return fail(command, "unknown option " + unknown.join(", ").toStdString());
  }
  auto db = args->required("db");
  auto trial = args->required("trial");
  auto out = args->required("out");
  if (!db || !trial || !out) {
    return fail(command, !db ? db.error() : !trial ? trial.error() : out.error());
  }
  if (!QFileInfo(*db).isFile()) {
    return fail(command, "no database at '" + db->toStdString() + "'");
  }
  storage::OpenOptions options;
  options.mode = storage::checkWritable(*db) ? storage::OpenMode::ReadWrite : storage::OpenMode::ReadOnly;
  auto store = storage::SqliteTrialStore::open(*db, options);
  if (!store) {
    return fail(command, store.error());
  }
  if ((*store)->schemaVersion() < storage::kLatestSchemaVersion) {
    return fail(command, "'" + db->toStdString() + "' has the old schema version " +
                             std::to_string((*store)->schemaVersion()) +
                             " and is read-only; open it once read-write to upgrade");
  }
  auto id = trialIdFrom(*trial, **store);
  if (!id) {
    return fail(command, id.error());
  }
  auto exported = storage::exportTrial(**store, *id, *out);
  if (!exported) {
    return fail(command, exported.error());
  }
  QJsonObject json = *exported;
  json["db"] = QFileInfo(*db).absoluteFilePath();
  json["out"] = QFileInfo(*out).absoluteFilePath();
  return printJson(json);
}

}  // namespace reachstim::cli
