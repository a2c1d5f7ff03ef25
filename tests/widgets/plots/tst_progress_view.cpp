// ProgressView: one point per session with a finite figure in each of the three plots (a missing
// figure is left out), keyed by the session's date, the x range covering every session, the patient in
// the title; rendered offscreen.
#include "widgets/plots/progress_view.h"

#include <qcustomplot.h>

#include <QtTest>

using namespace reachstim::plots;

class TstProgressView : public QObject {
  Q_OBJECT

 private slots:
  void everySessionIsAPointOnItsDate() {
    ProgressView view;
    view.resize(600, 700);
    view.setPatientCode("P-0007");
    QVERIFY(view.title().contains("P-0007"));
    const QVector<ProgressPoint> points{
        {QDate(2026, 3, 2), 2.75, 3.75, 37.5, 70.0},
        {QDate(2026, 3, 9), 2.1, qQNaN(), 32.25, 57.5},  // no valid tracker position that session
        {QDate(2026, 3, 23), 1.8, 2.5, 30.0, qQNaN()},   // no calibration: no stimulation level
    };
    view.setProgress(points);
    QCOMPARE(view.errorPlot()->graphCount(), 2);
    QCOMPARE(view.errorPlot()->graph(0)->dataCount(), 3);
    QCOMPARE(view.errorPlot()->graph(1)->dataCount(), 2);
    QCOMPARE(view.timePlot()->graph(0)->dataCount(), 3);
    QCOMPARE(view.stimulationPlot()->graph(0)->dataCount(), 2);
    const auto first = view.timePlot()->graph(0)->data()->at(0);
    QCOMPARE(first->key, ProgressView::dateKey(QDate(2026, 3, 2)));
    QCOMPARE(first->value, 37.5);
    QCOMPARE(view.timePlot()->graph(0)->data()->at(2)->key - first->key, 21.0 * 24 * 3600);
    for (QCustomPlot* plot : {view.errorPlot(), view.timePlot(), view.stimulationPlot()}) {
      QVERIFY(plot->xAxis->range().contains(ProgressView::dateKey(QDate(2026, 3, 2))));
      QVERIFY(plot->xAxis->range().contains(ProgressView::dateKey(QDate(2026, 3, 23))));
    }
    QVERIFY(view.stimulationPlot()->yAxis->range().contains(70.0));
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QVERIFY(!view.grab().isNull());

    view.setProgress({{QDate(2026, 4, 1), 1.0, 1.0, 20.0, 40.0}});  // replaces, one session
    QCOMPARE(view.errorPlot()->graph(0)->dataCount(), 1);
    QVERIFY(view.timePlot()->yAxis->range().size() > 0);
    view.setProgress({});
    QCOMPARE(view.stimulationPlot()->graph(0)->dataCount(), 0);
  }
};

QTEST_MAIN(TstProgressView)
#include "tst_progress_view.moc"
