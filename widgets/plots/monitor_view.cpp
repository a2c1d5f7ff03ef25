#include "widgets/plots/monitor_view.h"

#include "widgets/plots/event_markers.h"
#include "widgets/plots/monitor_scales.h"

#include <qcustomplot.h>

#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace reachstim::plots {

namespace {

const std::array<QColor, kJointCount> kJointColours{QColor(31, 119, 180), QColor(44, 160, 44),
                                                    QColor(214, 39, 40)};
// Opaque light tints of the joint colours: alpha and antialiasing are what make replots slow.
const std::array<QColor, kJointCount> kBandColours{QColor(198, 219, 239), QColor(199, 233, 192),
                                                   QColor(252, 200, 190)};
// Not the joint colours: the two plots sit one above the other.
const std::array<QColor, kMuscleCount> kMuscleColours{QColor(140, 86, 75), QColor(255, 127, 14),
                                                      QColor(148, 103, 189), QColor(23, 170, 190)};

QString jointLabel(Joint j) {
  switch (j) {
    case Joint::ShoulderElevation:
      return MonitorView::tr("shoulder flexion θu");
    case Joint::ShoulderRotation:
      return MonitorView::tr("shoulder rotation φu");
    case Joint::Elbow:
      return MonitorView::tr("elbow θf");
  }
  return {};
}

QString jointSymbol(Joint j) {
  switch (j) {
    case Joint::ShoulderElevation:
      return MonitorView::tr("θu");
    case Joint::ShoulderRotation:
      return MonitorView::tr("φu");
    case Joint::Elbow:
      return MonitorView::tr("θf");
  }
  return {};
}

QString muscleLabel(Muscle m) {
  switch (m) {
    case Muscle::Biceps:
      return MonitorView::tr("biceps");
    case Muscle::DeltoidAnterior:
      return MonitorView::tr("deltoid ant.");
    case Muscle::DeltoidPosterior:
      return MonitorView::tr("deltoid post.");
    case Muscle::DeltoidMedial:
      return MonitorView::tr("deltoid med.");
  }
  return {};
}

// A one-line legend in its own layout row above its plot, so it never hides data or event labels.
QCPLegend* addLegendRow(QCustomPlot* plot, int row) {
  auto* line = new QCPLayoutGrid;  // legend left, an empty stretching cell right: entries stay together
  plot->plotLayout()->addElement(row, 0, line);
  plot->plotLayout()->setRowStretchFactor(row, 0.001);
  auto* legend = new QCPLegend;
  line->addElement(0, 0, legend);
  line->addElement(0, 1, new QCPLayoutElement(plot));
  line->setColumnStretchFactor(0, 0.001);
  legend->setLayer(QLatin1String("legend"));
  legend->setFont(QFont(plot->font().family(), 8));
  legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
  legend->setBorderPen(Qt::NoPen);
  legend->setMargins(QMargins(4, 1, 4, 1));
  return legend;
}

QCPGraph* addGraph(QCustomPlot* plot, QCPAxisRect* rect, const QPen& pen, const QString& name,
                   QCPLegend* legend) {
  QCPGraph* graph = plot->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
  graph->setPen(pen);
  graph->setName(name);
  graph->removeFromLegend();
  if (legend) {
    graph->addToLegend(legend);
  }
  return graph;
}

}  // namespace

