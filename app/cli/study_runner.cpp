#include "app/cli/study_runner.h"

#include "app/reports/study_tables.h"
#include "engine/trials/trial_success.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>

#include <cstdio>

namespace reachstim::cli {

namespace {

// A failed subject's folder: only summary.json, saying why (the trial files would be empty).
Result<QJsonObject> writeFailedSubject(const QString& dir, const QString& subject, const QString& why) {
  const QJsonObject summary{{"subject", subject}, {"error", why}};
  QFile file(QDir(dir).filePath("summary.json"));
  if (!QDir().mkpath(dir) || !file.open(QIODevice::WriteOnly | QIODevice::Truncate) ||
      file.write(QJsonDocument(summary).toJson(QJsonDocument::Indented)) < 0 || !file.flush()) {
    return Error{"cannot write '" + file.fileName().toStdString() + "': " + file.errorString().toStdString()};
  }
  return summary;
}

}  // namespace

Result<StudyResult> runStudy(const std::vector<sim::SubjectParams>& cohort, const tasks::TaskDefinition& task,
                             const TrialRunOptions& options, const QString& dir) {
  StudyResult result;
  std::vector<reports::SubjectStudy> study;
  for (const auto& subject : cohort) {
    const QString name = QString::fromStdString(subject.name);
    const QString folder = QDir(dir).filePath(name);
    auto run = runSubject(subject, task, options);
    const QString why = run ? QString() : QString::fromStdString(run.error());
    if (!run) {
      std::fprintf(stderr, "reachstim-cli study: %s (left out of the means)\n", run.error().c_str());
      std::fflush(stderr);
      ++result.failed;
    }
    auto summary = run ? writeTrialDirectory(folder, *run) : writeFailedSubject(folder, name, why);
    study.push_back(run ? reports::SubjectStudy{name, run->setup.kinematics.rms_m, std::move(run->trials), {}}
                        : reports::SubjectStudy{name, 0.0, {}, why});
    if (!summary) {
      return Error{summary.error()};
    }
    result.subjects.append(*summary);
  }
  int trialCount = 0;
  int succeeded = 0;
  for (const auto& s : study) {
    trialCount += static_cast<int>(s.trials.size());
    succeeded += trials::countTaskSuccesses(s.trials);
  }
  result.task_success_fraction = trialCount > 0 ? static_cast<double>(succeeded) / trialCount : 0.0;
  QString error;
  if (!reports::writeStudyTables(dir, study, options.slip_correction, options.controller,
                                 options.tracker_correction,
                                 poseLoadingOf(options) == setup::PoseLoading::RestingInShells, &error)) {
    return Error{error.toStdString()};
  }
  return result;
}

}  // namespace reachstim::cli
