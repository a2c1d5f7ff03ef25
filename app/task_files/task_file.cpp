#include "app/task_files/task_file.h"

#include "engine/tasks/task_validation.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <QSet>

#include <numbers>

namespace reachstim::task_files {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

// Parsing stops at the first problem; `where` is "" for the top level or "steps[3]: ".
struct Parser {
  QString source;
  std::optional<std::string> error;

  void fail(const QString& where, const QString& what) {
    if (!error) {
      error = (source + ": " + where + what).toStdString();
    }
  }

  bool onlyKeys(const QJsonObject& o, const QSet<QString>& allowed, const QString& where) {
    for (auto it = o.begin(); it != o.end(); ++it) {
      if (!allowed.contains(it.key())) {
        QStringList sorted(allowed.begin(), allowed.end());
        sorted.sort();
        fail(where, QString("unknown key '%1' (allowed: %2)").arg(it.key(), sorted.join(", ")));
        return false;
      }
    }
    return true;
  }

  std::string requiredString(const QJsonObject& o, const QString& key, const QString& where) {
    const QJsonValue v = o.value(key);
    if (!v.isString()) {
      fail(where, v.isUndefined() ? QString("missing \"%1\"").arg(key)
                                  : QString("\"%1\" must be a string").arg(key));
      return {};
    }
    return v.toString().toStdString();
  }

  std::string optionalString(const QJsonObject& o, const QString& key, const QString& where) {
    return o.contains(key) ? requiredString(o, key, where) : std::string();
  }

  double requiredNumber(const QJsonObject& o, const QString& key, const QString& where) {
    const QJsonValue v = o.value(key);
    if (!v.isDouble()) {
      fail(where, QString("\"%1\" must be a number").arg(key));
      return 0.0;
    }
    return v.toDouble();
  }

  Eigen::Vector3d offset(const QJsonObject& o, const QString& where) {
    if (!o.contains("offset_m")) {
      return Eigen::Vector3d::Zero();
    }
    const QJsonArray a = o.value("offset_m").toArray();
    if (!o.value("offset_m").isArray() || a.size() != 3 || !a[0].isDouble() || !a[1].isDouble() ||
        !a[2].isDouble()) {
      fail(where, "\"offset_m\" must be [x, y, z] in metres");
      return Eigen::Vector3d::Zero();
    }
    return Eigen::Vector3d(a[0].toDouble(), a[1].toDouble(), a[2].toDouble());
  }

  tasks::MoveTarget target(const QJsonObject& step, const QString& where) {
    if (!step.value("target").isObject()) {
      fail(where, step.contains("target") ? "\"target\" must be an object" : "missing \"target\"");
      return {};
    }
    const QJsonObject t = step.value("target").toObject();
    const QStringList kinds{"object", "pose", "relative_to", "shoulder_by_deg", "elbow_by_deg"};
    QStringList present;
    for (const QString& k : kinds) {
      if (t.contains(k)) {
        present << k;
      }
    }
    if (present.size() != 1) {
      fail(where, "\"target\" needs exactly one of " + kinds.join(", ") +
                      (present.isEmpty() ? QString() : " (has " + present.join(", ") + ")"));
      return {};
    }
    const QString kind = present.front();
    const bool positional = kind == "object" || kind == "relative_to";
    QSet<QString> allowed{kind, "comment"};
    if (positional) {
      allowed.insert("offset_m");
    }
    if (!onlyKeys(t, allowed, where + "target: ")) {
      return {};
    }
    if (kind == "object") {
      return tasks::MoveTarget::object(requiredString(t, kind, where + "target: "), offset(t, where + "target: "));
    }
    if (kind == "relative_to") {
      return tasks::MoveTarget::relativeTo(requiredString(t, kind, where + "target: "),
                                    offset(t, where + "target: "));
    }
    if (kind == "pose") {
      return tasks::MoveTarget::pose(requiredString(t, kind, where + "target: "));
    }
    const double delta = requiredNumber(t, kind, where + "target: ") * kRadPerDeg;
    return kind == "shoulder_by_deg" ? tasks::MoveTarget::shoulderBy(delta) : tasks::MoveTarget::elbowBy(delta);
  }

