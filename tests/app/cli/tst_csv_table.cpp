// The numeric CSV reader behind "calibrate --poses" and "identify --step".
#include "app/cli/csv_table.h"

#include <QTemporaryDir>
#include <QtTest>

using reachstim::cli::readNumericCsv;

class TstCsvTable : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

  QString write(const char* name, const QByteArray& text) {
    const QString path = dir_.filePath(name);
    QFile f(path);
    f.open(QIODevice::WriteOnly);
    f.write(text);
    return path;
  }

 private slots:
  void readsColumnsInOrder() {
    auto t = readNumericCsv(write("a.csv", "charge_uC,theta_u_rad,extra\n1,0.5,9\n\n2,-0.25e-1,9\n"),
                            {"charge_uC", "theta_u_rad"});
    QVERIFY2(t.ok(), t.error().c_str());
    QCOMPARE(t->rows.size(), size_t(2));
    QCOMPARE(t->columnValues(t->column("theta_u_rad"))[1], -0.025);
    QCOMPARE(t->column("missing"), -1);
  }
  void rejectsWrongHeaderBadCellsAndMissingFile() {
    auto wrongHeader = readNumericCsv(write("b.csv", "theta_u_rad,charge_uC\n1,2\n"), {"charge_uC"});
    QVERIFY(!wrongHeader.ok());
    auto badCell = readNumericCsv(write("c.csv", "charge_uC\n1\nabc\n"), {"charge_uC"});
    QVERIFY(!badCell.ok());
    QVERIFY(badCell.error().find("line 3") != std::string::npos);
    auto ragged = readNumericCsv(write("d.csv", "a,b\n1,2\n3\n"), {"a", "b"});
    QVERIFY(!ragged.ok());
    QVERIFY(!readNumericCsv(dir_.filePath("none.csv"), {"a"}).ok());
    QVERIFY(!readNumericCsv(write("e.csv", ""), {"a"}).ok());
  }
};

QTEST_GUILESS_MAIN(TstCsvTable)
#include "tst_csv_table.moc"
