// ElidedLabel: a text that fits is shown whole; a longer one is cut where its mode says (the middle of a
// path, the end of a message) with rich-text markup kept; the tooltip holds the full text; the minimum
// width is the same for every text.
#include "widgets/indicators/elided_label.h"

#include <QTextDocument>
#include <QtTest>

using reachstim::ElidedLabel;

namespace {

const QChar kEllipsis(0x2026);

}  // namespace

class TstElidedLabel : public QObject {
  Q_OBJECT

 private slots:
  void aTextThatFitsIsShownWhole() {
    ElidedLabel label(Qt::ElideMiddle);
    label.setText("reachstim.sqlite");
    label.resize(label.sizeHint().width() + 10, label.sizeHint().height());
    QCOMPARE(label.shownText(), QString("reachstim.sqlite"));
    QCOMPARE(label.toolTip(), QString("reachstim.sqlite"));
  }

  void aPathKeepsItsStartAndFileName() {
    ElidedLabel label(Qt::ElideMiddle);
    const QString path = "/home/" + QString(300, 'd') + "/reachstim.sqlite";
    label.setText(path);
    label.resize(200, label.sizeHint().height());
    const QString shown = label.shownText();
    QVERIFY2(shown.contains(kEllipsis) && shown.startsWith("/ho") && shown.endsWith("sqlite"),
             qPrintable(shown));
    QVERIFY(label.fontMetrics().horizontalAdvance(shown) <= 200);
    QCOMPARE(label.text(), path);  // the label's text stays whole
    QCOMPARE(label.toolTip(), path);
  }

  void aRichMessageKeepsItsStartAndMarkup() {
    ElidedLabel label(Qt::ElideRight);
    label.setText("<b style='color:#c62828'>SAFE STATE: stimulation off, brakes locked (" +
                  QString(200, 'r') + ")</b>");
    label.resize(250, label.sizeHint().height());
    const QString shown = label.shownText();
    QVERIFY2(shown.startsWith("SAFE STATE") && shown.endsWith(kEllipsis), qPrintable(shown));
    QVERIFY2(!shown.contains('<'), "the markup is formatting, not text");
    QVERIFY(label.toolTip().contains(QString(200, 'r')));
  }

  void theMinimumWidthIgnoresTheText() {
    ElidedLabel label(Qt::ElideRight);
    const int empty = label.minimumSizeHint().width();
    QVERIFY(empty > 0);
    label.setText(QString(500, 'x'));
    QCOMPARE(label.minimumSizeHint().width(), empty);
    QVERIFY(label.sizeHint().width() > 10 * empty);  // it still asks for room when there is some
  }
};

QTEST_MAIN(TstElidedLabel)
#include "tst_elided_label.moc"
