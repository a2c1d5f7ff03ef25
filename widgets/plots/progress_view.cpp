#include "widgets/plots/progress_view.h"

#include <qcustomplot.h>

#include <QLabel>
#include <QVBoxLayout>

#include <cmath>
#include <limits>

namespace reachstim::plots {

namespace {

constexpr double kDaySeconds = 24.0 * 3600.0;
const QColor kExoColour(31, 119, 180);
const QColor kTrackerColour(214, 39, 40);
const QColor kTimeColour(44, 160, 44);
const QColor kStimulationColour(148, 103, 189);

QCPGraph* addGraph(QCustomPlot* plot, const QString& name, const QColor& colour) {
  QCPGraph* graph = plot->addGraph();
  graph->setName(name);
  graph->setPen(QPen(colour, 1.5));
  graph->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, colour, colour, 6));
  return graph;
}

QCustomPlot* makePlot(QWidget* parent, const QString& yLabel) {
  auto* plot = new QCustomPlot(parent);
  plot->setMinimumHeight(140);
  auto ticker = QSharedPointer<QCPAxisTickerDateTime>::create();
  ticker->setDateTimeFormat("yyyy-MM-dd");
  ticker->setDateTimeSpec(Qt::UTC);
  plot->xAxis->setTicker(ticker);
  plot->yAxis->setLabel(yLabel);
  return plot;
}

// The finite values of one figure, keyed by date.
void fill(QCPGraph* graph, const QVector<ProgressPoint>& points, double ProgressPoint::*figure) {
  QVector<double> keys, values;
  for (const ProgressPoint& p : points) {
    if (std::isfinite(p.*figure) && p.date.isValid()) {
      keys << ProgressView::dateKey(p.date);
      values << p.*figure;
    }
  }
  graph->setData(keys, values, true);
}

}  // namespace

ProgressView::ProgressView(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  title_ = new QLabel(this);
  QFont bold = title_->font();
  bold.setBold(true);
  title_->setFont(bold);
  layout->addWidget(title_);
  plots_[0] = makePlot(this, tr("positioning error (cm)"));
  plots_[1] = makePlot(this, tr("task time (s)"));
  plots_[2] = makePlot(this, tr("stimulation (% of range)"));
  addGraph(plots_[0], tr("via exoskeleton"), kExoColour);
  addGraph(plots_[0], tr("via tracker"), kTrackerColour);
  addGraph(plots_[1], tr("active time per trial"), kTimeColour);
  addGraph(plots_[2], tr("mean charge in the calibrated range"), kStimulationColour);
  for (QCustomPlot* plot : plots_) {
    plot->legend->setVisible(true);
    plot->legend->setFont(font());
    layout->addWidget(plot, 1);
  }
  setPatientCode(QString());
}

void ProgressView::setPatientCode(const QString& code) {
  title_->setText(code.isEmpty() ? tr("Progress over sessions")
                                 : tr("Progress over sessions: patient %1").arg(code));
}

QString ProgressView::title() const {
  return title_->text();
}

double ProgressView::dateKey(const QDate& date) {
  return static_cast<double>(QDateTime(date, QTime(12, 0), Qt::UTC).toSecsSinceEpoch());
}

void ProgressView::setProgress(const QVector<ProgressPoint>& points) {
  fill(plots_[0]->graph(0), points, &ProgressPoint::exo_error_cm);
  fill(plots_[0]->graph(1), points, &ProgressPoint::tracker_error_cm);
  fill(plots_[1]->graph(0), points, &ProgressPoint::task_time_s);
  fill(plots_[2]->graph(0), points, &ProgressPoint::stimulation_percent);
  double first = std::numeric_limits<double>::infinity();
  double last = -first;
  for (const ProgressPoint& p : points) {
    if (p.date.isValid()) {
      first = std::min(first, dateKey(p.date));
      last = std::max(last, dateKey(p.date));
    }
  }
  for (QCustomPlot* plot : plots_) {
    if (first <= last) {  // a day of margin, so the first and last session are not on the frame
      plot->xAxis->setRange(first - kDaySeconds, last + kDaySeconds);
    }
    plot->yAxis->rescale();
    if (plot->yAxis->range().size() < 1e-9) {  // one session, or equal values
      plot->yAxis->setRange(plot->yAxis->range().center() - 1.0, plot->yAxis->range().center() + 1.0);
    }
    plot->yAxis->scaleRange(1.2, plot->yAxis->range().center());
    plot->replot(QCustomPlot::rpQueuedReplot);
  }
}

}  // namespace reachstim::plots