MonitorView::MonitorView(QWidget* parent) : QWidget(parent) {
  plot_ = new QCustomPlot(this);
  plot_->setObjectName("monitorPlot");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(plot_);

  plot_->setNotAntialiasedElements(QCP::aeAll);
  plot_->setNoAntialiasingOnDrag(true);
  plot_->plotLayout()->clear();  // drops the default axis rect; ours are stacked below
  plot_->plotLayout()->setRowSpacing(2);

  auto* margins = new QCPMarginGroup(plot_);
  QSharedPointer<QCPAxisTickerTime> time_ticker(new QCPAxisTickerTime);
  time_ticker->setTimeFormat("%m:%s");
  angle_rect_ = new QCPAxisRect(plot_);
  charge_rect_ = new QCPAxisRect(plot_);
  brake_rect_ = new QCPAxisRect(plot_);
  // Rows: 0 angle legend, 1 angles, 2 charge legend, 3 charges, 4 brakes.
  const int rows[] = {1, 3, 4};
  int next = 0;
  for (QCPAxisRect* rect : {angle_rect_, charge_rect_, brake_rect_}) {
    plot_->plotLayout()->addElement(rows[next++], 0, rect);
    rect->setMarginGroup(QCP::msLeft | QCP::msRight, margins);
    rect->setRangeDrag(Qt::Orientations());
    rect->setRangeZoom(Qt::Orientations());
    QCPAxis* x = rect->axis(QCPAxis::atBottom);
    x->setTicker(time_ticker);
    x->setTickLabels(rect == brake_rect_);
    x->setRange(0.0, window_s_);
  }
  brake_rect_->axis(QCPAxis::atBottom)->setLabel(tr("time (min:s)"));
  plot_->plotLayout()->setRowStretchFactor(1, 1.4);
  // The brake row needs the height of its two-line axis label in every language (tst_main_window).
  plot_->plotLayout()->setRowStretchFactor(4, 0.9);

  buildAnglePlot(angle_rect_);
  buildChargePlot(charge_rect_);
  buildBrakePlot(brake_rect_);
  markers_ =
      std::make_unique<EventMarkers>(plot_, QList<QCPAxisRect*>{angle_rect_, charge_rect_, brake_rect_});
}

MonitorView::~MonitorView() = default;

void MonitorView::buildAnglePlot(QCPAxisRect* rect) {
  rect->axis(QCPAxis::atLeft)->setLabel(tr("angle (deg)"));
  rect->axis(QCPAxis::atLeft)->setRange(-30.0, 120.0);
  QCPLegend* legend = addLegendRow(plot_, 0);
  // Bands first so that the measured angles are drawn over them.
  for (Joint j : kAllJoints) {
    const QPen band_pen(kBandColours[index(j)], 0);
    ref_upper_[index(j)] = addGraph(plot_, rect, band_pen, tr("reference"), nullptr);
    ref_lower_[index(j)] = addGraph(plot_, rect, band_pen, tr("reference"), nullptr);
    ref_lower_[index(j)]->setBrush(QBrush(kBandColours[index(j)]));
    ref_lower_[index(j)]->setChannelFillGraph(ref_upper_[index(j)]);
  }
  for (Joint j : kAllJoints) {
    angle_[index(j)] = addGraph(plot_, rect, QPen(kJointColours[index(j)], 0), jointLabel(j), legend);
  }
}

void MonitorView::buildChargePlot(QCPAxisRect* rect) {
  rect->axis(QCPAxis::atLeft)->setLabel(tr("charge (norm.)"));
  rect->axis(QCPAxis::atLeft)->setRange(-0.05, 1.15);
  QCPLegend* legend = addLegendRow(plot_, 2);
  for (Muscle m : kAllMuscles) {
    charge_[index(m)] = addGraph(plot_, rect, QPen(kMuscleColours[index(m)], 0), muscleLabel(m), legend);
  }
}

void MonitorView::buildBrakePlot(QCPAxisRect* rect) {
  QCPAxis* y = rect->axis(QCPAxis::atLeft);
  y->setLabel(tr("brakes\nup = locked"));  // two lines: one is longer than the row is high
  y->setRange(-0.3, brakeRowBase(Joint::ShoulderElevation) + 1.3);
  QSharedPointer<QCPAxisTickerText> ticker(new QCPAxisTickerText);
  for (Joint j : kAllJoints) {
    ticker->addTick(brakeRowBase(j) + 0.5, jointSymbol(j));
    brake_[index(j)] = addGraph(plot_, rect, QPen(kJointColours[index(j)], 0), jointLabel(j), nullptr);
    brake_[index(j)]->setLineStyle(QCPGraph::lsStepLeft);
  }
  y->setTicker(ticker);
  y->grid()->setVisible(false);
}

