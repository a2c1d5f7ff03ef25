#include "app/gui/results_panel.h"

#include "app/reports/trial_files.h"
#include "widgets/indicators/elided_label.h"
#include "widgets/indicators/screen_number.h"

#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QPushButton>
#include <QRegularExpression>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTextStream>
#include <QVBoxLayout>

namespace reachstim::gui {

namespace {

// RFC 4180 fields of one line (the writer quotes only fields with commas, quotes or line breaks).
QStringList splitCsv(const QString& line) {
  QStringList fields;
  QString field;
  bool quoted = false;
  for (int i = 0; i < line.size(); ++i) {
    const QChar c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      field += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields << field;
      field.clear();
    } else {
      field += c;
    }
  }
  fields << field;
  return fields;
}

// A cell of movements.csv as the table shows it: a decimal number ("0.42322") in the screens' format
// with its decimals kept ("0,42322" in German); anything else as it is.
QString screenCell(const QString& cell) {
  static const QRegularExpression decimal("^-?[0-9]+\\.([0-9]+)$");
  const QRegularExpressionMatch m = decimal.match(cell);
  return m.hasMatch() ? screenNumber(cell.toDouble(), static_cast<int>(m.capturedLength(1))) : cell;
}

}  // namespace

QList<QStringList> movementRows(const std::vector<trials::TrialRecord>& trials) {
  QList<QStringList> rows;
  QTemporaryDir dir;
  const QString path = dir.filePath("movements.csv");
  if (!dir.isValid() || !reports::writeMovementsCsv(path, trials, nullptr)) {
    return rows;
  }
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) {
    return rows;
  }
  QTextStream in(&file);
  while (!in.atEnd()) {
    const QString line = in.readLine();
    if (!line.isEmpty()) {
      rows << splitCsv(line);
    }
  }
  return rows;
}

ResultsPanel::ResultsPanel(TrialController& trials, settings::AppSettings& settings, QWidget* parent)
    : QWidget(parent), trials_(trials), settings_(settings) {
  setObjectName("resultsPanel");
  auto* layout = new QVBoxLayout(this);
  table_ = new QTableWidget(this);
  table_->setObjectName("movementsTable");
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->hide();
  layout->addWidget(table_, 1);
  auto* row = new QHBoxLayout;
  folder_ = new ElidedLabel(Qt::ElideMiddle, this);  // a long path must not widen the window
  folder_->setObjectName("exportFolder");
  choose_ = new QPushButton(tr("Folder…"), this);
  export_ = new QPushButton(tr("Export CSV"), this);
  export_->setObjectName("exportButton");
  row->addWidget(folder_, 1);
  row->addWidget(choose_);
  row->addWidget(export_);
  layout->addLayout(row);
  connect(choose_, &QPushButton::clicked, this, [this] {
    const QString dir =
        QFileDialog::getExistingDirectory(this, tr("Export folder"), settings_.exportDirectory());
    if (!dir.isEmpty()) {
      settings_.setExportDirectory(dir);
      refresh();
    }
  });
  connect(export_, &QPushButton::clicked, this, [this] {
    auto written = exportNow();
    emit message(written ? tr("Exported %1").arg(written->join(", "))
                         : tr("Export failed: %1").arg(QString::fromStdString(written.error())));
  });
  connect(&trials_, &TrialController::trialFinished, this, &ResultsPanel::refresh);
  refresh();
}

void ResultsPanel::refresh() {
  const QList<QStringList> rows = movementRows(trials_.trials());
  table_->clear();
  table_->setRowCount(rows.isEmpty() ? 0 : static_cast<int>(rows.size()) - 1);
  table_->setColumnCount(rows.isEmpty() ? 0 : static_cast<int>(rows.front().size()));
  if (!rows.isEmpty()) {
    table_->setHorizontalHeaderLabels(rows.front());
    for (int r = 1; r < rows.size(); ++r) {
      for (int c = 0; c < rows[r].size(); ++c) {
        table_->setItem(r - 1, c, new QTableWidgetItem(screenCell(rows[r][c])));
      }
    }
    table_->resizeColumnsToContents();
  }
  folder_->setText(tr("Export folder: %1").arg(settings_.exportDirectory()));
  export_->setEnabled(!trials_.trials().empty());
}

Result<QStringList> ResultsPanel::exportNow() {
  const QString dir =
      QDir(settings_.exportDirectory())
          .filePath(QString("trial-%1").arg(QDateTime::currentDateTime().toString("yyyyMMdd-hhmmss")));
  auto written = trials_.exportTo(dir);
  if (written) {
    lastExport_ = dir;
  }
  return written;
}

}  // namespace reachstim::gui
