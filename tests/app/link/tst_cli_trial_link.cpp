// `reachstim-cli trial --link udp:127.0.0.1:0 --link-key FILE` on S1's drinking task (docs/MODULE_LINK.md),
// driven from this test as the MUNDUS central controller would: status answered and signed, each kind
// of bad datagram dropped unanswered and counted in summary.json, and a valid emergency_stop acted on
// in the first tick after it arrived (zero charge, every brake locked), while the arm was moving.
#include "app/link/link_datagram.h"
#include "tests/support/trial_table.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QUdpSocket>
#include <QXmlStreamReader>
#include <QtTest>

using namespace reachstim::link;
using reachstim::testing::firstRowAtOrAfter;
using reachstim::testing::readCsv;
using reachstim::testing::safeRow;
using reachstim::testing::Table;

namespace {

constexpr double kTick = 0.04;
const QByteArray kKey = "mundus-central-controller";

struct Answer {
  bool signedRight = false;
  QMap<QString, QString> attributes;
};

}  // namespace

class TstCliTrialLink : public QObject {
  Q_OBJECT
  QUdpSocket socket_;
  quint16 port_ = 0;
  std::uint64_t seq_ = 0;

  void send(const QByteArray& datagram) {
    QCOMPARE(socket_.writeDatagram(datagram, QHostAddress::LocalHost, port_), qint64(datagram.size()));
  }
  void sendCommand(CommandType type) { send(frameDatagram(commandBody({++seq_, type, {}}), kKey)); }

  // The next answer within `timeout_ms`; an empty one when none came.
  Answer awaitAnswer(int timeout_ms = 5000) {
    Answer a;
    if (!socket_.hasPendingDatagrams() && !socket_.waitForReadyRead(timeout_ms)) {
      return a;
    }
    QByteArray datagram(socket_.pendingDatagramSize(), '\0');
    socket_.readDatagram(datagram.data(), datagram.size());
    const QByteArray body = datagram.mid(kMacHexChars + 1);
    a.signedRight = frameDatagram(body, kKey) == datagram;
    QXmlStreamReader xml(body);
    if (xml.readNextStartElement() && xml.name() == u"status") {
      for (const auto& attribute : xml.attributes()) {
        a.attributes[attribute.name().toString()] = attribute.value().toString();
      }
    }
    return a;
  }

 private slots:
  // Bad link options end the command before anything runs: exit 2, one line on stderr.
  void badLinkOptionsAreRefused_data() {
    QTest::addColumn<QStringList>("link");
    QTest::addColumn<QString>("mentions");
    QTest::newRow("not loopback, no key") << QStringList{"--link", "udp:0.0.0.0:0"} << "needs --link-key";
    QTest::newRow("not udp") << QStringList{"--link", "tcp:127.0.0.1:0"} << "udp:HOST:PORT";
    QTest::newRow("key file missing")
        << QStringList{"--link", "udp:127.0.0.1:0", "--link-key", "/nonexistent/key"} << "cannot read";
    QTest::newRow("key without link") << QStringList{"--link-key", "/nonexistent/key"} << "needs --link";
  }
  void badLinkOptionsAreRefused() {
    QFETCH(QStringList, link);
    QFETCH(QString, mentions);
    QTemporaryDir dir;
    QProcess cli;
    cli.start(REACHSTIM_BINARY_DIR "/reachstim-cli",
              QStringList{"trial", "--out", dir.filePath("out")} + link);
    QVERIFY(cli.waitForFinished(30000));
    const QByteArray err = cli.readAllStandardError();
    QCOMPARE(cli.exitCode(), 2);
    QVERIFY2(err.count('\n') == 1 && err.contains(mentions.toUtf8()), err.constData());
    QVERIFY(!QDir(dir.filePath("out")).exists());
  }

  void linkCommandsTheTrialAndDropsWhatItMust() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    QFile key(dir.filePath("link.key"));
    QVERIFY(key.open(QIODevice::WriteOnly));
    key.write(kKey + '\n');
    key.close();
    QVERIFY(socket_.bind(QHostAddress::LocalHost, 0));

    QProcess cli;
    cli.start(REACHSTIM_BINARY_DIR "/reachstim-cli",
              {"trial", "--subject", "S1", "--link", "udp:127.0.0.1:0", "--link-key", key.fileName(), "--out",
               dir.filePath("out")});
    QByteArray err;
    const QRegularExpression listening("link: listening on udp:127\\.0\\.0\\.1:(\\d+)");
    QTRY_VERIFY_WITH_TIMEOUT((err += cli.readAllStandardError(), listening.match(err).hasMatch()), 10000);
    port_ = static_cast<quint16>(listening.match(err).captured(1).toUInt());