  tasks::TaskStep step(const QJsonValue& value, const QString& where) {
    if (!value.isObject()) {
      fail(where, "a step must be an object");
      return {};
    }
    const QJsonObject s = value.toObject();
    const std::string kind = requiredString(s, "kind", where);
    if (error) {
      return {};
    }
    if (kind == "move") {
      if (!onlyKeys(s, {"kind", "movement", "target", "comment"}, where)) {
        return {};
      }
      std::string movement = requiredString(s, "movement", where);
      return tasks::TaskStep::move(std::move(movement), target(s, where));
    }
    if (kind == "hand") {
      if (!onlyKeys(s, {"kind", "action", "text", "comment"}, where)) {
        return {};
      }
      const std::string action = requiredString(s, "action", where);
      if (!error && action != "open" && action != "close") {
        fail(where, QString("unknown hand action '%1' (expected open or close)").arg(action.c_str()));
      }
      return tasks::TaskStep::handAction(action == "open" ? tasks::HandAction::Open : tasks::HandAction::Close,
                                  optionalString(s, "text", where));
    }
    if (kind == "confirm") {
      if (!onlyKeys(s, {"kind", "text", "stop_goes_to", "comment"}, where)) {
        return {};
      }
      std::string text = requiredString(s, "text", where);
      return tasks::TaskStep::confirm(std::move(text), optionalString(s, "stop_goes_to", where));
    }
    fail(where, QString("unknown step kind '%1' (expected move, hand or confirm)").arg(kind.c_str()));
    return {};
  }

  tasks::TaskDefinition task(const QJsonObject& root) {
    tasks::TaskDefinition t;
    if (!onlyKeys(root, {"format", "version", "name", "title", "comment", "steps"}, {})) {
      return t;
    }
    if (requiredString(root, "format", {}) != kTaskFileFormat && !error) {
      fail({}, QString("\"format\" must be \"%1\"").arg(kTaskFileFormat));
    }
    if (!error &&
        (!root.value("version").isDouble() || root.value("version").toDouble() != kTaskFileVersion)) {
      fail({}, QString("\"version\" must be %1").arg(kTaskFileVersion));
    }
    t.name = requiredString(root, "name", {});
    t.title = optionalString(root, "title", {});
    if (!root.value("steps").isArray()) {
      fail({}, root.contains("steps") ? "\"steps\" must be an array" : "missing \"steps\"");
      return t;
    }
    const QJsonArray steps = root.value("steps").toArray();
    for (qsizetype i = 0; i < steps.size() && !error; ++i) {
      t.steps.push_back(step(steps[i], QString("steps[%1]: ").arg(i)));
    }
    return t;
  }
};

// 1-based line and column of a byte offset, for JSON syntax errors.
QString lineAndColumn(const QByteArray& text, int offset) {
  int line = 1;
  int column = 1;
  for (int i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return QString("line %1, column %2").arg(line).arg(column);
}

}  // namespace

Result<tasks::TaskDefinition> parseTaskJson(const QByteArray& json, const QString& source) {
  QJsonParseError parseError;
  const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
  if (parseError.error != QJsonParseError::NoError) {
    return Error{(source + ": " + lineAndColumn(json, parseError.offset) + ": " + parseError.errorString())
                     .toStdString()};
  }
  if (!doc.isObject()) {
    return Error{(source + ": the top level must be a JSON object").toStdString()};
  }
  Parser parser{source, std::nullopt};
  tasks::TaskDefinition task = parser.task(doc.object());
  if (parser.error) {
    return Error{*parser.error};
  }
  const Result<tasks::Valid> valid = tasks::validate(task);
  if (!valid) {
    return Error{source.toStdString() + ": " + valid.error()};
  }
  return task;
}

Result<tasks::TaskDefinition> loadTaskFile(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) {
    return Error{(path + ": cannot open: " + file.errorString()).toStdString()};
  }
  return parseTaskJson(file.readAll(), path);
}

}  // namespace reachstim::task_files
