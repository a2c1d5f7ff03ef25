// ProgressPanel: loads the patient's sessions from the database file into the view (one point per
// session), exports the same rows as progress.csv and the progress PDF, and shows a load failure (a
// missing file, an unknown patient) instead of plotting anything.
#include "app/gui/progress_panel.h"
#include "app/reports/progress_report.h"
#include "progress_test_data.h"

#include <qcustomplot.h>

#include <QPushButton>
#include <QTemporaryDir>
#include <QtTest>

using namespace progress_test;

class TstProgressPanel : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString db_;

 private slots:
  void initTestCase() {
    db_ = dir_.filePath("clinic.sqlite");
    buildDatabase(db_, threeSessions());
  }

  void showsEverySessionAndExportsTheRows() {
    gui::ProgressPanel panel(db_, kPatient);
    QCOMPARE(panel.rows().size(), 3u);
    QVERIFY(panel.view()->title().contains(kPatient));
    QCOMPARE(panel.view()->errorPlot()->graph(0)->dataCount(), 3);
    QCOMPARE(panel.view()->timePlot()->graph(0)->dataCount(), 3);
    QCOMPARE(panel.view()->stimulationPlot()->graph(0)->dataCount(), 3);
    const plots::ProgressPoint first = gui::progressPoint(panel.rows().front());
    QCOMPARE(panel.view()->errorPlot()->graph(0)->data()->at(0)->value, first.exo_error_cm);
    QCOMPARE(first.exo_error_cm, 100.0 * panel.rows().front().exo_error_m);
    QCOMPARE(panel.exportCsvButton()->text(), QString("Export CSV"));
    QCOMPARE(panel.pdfButton()->text(), QString("PDF report"));

    const QString csv = dir_.filePath("panel.csv");
    QVERIFY(panel.exportCsv(csv).ok());
    QFile file(csv);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = file.readAll().trimmed().split('\n');
    QCOMPARE(lines.size(), 4);
    QCOMPARE(QString::fromUtf8(lines[0]), reports::progressCsvHeader().join(','));
    QCOMPARE(QString::fromUtf8(lines[3]), reports::progressCsvRow(panel.rows()[2]).join(','));

    const QString pdf = dir_.filePath("panel.pdf");
    auto pages = panel.writePdf(pdf);
    QVERIFY2(pages.ok(), pages.error().c_str());
    QVERIFY(*pages >= 1);
    QVERIFY(QFileInfo(pdf).size() > 1000);
    QVERIFY(panel.status().contains("panel.pdf"));
  }

  void aLoadFailureIsShownNotPlotted() {
    gui::ProgressPanel missing(dir_.filePath("none.sqlite"), kPatient);
    QVERIFY(missing.rows().empty());
    QVERIFY(missing.status().startsWith("Cannot load"));
    QVERIFY(!QFileInfo::exists(dir_.filePath("none.sqlite")));  // read-only: never created
    gui::ProgressPanel unknown(db_, "P-nobody");
    QVERIFY(unknown.rows().empty());
    QVERIFY(unknown.status().contains("P-nobody"));
    QCOMPARE(unknown.view()->timePlot()->graph(0)->dataCount(), 0);
  }
};

QTEST_MAIN(TstProgressPanel)
#include "tst_progress_panel.moc"
