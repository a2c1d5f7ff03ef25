#include "app/gui/progress_tab.h"

#include "app/gui/progress_panel.h"
#include "app/reports/session_export.h"
#include "app/reports/session_report_pdf.h"
#include "app/storage/sql_trial_store.h"

#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace reachstim::gui {

ProgressTab::ProgressTab(SessionRecords& records, QWidget* parent) : QWidget(parent), records_(records) {
  layout_ = new QVBoxLayout(this);
  auto* row = new QHBoxLayout;
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  sessionReport_ = new QPushButton(tr("Session report (PDF)…"), this);
  sessionReport_->setToolTip(
      tr("Patient, calibration summary, every trial's movements and plots of angles and charges."));
  row->addWidget(status_, 1);
  row->addWidget(sessionReport_);
  layout_->addLayout(row);
  layout_->addStretch(1);
  connect(sessionReport_, &QPushButton::clicked, this, &ProgressTab::chooseAndWriteSessionReport);
  connect(&records_, &SessionRecords::changed, this, &ProgressTab::refresh);
  refresh();
}

QString ProgressTab::status() const {
  return status_->text();
}

void ProgressTab::refresh() {
  const QString code = records_.patient() ? records_.patient()->code : QString();
  sessionReport_->setEnabled(records_.sessionId() > 0);
  if (code.isEmpty()) {
    status_->setText(records_.path().isEmpty()
                         ? tr("Not recording: there is no progress to show.")
                         : tr("Choose the patient and start a session (header) to see the progress."));
    delete panel_;
    panel_ = nullptr;
    panelPatient_.clear();
    return;
  }
  status_->setText(tr("Patient %1: progress over the recorded sessions.").arg(code));
  if (panel_ && panelPatient_ == code) {
    panel_->reload();
    return;
  }
  delete panel_;
  panel_ = new ProgressPanel(records_.path(), code, this);
  panelPatient_ = code;
  connect(panel_, &ProgressPanel::message, this, &ProgressTab::message);
  layout_->insertWidget(1, panel_, 1);
}

Result<int> ProgressTab::writeSessionReport(const QString& path) {
  if (records_.sessionId() <= 0) {
    return Error{"no session is open"};
  }
  storage::OpenOptions options;
  options.mode = storage::OpenMode::ReadOnly;
  auto store = storage::SqlTrialStore::open(records_.path(), options);
  if (!store) {
    return Error{store.error()};
  }
  auto report = reports::loadSessionReport(**store, records_.sessionId());
  if (!report) {
    return Error{report.error()};
  }
  return reports::writeSessionPdf(*report, path);
}

void ProgressTab::chooseAndWriteSessionReport() {
  const QString name =
      QString("session-%1-%2.pdf")
          .arg(records_.patient() ? records_.patient()->code : QString("patient"))
          .arg(records_.session() ? records_.session()->date.toString(Qt::ISODate) : QString());
  const QString path =
      QFileDialog::getSaveFileName(this, tr("Session report"), name, tr("PDF files (*.pdf)"));
  if (path.isEmpty()) {
    return;
  }
  const auto pages = writeSessionReport(path);
  emit message(pages ? tr("Session report written: %1 (%n page(s)).", nullptr, *pages).arg(path)
                     : tr("Session report not written: %1").arg(QString::fromStdString(pages.error())));
}

}  // namespace reachstim::gui
