#include "app/reports/session_report_pdf.h"

#include "app/reports/report_plot_painter.h"
#include "app/reports/report_text.h"

#include <QDateTime>
#include <QFileInfo>
#include <QFontMetrics>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>

#include <algorithm>

namespace reachstim::reports {

namespace {

constexpr int kDotsPerInch = 300;
constexpr double kMarginMm = 15.0;
constexpr int kTitlePoints = 16;
constexpr int kHeadingPoints = 12;
constexpr int kTextPoints = 9;
constexpr double kPlotHeightMm = 58.0;
constexpr double kMmPerInch = 25.4;

// Lays out top to bottom, starting a new page when the next item does not fit.
class PageCursor {
 public:
  PageCursor(QPdfWriter& writer, QPainter& painter, QString footer)
      : writer_(writer), painter_(painter), footer_(std::move(footer)) {
    area_ = QRect(QPoint(0, 0), writer_.pageLayout().paintRectPixels(kDotsPerInch).size());
    text_ = font(kTextPoints, false);
    area_.setBottom(area_.bottom() - 2 * lineHeight(text_));  // room for the footer
  }

  int pages() const { return pages_; }
  int width() const { return area_.width(); }

  QFont font(int points, bool bold) const {
    QFont f("Helvetica");
    f.setPointSize(points);
    f.setBold(bold);
    return f;
  }
  int lineHeight(const QFont& f) const { return QFontMetrics(f, &writer_).height(); }

  void ensure(int height) {
    if (y_ + height > area_.bottom()) {
      drawFooter();
      writer_.newPage();
      ++pages_;
      y_ = 0;
    }
  }

  void text(const QString& line, const QFont& f, int x = 0) {
    const int h = lineHeight(f);
    ensure(h);
    painter_.setFont(f);
    const QString elided = QFontMetrics(f, &writer_).elidedText(line, Qt::ElideRight, area_.width() - x);
    painter_.drawText(QRect(x, y_, area_.width() - x, h), Qt::AlignLeft | Qt::AlignVCenter, elided);
    y_ += h;
  }

  void plot(const ReportPlot& plot) {
    const double mm = plot.height_mm > 0 ? plot.height_mm : kPlotHeightMm;
    const int h = static_cast<int>(mm / kMmPerInch * kDotsPerInch);
    ensure(h);
    paintReportPlot(painter_, QRect(0, y_, area_.width(), h), plot, kTextPoints - 1);
    y_ += h + lineHeight(text_) / 2;
  }

  void space(double lines) { y_ += static_cast<int>(lines * lineHeight(text_)); }

  void table(const QStringList& header, const std::vector<QStringList>& rows) {
    const QFont bold = font(kTextPoints, true);
    const QFontMetrics metrics(text_, &writer_);
    const int pad = metrics.averageCharWidth() * 2;
    std::vector<int> widths(static_cast<std::size_t>(header.size()), 0);
    for (int c = 0; c < header.size(); ++c) {
      int w = QFontMetrics(bold, &writer_).horizontalAdvance(header[c]);
      for (const QStringList& row : rows) {
        w = std::max(w, c < row.size() ? metrics.horizontalAdvance(row[c]) : 0);
      }
      widths[static_cast<std::size_t>(c)] = w + pad;
    }
    int total = 0;
    for (int w : widths) {
      total += w;
    }
    if (total > area_.width()) {  // shrink every column in proportion; cells are elided
      for (int& w : widths) {
        w = w * area_.width() / total;
      }
    }
    const auto drawRow = [&](const QStringList& cells, const QFont& f) {
      const int h = lineHeight(f);
      ensure(h);
      painter_.setFont(f);
      int x = 0;
      for (int c = 0; c < header.size(); ++c) {
        const int w = widths[static_cast<std::size_t>(c)];
        const QString cell = c < cells.size() ? cells[c] : QString();
        painter_.drawText(QRect(x, y_, w - pad / 2, h), Qt::AlignLeft | Qt::AlignVCenter,
                          QFontMetrics(f, &writer_).elidedText(cell, Qt::ElideRight, w - pad / 2));
        x += w;
      }
      y_ += h;
    };
    ensure(2 * lineHeight(bold));  // never a header alone at the bottom of a page
    drawRow(header, bold);
    painter_.drawLine(0, y_, std::min(total, area_.width()), y_);
    for (const QStringList& row : rows) {
      drawRow(row, text_);
    }
  }

  void drawFooter() {
    const QFont small = font(kTextPoints - 1, false);
    painter_.setFont(small);
    const int h = lineHeight(small);
    painter_.drawText(QRect(0, area_.bottom() + h, area_.width(), h), Qt::AlignLeft | Qt::AlignVCenter,
                      footer_);
    painter_.drawText(QRect(0, area_.bottom() + h, area_.width(), h), Qt::AlignRight | Qt::AlignVCenter,
                      ReportText::tr("page %1").arg(pages_));
  }

 private:
  QPdfWriter& writer_;
  QPainter& painter_;
  QString footer_;
  QRect area_;
  QFont text_;
  int y_ = 0;
  int pages_ = 1;
};

}  // namespace

Result<int> writeSessionPdf(const QString& title, const std::vector<ReportSection>& sections,
                            const QString& path) {
  const QFileInfo info(path);
  if (!QFileInfo(info.absolutePath()).isDir()) {
    return Error{"folder '" + info.absolutePath().toStdString() + "' does not exist"};
  }
  QPdfWriter writer(path);
  writer.setResolution(kDotsPerInch);
  writer.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait,
                                   QMarginsF(kMarginMm, kMarginMm, kMarginMm, kMarginMm),
                                   QPageLayout::Millimeter));
  writer.setTitle(title);
  writer.setCreator("ReachStim");
  QPainter painter;
  if (!painter.begin(&writer)) {
    return Error{"cannot write '" + path.toStdString() + "'"};
  }
  PageCursor page(writer, painter,
                  ReportText::tr("%1, printed %2")
                      .arg(title, QDateTime::currentDateTimeUtc().toString("yyyy-MM-dd HH:mm 'UTC'")));
  page.text(title, page.font(kTitlePoints, true));
  page.space(1);
  for (const ReportSection& section : sections) {
    page.ensure(4 * page.lineHeight(page.font(kTextPoints, false)));  // a heading keeps some content
    page.text(section.heading, page.font(kHeadingPoints, true));
    page.space(0.3);
    for (const QString& line : section.lines) {
      page.text(line, page.font(kTextPoints, false));
    }
    if (!section.tableHeader.isEmpty()) {
      page.table(section.tableHeader, section.tableRows);
    }
    for (const ReportPlot& plot : section.plots) {
      page.space(0.5);
      page.plot(plot);
    }
    page.space(1);
  }
  page.drawFooter();
  const int pages = page.pages();
  if (!painter.end()) {
    return Error{"writing '" + path.toStdString() + "' failed"};
  }
  return pages;
}

Result<int> writeSessionPdf(const SessionReport& report, const QString& path) {
  return writeSessionPdf(sessionReportTitle(report), sessionReportSections(report), path);
}

}  // namespace reachstim::reports
