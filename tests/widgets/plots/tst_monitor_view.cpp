// MonitorView accepts batches, trims every series to the window (data counts), keeps the window in
// [10, 120] s, normalises charges to the calibrated ranges as in the paper's Figure 9, draws references
// as +-1 deg bands with gaps where a joint is not controlled, shows brake states as steps and events as
// markers that scroll out with the window.
#include "widgets/plots/monitor_scales.h"
#include "widgets/plots/monitor_view.h"

#include <qcustomplot.h>

#include <QtTest>

#include <cmath>
#include <numbers>
#include <vector>

using namespace reachstim;
using reachstim::plots::MonitorView;

namespace {

// n records at 25 Hz from t0; the elbow is controlled and its brake released during the second half.
std::vector<TelemetryRecord> records(double t0, int n) {
  std::vector<TelemetryRecord> out(n);
  for (int i = 0; i < n; ++i) {
    TelemetryRecord& r = out[i];
    r.time_s = t0 + i * kSamplePeriod;
    r.angles = {0.5, 0.1, 1.0};
    r.charge_uC = {10.0, 5.0, 0.0, 30.0};
    const bool controlled = i >= n / 2;
    r.reference[index(Joint::Elbow)] = controlled ? 1.0 : kNoReference;
    r.brakes_locked = {true, true, !controlled};
  }
  return out;
}

StimulationCalibration calibration() {
  StimulationCalibration c{};
  c[index(Muscle::Biceps)] = {5.0, 20.0};
  c[index(Muscle::DeltoidAnterior)] = {4.0, 10.0};
  c[index(Muscle::DeltoidPosterior)] = {4.0, 10.0};
  c[index(Muscle::DeltoidMedial)] = {20.0, 40.0};
  return c;
}

}  // namespace

class TstMonitorView : public QObject {
  Q_OBJECT
 private slots:
  void acceptsBatchesAndTrimsToTheWindow() {
    MonitorView view;
    view.resize(1000, 700);
    view.setWindowSeconds(30.0);
    const auto data = records(0.0, 1500);  // 60 s in 25-record batches, like a 25 Hz tick drained at 1 Hz
    for (std::size_t i = 0; i < data.size(); i += 25) {
      view.appendBatch(data.data() + i, 25);
      view.refresh();
    }
    QCOMPARE(view.latestTime(), 1499 * kSamplePeriod);
    // Keys from latest - 30 s to latest: 30 s * 25 Hz + 1.
    for (Joint j : kAllJoints) {
      QCOMPARE(view.angleGraph(j)->data()->size(), 751);
      QCOMPARE(view.brakeGraph(j)->data()->size(), 751);
      QCOMPARE(view.referenceUpperGraph(j)->data()->size(), 751);
    }
    for (Muscle m : kAllMuscles) {
      QCOMPARE(view.chargeGraph(m)->data()->size(), 751);
    }
    const QCPRange x = view.plot()->graph(0)->keyAxis()->range();
    QVERIFY(std::abs(x.upper - view.latestTime()) < 1e-9);
    QVERIFY(std::abs(x.size() - 30.0) < 1e-9);
  }

  void windowIsClampedTo10To120Seconds() {
    MonitorView view;
    view.setWindowSeconds(1.0);
    QCOMPARE(view.windowSeconds(), 10.0);
    view.setWindowSeconds(1000.0);
    QCOMPARE(view.windowSeconds(), 120.0);
    view.setWindowSeconds(45.0);
    QCOMPARE(view.windowSeconds(), 45.0);
    view.setWindowSeconds(std::nan(""));
    QCOMPARE(view.windowSeconds(), 45.0);

    const auto data = records(0.0, 4000);  // 160 s
    view.appendBatch(data.data(), data.size());
    view.setWindowSeconds(10.0);
    view.refresh();
    QCOMPARE(view.angleGraph(Joint::Elbow)->data()->size(), 251);
  }

