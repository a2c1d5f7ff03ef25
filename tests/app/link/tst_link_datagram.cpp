// The module link's datagram codec (docs/MODULE_LINK.md): each verdict from the datagram that earns it,
// the HMAC against RFC 4231's reference vector, the strict seq, and the status answer's framing.
#include "app/link/link_datagram.h"
#include "app/link/link_spec.h"

#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <QtTest>

using namespace reachstim::link;

namespace {
const QByteArray kKey = "correct horse battery staple";

QByteArray signedCommand(const QByteArray& body, const QByteArray& key = kKey) {
  return frameDatagram(body, key);
}
}  // namespace

class TstLinkDatagram : public QObject {
  Q_OBJECT
 private slots:
  void macIsHmacSha256InLowercaseHex() {
    // RFC 4231 test case 2.
    const QByteArray framed = frameDatagram("what do ya want for nothing?", "Jefe");
    QCOMPARE(framed.left(65),
             QByteArray("5bdcc146bf60754e6a042426089575c75a003f089d2739839dec58b964ec3843\n"));
    QCOMPARE(framed.mid(65), QByteArray("what do ya want for nothing?"));
  }

  void everyTypeRoundTrips() {
    for (CommandType type : {CommandType::EmergencyStop, CommandType::Start, CommandType::Go,
                             CommandType::Stop, CommandType::MoveHand, CommandType::Status}) {
      LinkCommand c{18446744073709551615ull, type, {0.31, -0.05, 0.12}};
      const Decoded d = decodeDatagram(signedCommand(commandBody(c)), kKey);
      QVERIFY2(d.verdict == Verdict::Accepted, qPrintable(d.reason));
      QCOMPARE(d.command.seq, c.seq);
      QCOMPARE(d.command.type, type);
      if (type == CommandType::MoveHand) {
        QCOMPARE(d.command.position_m[0], 0.31);
        QCOMPARE(d.command.position_m[2], 0.12);
      }
    }
  }

  void withoutKeyTheBodyStandsAlone() {
    const Decoded d = decodeDatagram(R"(<?xml version="1.0"?><command seq="3" type="go"/>)", {});
    QVERIFY2(d.verdict == Verdict::Accepted, qPrintable(d.reason));
    QCOMPARE(d.command.type, CommandType::Go);
  }

  void unauthenticated_data() {
    QTest::addColumn<QByteArray>("datagram");
    const QByteArray body = R"(<command seq="1" type="emergency_stop"/>)";
    const QByteArray good = signedCommand(body);
    QByteArray flipped = good;
    flipped[10] = flipped[10] == 'a' ? 'b' : 'a';
    QByteArray upper = good.left(64).toUpper() + good.mid(64);
    QByteArray tampered = good;
    tampered.replace("seq=\"1\"", "seq=\"9\"");
    QTest::newRow("no MAC") << body;
    QTest::newRow("a wrong MAC") << flipped;
    QTest::newRow("uppercase hex") << (upper == good ? flipped : upper);
    QTest::newRow("body changed after signing") << tampered;
    QTest::newRow("another key") << signedCommand(body, "not the key");
    QTest::newRow("no newline") << good.left(64) + good.mid(65);
    QTest::newRow("empty") << QByteArray();
  }
  void unauthenticated() {
    QFETCH(QByteArray, datagram);
    QCOMPARE(decodeDatagram(datagram, kKey).verdict, Verdict::Unauthenticated);
  }

  void oversizedBeforeAnythingElse() {
    const QByteArray body = R"(<command seq="1" type="status"/>)" + QByteArray(1100, ' ');
    QCOMPARE(decodeDatagram(signedCommand(body), kKey).verdict, Verdict::Oversized);
    QCOMPARE(decodeDatagram(QByteArray(kMaxDatagramBytes + 1, 'x'), {}).verdict, Verdict::Oversized);
    // 1024 bytes exactly is not oversized.
    const QByteArray padded = R"(<command seq="1" type="status"/>)";
    QCOMPARE(decodeDatagram(padded + QByteArray(kMaxDatagramBytes - padded.size(), ' '), {}).verdict,
             Verdict::Accepted);
  }

