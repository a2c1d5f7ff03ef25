#pragma once
// The session's third step: the per-movement table of every ended trial, showing exactly the rows of
// movements.csv (it is rendered by the same writer), and the export of the trial files into a folder.
//
// Threading: GUI thread only.

#include "app/gui/trial_controller.h"
#include "app/settings/app_settings.h"

#include <QWidget>

class QPushButton;
class QTableWidget;

namespace reachstim {
class ElidedLabel;
}

namespace reachstim::gui {

// GUI thread. The rows of movements.csv for `trials` (header first), as the CSV writer writes them.
QList<QStringList> movementRows(const std::vector<trials::TrialRecord>& trials);

class ResultsPanel : public QWidget {
  Q_OBJECT
 public:
  // GUI thread.
  ResultsPanel(TrialController& trials, settings::AppSettings& settings, QWidget* parent = nullptr);

  // GUI thread. Rebuilds the table from the session's trials.
  void refresh();
  // GUI thread. Exports into the folder shown (settings' export folder / trial-<time>); the files written.
  Result<QStringList> exportNow();
  QTableWidget* table() const { return table_; }
  QPushButton* exportButton() const { return export_; }
  QString lastExportDir() const { return lastExport_; }

 signals:
  void message(const QString& text);

 private:
  TrialController& trials_;
  settings::AppSettings& settings_;
  QTableWidget* table_ = nullptr;
  ElidedLabel* folder_ = nullptr;
  QPushButton* choose_ = nullptr;
  QPushButton* export_ = nullptr;
  QString lastExport_;
};

}  // namespace reachstim::gui