void MonitorView::appendBatch(const TelemetryRecord* records, std::size_t n) {
  if (n == 0 || records == nullptr) {
    return;
  }
  if (has_data_ && records[0].time_s < latest_s_) {
    clear();  // the session clock restarted
  }
  const int count = static_cast<int>(n);
  keys_.resize(count);
  values_.resize(count);
  bool sorted = true;
  for (int i = 0; i < count; ++i) {
    keys_[i] = records[i].time_s;
    sorted = sorted && (i == 0 || keys_[i] >= keys_[i - 1]);
  }
  auto append = [&](QCPGraph* graph, auto value_of) {
    for (int i = 0; i < count; ++i) {
      values_[i] = value_of(records[i]);
    }
    graph->addData(keys_, values_, sorted);
  };
  for (Joint j : kAllJoints) {
    const std::size_t k = index(j);
    append(angle_[k], [k](const TelemetryRecord& r) { return degrees(r.angles[k]); });
    // NaN references (joint not controlled) leave gaps in the band.
    append(ref_upper_[k],
           [k](const TelemetryRecord& r) { return degrees(r.reference[k]) + kReferenceHalfBandDeg; });
    append(ref_lower_[k],
           [k](const TelemetryRecord& r) { return degrees(r.reference[k]) - kReferenceHalfBandDeg; });
    append(brake_[k], [j, k](const TelemetryRecord& r) { return brakeLevel(j, r.brakes_locked[k]); });
  }
  for (Muscle m : kAllMuscles) {
    const std::size_t k = index(m);
    append(charge_[k], [this, m, k](const TelemetryRecord& r) {
      return chargeFraction(calibration_, m, r.charge_uC[k]);
    });
  }
  const double newest = *std::max_element(keys_.begin(), keys_.end());
  latest_s_ = has_data_ ? std::max(latest_s_, newest) : newest;
  has_data_ = true;
}

void MonitorView::appendEvents(const Event* events, std::size_t n) {
  for (std::size_t i = 0; events != nullptr && i < n; ++i) {
    markers_->add(events[i]);
  }
}

void MonitorView::setCalibration(const StimulationCalibration& calibration) {
  calibration_ = calibration;
}

void MonitorView::setWindowSeconds(double seconds) {
  if (!std::isfinite(seconds)) {
    return;
  }
  window_s_ = std::clamp(seconds, kMinWindowSeconds, kMaxWindowSeconds);
}

void MonitorView::clear() {
  for (int i = 0; i < plot_->graphCount(); ++i) {
    plot_->graph(i)->data()->clear();
  }
  markers_->clear();
  latest_s_ = 0.0;
  has_data_ = false;
}

int MonitorView::eventMarkerCount() const {
  return markers_->count();
}

void MonitorView::refresh() {
  const double end = has_data_ ? latest_s_ : window_s_;
  const double begin = end - window_s_;
  for (int i = 0; i < plot_->graphCount(); ++i) {
    plot_->graph(i)->data()->removeBefore(begin);
  }
  markers_->removeBefore(begin);
  for (QCPAxisRect* rect : {angle_rect_, charge_rect_, brake_rect_}) {
    rect->axis(QCPAxis::atBottom)->setRange(end, window_s_, Qt::AlignRight);
  }
  fitAngleAxis();
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void MonitorView::fitAngleAxis() {
  // Whole 10 deg steps with a margin, so the axis does not twitch with every sample.
  double low = INFINITY;
  double high = -INFINITY;
  for (Joint j : kAllJoints) {
    for (QCPGraph* graph : {angle_[index(j)], ref_upper_[index(j)], ref_lower_[index(j)]}) {
      bool found = false;
      const QCPRange range = graph->getValueRange(found);
      if (found) {
        low = std::min(low, range.lower);
        high = std::max(high, range.upper);
      }
    }
  }
  if (!(low <= high)) {
    return;
  }
  low = std::floor((low - 2.0) / 10.0) * 10.0;
  high = std::ceil((high + 2.0) / 10.0) * 10.0;
  angle_rect_->axis(QCPAxis::atLeft)->setRange(low, std::max(high, low + 20.0));
}

}  // namespace reachstim::plots
