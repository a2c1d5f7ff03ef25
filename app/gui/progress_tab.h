#pragma once
// The session's fourth step: the current patient's progress over sessions (ProgressPanel: positioning
// error, task time, stimulation needed) and the PDF session report of the current session for the
// clinical record. Follows the patient and session chosen in the header (SessionRecords); reads the
// database read-only, on the GUI thread, only when shown or asked (never during a trial's ticks: the
// tick runs on its own thread and the recorder on another, WAL lets them write meanwhile).
//
// Threading: GUI thread only.

#include "app/gui/session_records.h"

#include <QWidget>

class QLabel;
class QPushButton;
class QVBoxLayout;

namespace reachstim::gui {

class ProgressPanel;

class ProgressTab : public QWidget {
  Q_OBJECT
 public:
  // GUI thread. `records` must outlive the tab.
  explicit ProgressTab(SessionRecords& records, QWidget* parent = nullptr);

  // GUI thread. Shows the current patient's sessions again (a new panel when the patient changed).
  void refresh();
  // GUI thread. Writes the current session's PDF report to `path`; returns its page count.
  Result<int> writeSessionReport(const QString& path);

  ProgressPanel* panel() const { return panel_; }
  QPushButton* sessionReportButton() const { return sessionReport_; }
  QString status() const;

 signals:
  void message(const QString& text);

 private:
  void chooseAndWriteSessionReport();

  SessionRecords& records_;
  QLabel* status_ = nullptr;
  QPushButton* sessionReport_ = nullptr;
  QVBoxLayout* layout_ = nullptr;
  ProgressPanel* panel_ = nullptr;
  QString panelPatient_;  // the code the panel shows
};

}  // namespace reachstim::gui
