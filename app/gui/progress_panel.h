#pragma once
// One patient's progress over sessions for the main window: loads the per-session figures from the
// database (app/reports/patient_progress.h, read-only), shows them in a ProgressView and exports them
// as progress.csv ("Export CSV") or as the progress PDF ("PDF report", the same file as
// `reachstim-cli progress`).
//
// The load runs on the GUI thread: it is one read-only open and a few queries, done when the therapist
// opens the panel or presses reload between sessions, never during a trial, and WAL lets a recorder keep
// writing meanwhile. It reads every sample of the patient's trials (for the stimulation figures), about
// 2,000 rows per trial; a history of hundreds of trials would call for a worker thread (each thread
// opens its own store) with the rows handed back by a queued signal.
//
// Threading: GUI thread only, every method.

#include "app/reports/patient_progress.h"
#include "widgets/plots/progress_view.h"

#include <QWidget>

class QLabel;
class QPushButton;

namespace reachstim::gui {

// Any thread. What the view shows of one session (cm, s, percent).
plots::ProgressPoint progressPoint(const reports::SessionProgress& row);

class ProgressPanel : public QWidget {
  Q_OBJECT
 public:
  // GUI thread. Loads at once (reload()); a failure is shown in the panel and returned by reload().
  ProgressPanel(QString databasePath, QString patientCode, QWidget* parent = nullptr);

  // GUI thread. Reads the sessions again and refreshes the view; the error names the file.
  storage::Status reload();
  // GUI thread. Writes progress.csv's content (one row per session) to `path`.
  storage::Status exportCsv(const QString& path);
  // GUI thread. Writes the progress PDF to `path`; returns its page count.
  Result<int> writePdf(const QString& path);

  const std::vector<reports::SessionProgress>& rows() const { return rows_; }
  plots::ProgressView* view() const { return view_; }
  QPushButton* exportCsvButton() const { return csv_; }
  QPushButton* pdfButton() const { return pdf_; }
  QString status() const;

 signals:
  void message(const QString& text);

 private:
  void chooseAndExportCsv();
  void chooseAndWritePdf();
  void report(const QString& text);

  QString databasePath_;
  QString patientCode_;
  std::vector<reports::SessionProgress> rows_;
  plots::ProgressView* view_ = nullptr;
  QLabel* status_ = nullptr;
  QPushButton* reload_ = nullptr;
  QPushButton* csv_ = nullptr;
  QPushButton* pdf_ = nullptr;
};

}  // namespace reachstim::gui
