#include "app/reports/study_outcome_tables.h"

#include "engine/trials/lock_metrics.h"
#include "engine/trials/trial_success.h"

#include <cmath>

namespace reachstim::reports {

namespace {

struct Outcome {
  QString who;
  bool ran = true;  // false: the subject could not be set up or run (a "not run" row in tables.md only)
  int trials = 0;
  int succeeded = 0;
  std::array<trials::LockSummary, kJointCount> locks{};
  int movements = 0;
  int movements_within = 0;  // within 3 cm via the tracker (the per-movement half of the rule)
};

// One entry per subject, then "all" over the trials of those that ran.
std::vector<Outcome> outcomes(const std::vector<SubjectStudy>& subjects) {
  std::vector<Outcome> rows;
  trials::LockCollector pooled;
  Outcome all{"all", true};
  for (const auto& s : subjects) {
    rows.push_back(Outcome{s.subject, s.failure.isEmpty(), static_cast<int>(s.trials.size()),
                           trials::countTaskSuccesses(s.trials), trials::summarizeLocks(s.trials)});
    for (const auto& t : s.trials) {
      pooled.add(t);
      rows.back().movements += static_cast<int>(t.movements.size());
      rows.back().movements_within +=
          static_cast<int>(t.movements.size()) - trials::judgeTaskSuccess(t).failing_movements;
    }
    all.trials += rows.back().trials;
    all.succeeded += rows.back().succeeded;
    all.movements += rows.back().movements;
    all.movements_within += rows.back().movements_within;
  }
  all.locks = pooled.summary();
  rows.push_back(all);
  return rows;
}

double fraction(const Outcome& o) {
  return o.trials > 0 ? static_cast<double>(o.succeeded) / o.trials : std::nan("");
}

QString pair(double median, double p95) {
  return std::isfinite(median) ? QString("%1 / %2").arg(median, 0, 'f', 1).arg(p95, 0, 'f', 1) : "-";
}

}  // namespace

void writeOutcomeTablesMarkdown(QTextStream& out, const std::vector<SubjectStudy>& subjects) {
  const std::vector<Outcome> rows = outcomes(subjects);
  out << "\n## Task success (beyond the paper)\n\n"
      << "A trial succeeds when it completes and every movement ends within 3 cm of its target via the "
      << "tracker; a movement without a valid tracker reading counts as beyond 3 cm. Goal: >= 95 % of the "
      << "trials. (The paper's neighbours scored differently: MUNDUS by observers, 0-2 per sub-action; "
      << "Cleveland's FES arm succeeded in 11 of 12 drinking attempts.)\n\n"
      << "| subject | trials succeeded | task success | movements within 3 cm via the tracker |\n"
      << "|---|---|---|---|\n";
  for (const auto& o : rows) {
    const bool all = &o == &rows.back();
    if (!o.ran) {
      out << "| " << o.who << " | not run | - | - |\n";
      continue;
    }
    const QString share =
        std::isfinite(fraction(o)) ? QString::number(100.0 * fraction(o), 'f', 0) + " %" : "-";
    out << "| " << (all ? "**all**" : o.who) << " | " << o.succeeded << " / " << o.trials << " | "
        << (all ? "**" + share + "**" : share) << " | " << o.movements_within << " / " << o.movements
        << " |\n";
  }
  out << "\n## Joints at the brake lock (beyond the paper): median / p95 over the movements\n\n"
      << "Speed at lock: the joint's speed over the sample period before its brake locked [deg/s]. Slide "
      << "after lock: the largest distance the joint moved from there until the movement ended or the "
      << "brake was released again [deg], absolute. Both include the encoder's noise: two samples of a "
      << "locked joint at rest differ by 0.2 deg (median) to 0.5 deg (p95), 5-12.5 deg/s of apparent speed."
      << "\n\n"
      << "| subject";
  for (Joint j : kAllJoints) {
    const QString n = QString::fromUtf8(name(j).data());
    out << " | " << n << " speed at lock | " << n << " slide after lock";
  }
  out << " |\n|---|---|---|---|---|---|---|\n";
  for (const auto& o : rows) {
    out << "| " << (&o == &rows.back() ? "**all**" : o.who);
    for (const auto& l : o.locks) {
      out << " | " << pair(l.speed_median_deg_s, l.speed_p95_deg_s) << " | "
          << pair(l.slide_median_deg, l.slide_p95_deg);
    }
    out << " |\n";
  }
}

void writeOutcomeTablesCsv(CsvWriter& csv, const std::vector<SubjectStudy>& subjects) {
  for (const auto& o : outcomes(subjects)) {
    if (!o.ran) {
      continue;  // its one "failed" row of tables.csv says why
    }
    csv.writeRow({"success", o.who, "trials", QString::number(o.trials), ""});
    csv.writeRow({"success", o.who, "trials_succeeded", QString::number(o.succeeded), ""});
    csv.writeRow({"success", o.who, "task_success_fraction", CsvWriter::number(fraction(o), 4), ""});
    csv.writeRow({"success", o.who, "movements", QString::number(o.movements), ""});
    csv.writeRow({"success", o.who, "movements_within_3cm", QString::number(o.movements_within), ""});
    for (Joint j : kAllJoints) {
      const QString n = QString::fromUtf8(name(j).data());
      const trials::LockSummary& l = o.locks[index(j)];
      const std::pair<const char*, double> figures[] = {{"_speed_at_lock_median_deg_s", l.speed_median_deg_s},
                                                        {"_speed_at_lock_p95_deg_s", l.speed_p95_deg_s},
                                                        {"_slide_after_lock_median_deg", l.slide_median_deg},
                                                        {"_slide_after_lock_p95_deg", l.slide_p95_deg}};
      csv.writeRow({"lock", o.who, n + "_locks", QString::number(l.count), ""});
      for (const auto& [figure, value] : figures) {
        csv.writeRow({"lock", o.who, n + figure, CsvWriter::number(value, 3), ""});
      }
    }
  }
}

}  // namespace reachstim::reports
