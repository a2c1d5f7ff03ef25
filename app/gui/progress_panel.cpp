#include "app/gui/progress_panel.h"

#include "app/reports/progress_report.h"
#include "app/reports/session_report_pdf.h"
#include "app/storage/sql_trial_store.h"

#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace reachstim::gui {

namespace {

constexpr double kCmPerM = 100.0;
constexpr double kPercent = 100.0;

}  // namespace

plots::ProgressPoint progressPoint(const reports::SessionProgress& row) {
  return plots::ProgressPoint{row.date, kCmPerM * row.exo_error_m, kCmPerM * row.tracker_error_m,
                              row.task_time_s, kPercent * row.stimulation_level};
}

ProgressPanel::ProgressPanel(QString databasePath, QString patientCode, QWidget* parent)
    : QWidget(parent), databasePath_(std::move(databasePath)), patientCode_(std::move(patientCode)) {
  setObjectName("progressPanel");
  auto* layout = new QVBoxLayout(this);
  view_ = new plots::ProgressView(this);
  view_->setPatientCode(patientCode_);
  layout->addWidget(view_, 1);
  auto* row = new QHBoxLayout;
  status_ = new QLabel(this);
  status_->setObjectName("progressStatus");
  reload_ = new QPushButton(tr("Reload"), this);
  csv_ = new QPushButton(tr("Export CSV"), this);
  pdf_ = new QPushButton(tr("PDF report"), this);
  row->addWidget(status_, 1);
  row->addWidget(reload_);
  row->addWidget(csv_);
  row->addWidget(pdf_);
  layout->addLayout(row);
  connect(reload_, &QPushButton::clicked, this, [this] { reload(); });
  connect(csv_, &QPushButton::clicked, this, &ProgressPanel::chooseAndExportCsv);
  connect(pdf_, &QPushButton::clicked, this, &ProgressPanel::chooseAndWritePdf);
  reload();
}

QString ProgressPanel::status() const {
  return status_->text();
}

void ProgressPanel::report(const QString& text) {
  status_->setText(text);
  emit message(text);
}

storage::Status ProgressPanel::reload() {
  storage::OpenOptions options;
  options.mode = storage::OpenMode::ReadOnly;
  auto store = storage::SqlTrialStore::open(databasePath_, options);
  auto rows = store ? reports::patientProgress(**store, patientCode_)
                    : Result<std::vector<reports::SessionProgress>>(Error{store.error()});
  if (!rows) {
    rows_.clear();
    view_->setProgress({});
    report(tr("Cannot load the progress: %1").arg(QString::fromStdString(rows.error())));
    return Error{rows.error()};
  }
  rows_ = std::move(rows.value());
  QVector<plots::ProgressPoint> points;
  for (const reports::SessionProgress& r : rows_) {
    points << progressPoint(r);
  }
  view_->setProgress(points);
  report(tr("%n session(s)", nullptr, static_cast<int>(rows_.size())));
  return storage::Done{};
}

storage::Status ProgressPanel::exportCsv(const QString& path) {
  auto written = reports::writeProgressCsv(path, rows_);
  report(written ? tr("Saved %1").arg(path)
                 : tr("Export failed: %1").arg(QString::fromStdString(written.error())));
  return written;
}

Result<int> ProgressPanel::writePdf(const QString& path) {
  auto pages = reports::writeSessionPdf(reports::progressReportTitle(patientCode_),
                                        reports::progressReportSections(patientCode_, rows_), path);
  report(pages ? tr("Saved %1 (%n page(s))", nullptr, *pages).arg(path)
               : tr("PDF report failed: %1").arg(QString::fromStdString(pages.error())));
  return pages;
}

void ProgressPanel::chooseAndExportCsv() {
  const QString path =
      QFileDialog::getSaveFileName(this, tr("Export progress"), "progress.csv", tr("CSV files (*.csv)"));
  if (!path.isEmpty()) {
    exportCsv(path);
  }
}

void ProgressPanel::chooseAndWritePdf() {
  const QString path =
      QFileDialog::getSaveFileName(this, tr("Progress report"), "progress.pdf", tr("PDF files (*.pdf)"));
  if (!path.isEmpty()) {
    writePdf(path);
  }
}

}  // namespace reachstim::gui
