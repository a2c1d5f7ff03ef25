#pragma once
// Vertical dashed markers for telemetry events (phase changes, slips, confirmations, faults) across the
// monitor's stacked axis rects, with a short label in the top rect. Owned by MonitorView.

#include "engine/common/telemetry.h"

#include <QCoreApplication>
#include <QList>
#include <QString>
#include <QVector>

#include <deque>

class QCustomPlot;
class QCPAxisRect;
class QCPAbstractItem;
class QCPItemText;

namespace reachstim::plots {

class EventMarkers {
  Q_DECLARE_TR_FUNCTIONS(EventMarkers)

 public:
  static constexpr int kMaxMarkers = 200;  // bounds the items a replot draws
  static constexpr int kLabelRows = 3;     // labels of close events stagger down this many rows

  // GUI thread. `rects` top to bottom; the label goes into the first.
  EventMarkers(QCustomPlot* plot, QList<QCPAxisRect*> rects);

  // GUI thread. One marker per event; the oldest go when there are more than kMaxMarkers.
  void add(const Event& event);
  // GUI thread. Removes markers left of `time_s`.
  void removeBefore(double time_s);
  // GUI thread.
  void clear();
  // GUI thread.
  int count() const { return static_cast<int>(markers_.size()); }

  // The label drawn for an event kind (translated). GUI thread.
  static QString label(EventKind kind);

 private:
  struct Marker {
    double time_s = 0.0;
    QVector<QCPAbstractItem*> items;
    int row = 0;               // the label's row from the top
    double label_end_s = 0.0;  // where its label ends on the time axis when it was placed
  };
  void removeFront();
  static double labelSeconds(const QCPAxisRect* rect, const QCPItemText& text);
  int labelRow(double time_s) const;

  QCustomPlot* plot_;
  QList<QCPAxisRect*> rects_;
  std::deque<Marker> markers_;
};

}  // namespace reachstim::plots