  void malformed_data() {
    QTest::addColumn<QByteArray>("body");
    QTest::newRow("not XML") << QByteArray("emergency_stop");
    QTest::newRow("unclosed") << QByteArray(R"(<command seq="1" type="start">)");
    QTest::newRow("unknown type") << QByteArray(R"(<command seq="1" type="self_destruct"/>)");
    QTest::newRow("other element") << QByteArray(R"(<status seq="1" type="start"/>)");
    QTest::newRow("two elements") << QByteArray(
        R"(<command seq="1" type="start"><command seq="2" type="go"/></command>)");
    QTest::newRow("no seq") << QByteArray(R"(<command type="start"/>)");
    QTest::newRow("negative seq") << QByteArray(R"(<command seq="-1" type="start"/>)");
    QTest::newRow("seq beyond 64 bits")
        << QByteArray(R"(<command seq="18446744073709551616" type="start"/>)");
    QTest::newRow("seq with a sign") << QByteArray(R"(<command seq="+1" type="start"/>)");
    QTest::newRow("move_hand without z")
        << QByteArray(R"(<command seq="1" type="move_hand" x="0.3" y="0"/>)");
    QTest::newRow("move_hand NaN") << QByteArray(
        R"(<command seq="1" type="move_hand" x="nan" y="0" z="0"/>)");
    QTest::newRow("x on start") << QByteArray(R"(<command seq="1" type="start" x="1"/>)");
    QTest::newRow("text") << QByteArray(R"(<command seq="1" type="start">go</command>)");
    QTest::newRow("DTD") << QByteArray(
        R"(<!DOCTYPE command [<!ENTITY e "go">]><command seq="1" type="start"/>)");
    QTest::newRow("namespace") << QByteArray(R"(<command xmlns="urn:x" seq="1" type="start"/>)");
    QTest::newRow("duplicate attribute") << QByteArray(R"(<command seq="1" seq="2" type="start"/>)");
    QTest::newRow("not UTF-8") << QByteArray("<command seq=\"1\" type=\"st\xff\xfe\"/>");
  }
  void malformed() {
    QFETCH(QByteArray, body);
    QCOMPARE(decodeDatagram(signedCommand(body), kKey).verdict, Verdict::Malformed);
    QCOMPARE(decodeDatagram(body, {}).verdict, Verdict::Malformed);
  }

  void seqMustGrowStrictly() {
    ReplayGuard guard;
    QVERIFY(guard.accept(0));
    QVERIFY(!guard.accept(0));
    QVERIFY(guard.accept(5));
    QVERIFY(!guard.accept(4));
    QVERIFY(!guard.accept(5));
    QVERIFY(guard.accept(18446744073709551615ull));
    QVERIFY(!guard.accept(18446744073709551615ull));
  }

  void statusIsSignedAndEscaped() {
    LinkStatus s{"drinking", "waiting_for_mover", "a\"<b", true};
    const QByteArray framed = frameDatagram(statusBody(7, 42, s), kKey);
    QCOMPARE(framed.left(64), frameDatagram(framed.mid(65), kKey).left(64));
    QXmlStreamReader xml(framed.mid(65));
    QVERIFY(xml.readNextStartElement());
    QCOMPARE(xml.name(), QStringView(u"status"));
    QCOMPARE(xml.attributes().value("seq"), QStringView(u"7"));
    QCOMPARE(xml.attributes().value("ack"), QStringView(u"42"));
    QCOMPARE(xml.attributes().value("movement"), QStringView(u"a\"<b"));
    QCOMPARE(xml.attributes().value("estop"), QStringView(u"1"));
  }

  void specsAndKeys() {
    auto loop = parseLinkSpec("udp:127.0.0.1:9000");
    QVERIFY(loop && loop->loopback() && loop->port == 9000);
    QVERIFY(parseLinkSpec("udp:localhost:0")->loopback());
    QVERIFY(!parseLinkSpec("tcp:127.0.0.1:9000"));
    QVERIFY(!parseLinkSpec("udp:127.0.0.1:70000"));
    QVERIFY(!parseLinkSpec("udp:127.0.0.1:"));
    QVERIFY(!parseLinkSpec("udp:host.example:9000"));
    QVERIFY(!linkSpecFromOptions("udp:0.0.0.0:9000", {}));  // not loopback, no key: refused
    QTemporaryDir dir;
    const QString keyFile = dir.filePath("key");
    QFile f(keyFile);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("secret\n\n");  // one trailing newline is not part of the key, the second is
    f.close();
    auto keyed = linkSpecFromOptions("udp:0.0.0.0:9000", keyFile);
    QVERIFY2(keyed, keyed ? "" : keyed.error().c_str());
    QCOMPARE(keyed->key, QByteArray("secret\n"));
    QVERIFY(!linkSpecFromOptions("udp:127.0.0.1:9000", dir.filePath("missing")));
  }
};

QTEST_GUILESS_MAIN(TstLinkDatagram)
#include "tst_link_datagram.moc"
