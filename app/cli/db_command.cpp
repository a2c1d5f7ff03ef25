// reachstim-cli db check --db FILE
// The schema version and PRAGMA integrity_check of a ReachStim database, as JSON, without changing the
// file (it is opened read-only). Exit code 0 when the file is sound and current, 1 when it is damaged,
// foreign or needs attention (the JSON says why), 2 for bad input (missing option, no such file).
#include "app/cli/cli_output.h"
#include "app/cli/command_options.h"
#include "app/storage/schema.h"
#include "app/storage/sql_trial_store.h"
#include "app/storage/store_location.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QJsonArray>

namespace reachstim::cli {

namespace {

constexpr int kExitCheckFailed = 1;

int check(const QString& path) {
  QJsonObject json;
  json["db"] = storage::absoluteLocation(path);
  json["latest_schema_version"] = storage::kLatestSchemaVersion;
  storage::OpenOptions options;
  options.mode = storage::OpenMode::ReadOnly;
  auto store = storage::SqlTrialStore::open(path, options);
  if (!store) {
    json["ok"] = false;
    json["schema_version"] = QJsonValue();
    json["integrity"] = QJsonValue();
    json["error"] = QString::fromStdString(store.error());
    printJson(json);
    return kExitCheckFailed;
  }
  const int version = (*store)->schemaVersion();
  json["schema_version"] = version;
  auto problems = (*store)->integrityCheck();
  const bool sound = problems && problems->size() == 1 && problems->first() == "ok";
  if (!problems) {
    json["integrity"] = QString::fromStdString(problems.error());
  } else {
    json["integrity"] = sound ? QJsonValue("ok") : QJsonValue(QJsonArray::fromStringList(*problems));
  }
  if (sound && version == storage::kLatestSchemaVersion) {
    if (auto trials = (*store)->trials()) {
      int running = 0;
      for (const auto& t : *trials) {
        running += t.running ? 1 : 0;
      }
      json["trials"] = static_cast<qint64>(trials->size());
      json["running_trials"] = running;  // recording now, or left by a killed process (fixed at next open)
    }
  }
  if (version < storage::kLatestSchemaVersion) {
    json["note"] = "older schema: the next read-write open upgrades it";
  } else if (version > storage::kLatestSchemaVersion) {
    json["note"] = "written by a newer ReachStim";
  }
  json["ok"] = sound && version == storage::kLatestSchemaVersion;
  printJson(json);
  return json["ok"].toBool() ? kExitOk : kExitCheckFailed;
}

}  // namespace

int runDbCommand(CommandOptions& args) {
  const QString& command = args.command();
  args.addPositional("check",
                     QCoreApplication::translate("Cli", "the action: check the file (the only one)"));
  args.addOption("db", "FILE", QCoreApplication::translate("Cli", "the database file, opened read-only"));
  if (auto exit = args.parse()) {
    return *exit;
  }
  if (args.positional() != QStringList{"check"}) {
    return fail(command, "usage: db check --db FILE");
  }
  auto db = args.required("db");
  if (!db) {
    return fail(command, db.error());
  }
  if (!storage::mayExist(*db)) {
    return fail(command, "no database at '" + db->toStdString() + "'");
  }
  return check(*db);
}

}  // namespace reachstim::cli
