#include "app/reports/report_plot_painter.h"

#include <QFontMetrics>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace reachstim::reports {

namespace {

constexpr int kTickCount = 5;
constexpr std::array<QRgb, 6> kColours{0x1f77b4, 0xd62728, 0x2ca02c, 0xff7f0e, 0x9467bd, 0x8c564b};

struct Range {
  double low = std::numeric_limits<double>::infinity();
  double high = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (std::isfinite(v)) {
      low = std::min(low, v);
      high = std::max(high, v);
    }
  }
  bool valid() const { return low <= high; }
  // A flat or empty range still gets a visible span.
  Range padded() const {
    Range r = valid() ? *this : Range{0.0, 1.0};
    if (r.high - r.low < 1e-9) {
      const double half = std::max(std::abs(r.low) * 0.1, 0.5);
      r.low -= half;
      r.high += half;
    }
    return r;
  }
};

QString tickText(double v, double step) {
  const int decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(step))), 0, 4);
  return QString::number(std::abs(v) < step * 1e-6 ? 0.0 : v, 'f', decimals);
}

}  // namespace

std::vector<double> niceTicks(double low, double high, int count) {
  if (!(high > low) || count < 1) {
    return {low};
  }
  const double raw = (high - low) / count;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double f : {1.0, 2.0, 5.0, 10.0}) {
    step = f * magnitude;
    if (step >= raw) {
      break;
    }
  }
  std::vector<double> ticks;
  const auto first = static_cast<long long>(std::floor(low / step + 1e-9));
  const auto last = static_cast<long long>(std::ceil(high / step - 1e-9));
  for (long long k = first; k <= last; ++k) {  // multiples of the step, so no drift from adding
    ticks.push_back(static_cast<double>(k) * step);
  }
  return ticks;
}

void paintReportPlot(QPainter& painter, const QRect& area, const ReportPlot& plot, int textPoints) {
  Range xs, ys;
  for (const PlotSeries& s : plot.series) {
    for (const QPointF& p : s.points) {
      if (std::isfinite(p.y())) {
        xs.add(p.x());
        ys.add(p.y());
      }
    }
  }
  const Range x = xs.padded();
  Range y = ys.padded();
  const std::vector<double> yTicks = niceTicks(y.low, y.high, kTickCount);
  y.low = yTicks.front();  // the y axis ends on ticks; the x axis is the data's span
  y.high = yTicks.back();
  const std::vector<double> xTicks = niceTicks(x.low, x.high, kTickCount + 2);

  painter.save();
  QFont text("Helvetica");
  text.setPointSize(textPoints);
  QFont title = text;
  title.setPointSize(textPoints + 1);
  title.setBold(true);
  const QFontMetrics metrics(text, painter.device());
  const int line = metrics.height();
  const int yTickWidth = [&] {
    int w = 0;
    for (double t : yTicks) {
      w = std::max(w,
                   metrics.horizontalAdvance(tickText(t, yTicks.size() > 1 ? yTicks[1] - yTicks[0] : 1.0)));
    }
    return w;
  }();
  // Title and legend on top, y label and ticks left, x ticks and label below.
  const QRect frame(area.left() + line + yTickWidth + line / 2, area.top() + 2 * line,
                    area.width() - line - yTickWidth - line, area.height() - 4 * line - line / 2);
  // Data keep a small distance from the frame, so points on the edges stay visible.
  const QRectF inner = QRectF(frame).adjusted(line / 3.0, line / 3.0, -line / 3.0, -line / 3.0);
  const auto px = [&](double v) { return inner.left() + (v - x.low) / (x.high - x.low) * inner.width(); };
  const auto py = [&](double v) { return inner.bottom() - (v - y.low) / (y.high - y.low) * inner.height(); };

  painter.setFont(title);
  painter.setPen(Qt::black);
  painter.drawText(QRect(area.left(), area.top(), area.width(), line), Qt::AlignLeft | Qt::AlignVCenter,
                   plot.title);
  painter.setFont(text);
  int legendX = area.left();
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const QColor colour(kColours[i % kColours.size()]);
    painter.fillRect(QRect(legendX, area.top() + line + line / 2 - line / 8, line, line / 4), colour);
    legendX += line + line / 3;
    painter.drawText(QRect(legendX, area.top() + line, area.width(), line), Qt::AlignLeft | Qt::AlignVCenter,
                     plot.series[i].name);
    legendX += metrics.horizontalAdvance(plot.series[i].name) + line;
  }

  QPen grid(QColor(0xd0, 0xd0, 0xd0));
  grid.setWidthF(0);  // cosmetic: one device pixel
  const double yStep = yTicks.size() > 1 ? yTicks[1] - yTicks[0] : 1.0;
  for (double t : yTicks) {
    if (t < y.low - 1e-9 || t > y.high + 1e-9) {
      continue;
    }
    painter.setPen(grid);
    painter.drawLine(QPointF(frame.left(), py(t)), QPointF(frame.right(), py(t)));
    painter.setPen(Qt::black);
    painter.drawText(QRectF(frame.left() - yTickWidth - line / 3, py(t) - line / 2.0, yTickWidth, line),
                     Qt::AlignRight | Qt::AlignVCenter, tickText(t, yStep));
  }
  const double xStep = xTicks.size() > 1 ? xTicks[1] - xTicks[0] : 1.0;
  for (double t : xTicks) {
    if (t < x.low - 1e-9 || t > x.high + 1e-9) {
      continue;
    }
    painter.setPen(grid);
    painter.drawLine(QPointF(px(t), frame.top()), QPointF(px(t), frame.bottom()));
    painter.setPen(Qt::black);
    painter.drawText(QRectF(px(t) - 3 * line, frame.bottom() + line / 4.0, 6 * line, line), Qt::AlignCenter,
                     tickText(t, xStep));
  }
  painter.drawText(QRect(frame.left(), frame.bottom() + line + line / 4, frame.width(), line),
                   Qt::AlignCenter, plot.xLabel);
  painter.save();
  painter.translate(area.left(), frame.center().y());
  painter.rotate(-90);
  painter.drawText(QRect(-frame.height() / 2, 0, frame.height(), line), Qt::AlignCenter, plot.yLabel);
  painter.restore();
  painter.setPen(Qt::black);
  painter.drawRect(frame);

  painter.setClipRect(frame.adjusted(-line / 4, -line / 4, line / 4, line / 4));
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    QPen pen(QColor(kColours[i % kColours.size()]));
    pen.setWidthF(std::max(1.0, line / 12.0));
    painter.setPen(pen);
    QPainterPath path;
    bool open = false;
    for (const QPointF& p : plot.series[i].points) {
      if (!std::isfinite(p.y())) {
        open = false;
        continue;
      }
      const QPointF at(px(p.x()), py(p.y()));
      if (open) {
        path.lineTo(at);
      } else {
        path.moveTo(at);
        open = true;
      }
      if (plot.markers) {
        painter.setBrush(pen.color());
        painter.drawEllipse(at, line / 5.0, line / 5.0);
        painter.setBrush(Qt::NoBrush);
      }
    }
    painter.drawPath(path);
  }
  painter.restore();
}

}  // namespace reachstim::reports
