#pragma once
// One patient's progress over sessions, three stacked plots with the sessions' dates on the x axis:
//   1. positioning error (cm) via exoskeleton and via tracker;
//   2. task time (s);
//   3. stimulation needed: mean charge in percent of the calibrated range (the fatigue / conditioning
//      indicator, app/reports/patient_progress.h).
// The view only shows the points it is given (a missing figure, NaN, is left out of its curve); the
// figures are computed in app/reports and loaded by app/gui/progress_panel.
//
// Threading: GUI thread only, every method.

#include <QDate>
#include <QString>
#include <QVector>
#include <QWidget>
#include <QtNumeric>

class QCustomPlot;
class QLabel;

namespace reachstim::plots {

// One session as the view shows it.
struct ProgressPoint {
  QDate date;
  double exo_error_cm = qQNaN();
  double tracker_error_cm = qQNaN();
  double task_time_s = qQNaN();
  double stimulation_percent = qQNaN();
};

class ProgressView : public QWidget {
  Q_OBJECT
 public:
  // GUI thread.
  explicit ProgressView(QWidget* parent = nullptr);

  // GUI thread. The title line names the patient.
  void setPatientCode(const QString& code);
  // GUI thread. Replaces every curve with these sessions (oldest first) and replots.
  void setProgress(const QVector<ProgressPoint>& points);

  // GUI thread. For tests and embedding.
  QCustomPlot* errorPlot() const { return plots_[0]; }
  QCustomPlot* timePlot() const { return plots_[1]; }
  QCustomPlot* stimulationPlot() const { return plots_[2]; }
  QString title() const;

  // Any thread. The x key of a session's date (seconds since the epoch, noon UTC).
  static double dateKey(const QDate& date);

 private:
  QLabel* title_ = nullptr;
  QCustomPlot* plots_[3] = {};
};

}  // namespace reachstim::plots