  void plotsDegreesBandsNormalisedChargesAndBrakeSteps() {
    MonitorView view;
    view.setCalibration(calibration());
    const auto data = records(0.0, 100);
    view.appendBatch(data.data(), data.size());
    view.refresh();

    const auto* elbow = view.angleGraph(Joint::Elbow)->data().data();
    QVERIFY(std::abs(elbow->at(0)->value - 180.0 / std::numbers::pi) < 1e-9);
    // Band: NaN (gap) while uncontrolled, reference +-1 deg afterwards.
    const auto* upper = view.referenceUpperGraph(Joint::Elbow)->data().data();
    const auto* lower = view.referenceLowerGraph(Joint::Elbow)->data().data();
    QVERIFY(std::isnan(upper->at(0)->value));
    QVERIFY(std::abs(upper->at(99)->value - (plots::degrees(1.0) + 1.0)) < 1e-9);
    QVERIFY(std::abs(lower->at(99)->value - (plots::degrees(1.0) - 1.0)) < 1e-9);
    QVERIFY(std::isnan(view.referenceUpperGraph(Joint::ShoulderElevation)->data()->at(99)->value));

    // Biceps 10 uC of [0, 20] -> 0.5; medial deltoid 30 uC of [20, 40] -> 0.5 (threshold is its floor).
    QCOMPARE(view.chargeGraph(Muscle::Biceps)->data()->at(0)->value, 0.5);
    QCOMPARE(view.chargeGraph(Muscle::DeltoidAnterior)->data()->at(0)->value, 0.5);
    QCOMPARE(view.chargeGraph(Muscle::DeltoidPosterior)->data()->at(0)->value, 0.0);
    QCOMPARE(view.chargeGraph(Muscle::DeltoidMedial)->data()->at(0)->value, 0.5);

    // The elbow brake steps down from locked to released at the half.
    QCOMPARE(view.brakeGraph(Joint::Elbow)->lineStyle(), QCPGraph::lsStepLeft);
    QCOMPARE(view.brakeGraph(Joint::Elbow)->data()->at(0)->value, plots::brakeLevel(Joint::Elbow, true));
    QCOMPARE(view.brakeGraph(Joint::Elbow)->data()->at(99)->value, plots::brakeLevel(Joint::Elbow, false));
  }

  void uncalibratedChargesAreNotDrawn() {
    MonitorView view;
    const auto data = records(0.0, 10);
    view.appendBatch(data.data(), data.size());
    QVERIFY(std::isnan(view.chargeGraph(Muscle::Biceps)->data()->at(0)->value));
    QVERIFY(std::isnan(plots::chargeFraction(StimulationCalibration{}, Muscle::Biceps, 5.0)));
    // Above the calibrated maximum stays above 1, so it shows.
    QCOMPARE(plots::chargeFraction(calibration(), Muscle::Biceps, 30.0), 1.5);
  }

  // A phase change and a slip a moment apart printed "phphase" / "slipslip": a label that would run into
  // one still showing takes the next row down; one further on goes back to the top row.
  void labelsOfCloseEventsDoNotOverlap() {
    MonitorView view;
    view.resize(1000, 700);
    view.setWindowSeconds(30.0);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.plot()->replot();  // laid out: the labels' widths in seconds are known
    const Event events[] = {Event::make(1.0, EventKind::PhaseChange, "movement 0 started"),
                            Event::make(1.1, EventKind::BrakeSlip, "brake slip on phi_u"),
                            Event::make(1.2, EventKind::PhaseChange, "movement 1 started"),
                            Event::make(12.0, EventKind::BrakeSlip, "brake slip on theta_f")};
    view.appendEvents(events, 4);
    view.plot()->replot();
    QVector<QRectF> labels;
    for (int i = 0; i < view.plot()->itemCount(); ++i) {
      if (auto* text = qobject_cast<QCPItemText*>(view.plot()->item(i))) {
        labels.push_back(QRectF(text->topLeft->pixelPosition(), text->bottomRight->pixelPosition()));
      }
    }
    QCOMPARE(labels.size(), 4);
    for (int a = 0; a < 3; ++a) {
      QVERIFY(labels[a].width() > 10.0);
      for (int b = a + 1; b < 3; ++b) {
        QVERIFY2(!labels[a].intersects(labels[b]),
                 qPrintable(QString("labels %1 and %2 overlap").arg(a).arg(b)));
      }
    }
    QCOMPARE(labels[3].top(), labels[0].top());  // far from the others: the top row again
    QVERIFY(labels[1].top() > labels[0].top());
  }

