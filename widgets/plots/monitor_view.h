#pragma once
// Live monitoring for the therapist, after the paper's Figure 9: three stacked plots over a scrolling
// window of 10-120 s:
//   1. the three joint angles (deg), each with its active reference drawn as a +-1 deg band (no band
//      while the joint is not controlled);
//   2. the four pulse charges normalised to their calibrated ranges (monitor_scales.h);
//   3. the three brake states as steps (up = locked);
// and events as dashed vertical markers with a short label.
//
// Feeding (STYLE.md 8.2): the owner's ~30 Hz GUI timer drains the telemetry and event queues, calls
// appendBatch()/appendEvents() with what it got, then refresh() once, which trims to the window and
// queues one replot. Keys are the records' time_s (seconds since session start). A record older than
// the newest shown means a new session clock: the view clears itself first.
//
// Threading: GUI thread only, every method.

#include "engine/common/arm.h"
#include "engine/common/stimulation_calibration.h"
#include "engine/common/telemetry.h"

#include <QVector>
#include <QWidget>

#include <array>
#include <cstddef>
#include <memory>

class QCustomPlot;
class QCPAxisRect;
class QCPGraph;

namespace reachstim::plots {

class EventMarkers;

class MonitorView : public QWidget {
  Q_OBJECT
 public:
  static constexpr double kMinWindowSeconds = 10.0;
  static constexpr double kMaxWindowSeconds = 120.0;
  static constexpr double kReferenceHalfBandDeg = 1.0;

  // GUI thread.
  explicit MonitorView(QWidget* parent = nullptr);
  ~MonitorView() override;

  // GUI thread. Appends n records (oldest first) to every plot; nothing is drawn until refresh().
  void appendBatch(const TelemetryRecord* records, std::size_t n);
  // GUI thread. Adds a marker per event.
  void appendEvents(const Event* events, std::size_t n);
  // GUI thread. The ranges charges are normalised to; applies to records appended from now on. Until it
  // is called (or while a range is empty) that muscle's curve is not drawn.
  void setCalibration(const StimulationCalibration& calibration);
  // GUI thread. The visible window, clamped to [10, 120] s.
  void setWindowSeconds(double seconds);
  // GUI thread.
  double windowSeconds() const { return window_s_; }
  // GUI thread. Forgets every point and marker.
  void clear();
  // GUI thread. Trims data left of the window, scrolls, fits the angle axis, queues one replot.
  void refresh();

  // GUI thread. Read access for tests and benchmarks (point counts, values); do not modify.
  QCustomPlot* plot() const { return plot_; }
  QCPGraph* angleGraph(Joint j) const { return angle_[index(j)]; }
  QCPGraph* referenceUpperGraph(Joint j) const { return ref_upper_[index(j)]; }
  QCPGraph* referenceLowerGraph(Joint j) const { return ref_lower_[index(j)]; }
  QCPGraph* chargeGraph(Muscle m) const { return charge_[index(m)]; }
  QCPGraph* brakeGraph(Joint j) const { return brake_[index(j)]; }
  int eventMarkerCount() const;
  double latestTime() const { return latest_s_; }

 private:
  void buildAnglePlot(QCPAxisRect* rect);
  void buildChargePlot(QCPAxisRect* rect);
  void buildBrakePlot(QCPAxisRect* rect);
  void fitAngleAxis();

  QCustomPlot* plot_ = nullptr;
  QCPAxisRect* angle_rect_ = nullptr;
  QCPAxisRect* charge_rect_ = nullptr;
  QCPAxisRect* brake_rect_ = nullptr;
  std::array<QCPGraph*, kJointCount> angle_{};
  std::array<QCPGraph*, kJointCount> ref_upper_{};
  std::array<QCPGraph*, kJointCount> ref_lower_{};
  std::array<QCPGraph*, kMuscleCount> charge_{};
  std::array<QCPGraph*, kJointCount> brake_{};
  std::unique_ptr<plots::EventMarkers> markers_;

  StimulationCalibration calibration_{};
  double window_s_ = 60.0;
  double latest_s_ = 0.0;
  bool has_data_ = false;

  // Reused per batch so a tick does not allocate once they have grown.
  QVector<double> keys_;
  QVector<double> values_;
};

}  // namespace reachstim::plots
