#include "app/task_files/task_library.h"

#include "app/task_files/task_file.h"
#include "engine/tasks/task_validation.h"

#include <QDir>
#include <QFileInfo>

namespace reachstim::task_files {
namespace {

Result<tasks::TaskDefinition> expectName(Result<tasks::TaskDefinition> task, const QString& name, const QString& path) {
  if (task.ok() && QString::fromStdString(task->name) != name) {
    return Error{(path + ": \"name\" is '" + QString::fromStdString(task->name) + "', expected '" + name +
                  "' (the file's base name)")
                     .toStdString()};
  }
  return task;
}

}  // namespace

QStringList builtInTaskNames() {
  QStringList names;
  const QFileInfoList files = QDir(kBuiltInTaskDir).entryInfoList({"*.json"}, QDir::Files, QDir::Name);
  for (const QFileInfo& f : files) {
    names << f.completeBaseName();
  }
  return names;
}

Result<tasks::TaskDefinition> loadTaskResource(const QString& name) {
  const QString path = QString(kBuiltInTaskDir) + "/" + name + ".json";
  if (!tasks::isValidName(name.toStdString())) {
    return Error{("'" + name + "' is not a task name (letters, digits, '_' or '-')").toStdString()};
  }
  if (!QFileInfo::exists(path)) {
    return Error{
        ("no built-in task '" + name + "' (have: " + builtInTaskNames().join(", ") + ")").toStdString()};
  }
  return expectName(loadTaskFile(path), name, path);
}

Result<tasks::TaskDefinition> loadTask(const QString& name, const QStringList& overrideDirs) {
  if (!tasks::isValidName(name.toStdString())) {
    return Error{("'" + name + "' is not a task name (letters, digits, '_' or '-')").toStdString()};
  }
  for (const QString& dir : overrideDirs) {
    const QString path = QDir(dir).filePath(name + ".json");
    if (QFileInfo::exists(path)) {
      return expectName(loadTaskFile(path), name, path);
    }
  }
  return loadTaskResource(name);
}

QString taskForGazeTarget(const QString& targetId) {
  const std::string id = targetId.toStdString();
  for (const QString& name : builtInTaskNames()) {
    const auto task = loadTaskResource(name);
    if (!task) {
      continue;  // a broken built-in task is the shipped-task test's business, not the user's
    }
    for (const tasks::TaskStep& step : task->steps) {
      if (step.kind == tasks::StepKind::Move) {
        const bool named = step.target.kind == tasks::TargetKind::Object || step.target.kind == tasks::TargetKind::Pose;
        if (named && step.target.name == id) {
          return name;
        }
        break;  // only the first movement says what the task is about
      }
    }
  }
  return {};
}

}  // namespace reachstim::task_files