    // Status until an arm movement runs (the simulated user starts the task after its dwell).
    Answer status;
    QElapsedTimer waited;
    waited.start();
    int statuses = 0;
    while (status.attributes.value("movement").isEmpty() && waited.elapsed() < 30000) {
      sendCommand(CommandType::Status);
      ++statuses;
      status = awaitAnswer();
      QVERIFY2(status.signedRight, "the status answer is not signed with the link's key");
      QCOMPARE(status.attributes.value("ack"), QString::number(seq_));
      QCOMPARE(status.attributes.value("seq"), QString::number(statuses));
      QTest::qWait(100);
    }
    QVERIFY2(!status.attributes.value("movement").isEmpty(), err.constData());
    QCOMPARE(status.attributes.value("task"), QString("drinking"));
    QCOMPARE(status.attributes.value("estop"), QString("0"));

    // One of each bad kind: none is answered, none acts.
    const QByteArray stop = commandBody({++seq_, CommandType::EmergencyStop, {}});
    QByteArray forged = frameDatagram(stop, "another key");
    send(forged);                                                                        // unauthenticated
    send(frameDatagram(stop + QByteArray(1100, ' '), kKey));                             // oversized
    send(frameDatagram(R"(<command seq="999" type="stop")", kKey));                      // malformed
    send(frameDatagram(commandBody({seq_ - 1, CommandType::EmergencyStop, {}}), kKey));  // replayed
    QVERIFY2(awaitAnswer(300).attributes.isEmpty(), "a dropped datagram was answered");

    send(frameDatagram(stop, kKey));  // the forged one's seq was never accepted: this one is new
    const Answer stopped = awaitAnswer();
    QVERIFY(stopped.signedRight);
    QCOMPARE(stopped.attributes.value("estop"), QString("1"));
    QCOMPARE(stopped.attributes.value("ack"), QString::number(seq_));

    QVERIFY(cli.waitForFinished(30000));
    err += cli.readAllStandardError();
    QVERIFY2(cli.exitCode() == 0, err.constData());

    QFile summaryFile(dir.filePath("out/summary.json"));
    QVERIFY(summaryFile.open(QIODevice::ReadOnly));
    const QJsonObject link = QJsonDocument::fromJson(summaryFile.readAll()).object()["link"].toObject();
    QCOMPARE(link["accepted"].toInt(), statuses + 1);
    QCOMPARE(link["unauthenticated"].toInt(), 1);
    QCOMPARE(link["oversized"].toInt(), 1);
    QCOMPARE(link["malformed"].toInt(), 1);
    QCOMPARE(link["replayed"].toInt(), 1);

    // The stop's arrival and the tick that latched, from events.csv (time_s is the third column).
    const Table events = readCsv(dir.filePath("out/events.csv"));
    double arrived = -1, latched = -1;
    int droppedEvents = 0;
    for (std::size_t i = 0; i < events.rows.size(); ++i) {
      const QString line = events.rows[i].join(',');
      if (line.contains("link emergency_stop seq " + QString::number(seq_))) {
        arrived = events.rows[i][2].toDouble();
      } else if (line.contains("link dropped (")) {
        ++droppedEvents;
      } else if (latched < 0 && line.contains("emergency stop from udp")) {
        latched = events.rows[i][2].toDouble();
      }
    }
    qInfo("emergency_stop arrived at %.4f s, the tick at %.4f s latched (%.1f ms later); %d statuses",
          arrived, latched, (latched - arrived) * 1e3, statuses);
    QCOMPARE(droppedEvents, 4);
    QVERIFY2(arrived > 0 && latched >= arrived,
             qPrintable(QString("arrived %1, latched %2").arg(arrived).arg(latched)));
    // The tick that latched is the first one that started after the datagram was read: the row before it
    // started no later than the arrival (on an idle machine the latch comes less than one 40 ms period
    // after it; a tick woken late by load is still the next one). Times in the files have 1 ms steps.
    const Table ts = readCsv(dir.filePath("out/timeseries.csv"));
    const std::size_t at = firstRowAtOrAfter(ts, latched);
    QVERIFY(at > 0 && at < ts.rows.size());
    QVERIFY2(ts.number(at - 1, "time_s") <= arrived + 0.001,
             qPrintable(QString("a tick at %1 s started after the arrival (%2 s) and did not latch")
                            .arg(ts.number(at - 1, "time_s"))
                            .arg(arrived)));
    QVERIFY2(safeRow(ts, at), qPrintable(ts.rows[at].join(',')));
    for (std::size_t i = at; i < ts.rows.size(); ++i) {
      QVERIFY2(safeRow(ts, i), qPrintable(ts.rows[i].join(',')));
    }
    QVERIFY2(!ts.at(firstRowAtOrAfter(ts, arrived - kTick), "movement").isEmpty(),
             "the stop should land while a movement runs");
  }
};

QTEST_GUILESS_MAIN(TstCliTrialLink)
#include "tst_cli_trial_link.moc"