  void eventMarkersScrollOutWithTheWindow() {
    MonitorView view;
    view.setWindowSeconds(10.0);
    const Event events[] = {Event::make(1.0, EventKind::PhaseChange, "movement 0 started"),
                            Event::make(5.0, EventKind::BrakeSlip, "brake slip on phi_u"),
                            Event::make(18.0, EventKind::Confirmation, "GO: drinking.finished")};
    view.appendEvents(events, 3);
    QCOMPARE(view.eventMarkerCount(), 3);
    const int items_per_marker = view.plot()->itemCount() / 3;
    QCOMPARE(items_per_marker, 4);  // a line in each of the three plots and one label

    const auto data = records(0.0, 501);  // up to 20 s: the window starts at 10 s
    view.appendBatch(data.data(), data.size());
    view.refresh();
    QCOMPARE(view.eventMarkerCount(), 1);
    QCOMPARE(view.plot()->itemCount(), items_per_marker);
    view.clear();
    QCOMPARE(view.eventMarkerCount(), 0);
    QCOMPARE(view.plot()->itemCount(), 0);
  }

  void anOlderRecordStartsANewSession() {
    MonitorView view;
    auto first = records(100.0, 50);
    view.appendBatch(first.data(), first.size());
    auto second = records(0.0, 20);
    view.appendBatch(second.data(), second.size());
    view.refresh();
    QCOMPARE(view.angleGraph(Joint::Elbow)->data()->size(), 20);
    QCOMPARE(view.latestTime(), 19 * kSamplePeriod);
  }

  // The picture, not only its data: each line is drawn in its colour where its data are, and new data
  // move it. Lines are 1 px and not antialiased, so a graph's pixels have exactly its pen's colour.
  void drawsTheLinesWhereTheirDataAre() {
    MonitorView view;
    view.resize(1000, 700);
    view.setCalibration(calibration());
    view.setWindowSeconds(60.0);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    auto data = records(0.0, 1500);  // 60 s; the elbow at 1.0 rad, then 0.3 rad from 40 s on
    for (std::size_t i = 0; i < data.size(); ++i) {
      data[i].charge_uC[index(Muscle::Biceps)] = 16.0;  // 0.8 of [0, 20], apart from the others' 0.5
      if (i >= 1000) {
        data[i].angles[index(Joint::Elbow)] = 0.3;
      }
    }
    view.appendBatch(data.data(), data.size());
    view.refresh();

    // Pixels of `graph`'s colour within 1 px of where (key, value) is drawn.
    auto drawnAt = [](const QImage& image, QCPGraph* graph, double key, double value) {
      const int x = qRound(graph->keyAxis()->coordToPixel(key));
      const int y = qRound(graph->valueAxis()->coordToPixel(value));
      int n = 0;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          n +=
              image.valid(x + dx, y + dy) && image.pixelColor(x + dx, y + dy) == graph->pen().color() ? 1 : 0;
        }
      }
      return n;
    };
    auto picture = [&view] {
      view.plot()->replot(QCustomPlot::rpImmediateRefresh);
      return view.plot()->toPixmap().toImage();
    };
    QImage image = picture();
    QCOMPARE(image.size(), view.plot()->size());
    QCPGraph* elbow = view.angleGraph(Joint::Elbow);
    QCPGraph* elevation = view.angleGraph(Joint::ShoulderElevation);
    const double before = plots::degrees(1.0), after = plots::degrees(0.3);
    QVERIFY(drawnAt(image, elbow, 20.0, before) > 0);
    QVERIFY(drawnAt(image, elbow, 50.0, after) > 0);
    QCOMPARE(drawnAt(image, elbow, 50.0, before), 0);  // it followed the data down
    QVERIFY(drawnAt(image, elevation, 30.0, plots::degrees(0.5)) > 0);
    QVERIFY(drawnAt(image, view.chargeGraph(Muscle::Biceps), 30.0, 0.8) > 0);
    QCOMPARE(drawnAt(image, view.chargeGraph(Muscle::Biceps), 30.0, 0.5), 0);

    // Ten more seconds with the elbow at 1.5 rad: the picture changes and shows it at the newest time.
    auto more = records(60.0, 250);
    for (TelemetryRecord& r : more) {
      r.angles[index(Joint::Elbow)] = 1.5;
    }
    view.appendBatch(more.data(), more.size());
    view.refresh();
    const QImage later = picture();
    QVERIFY(later != image);
    QVERIFY(drawnAt(later, elbow, 65.0, plots::degrees(1.5)) > 0);
    QCOMPARE(drawnAt(later, elbow, 65.0, after), 0);
  }
};

QTEST_MAIN(TstMonitorView)
#include "tst_monitor_view.moc"
