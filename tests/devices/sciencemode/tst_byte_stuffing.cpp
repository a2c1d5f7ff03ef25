// The shared ScienceMode byte stuffing: the documented example (0xF0 -> 81 A5), every byte value
// through a round trip, and the torn frames unstuff() must refuse.
#include "devices/sciencemode/byte_stuffing.h"

#include <QtTest>

using namespace reachstim::sciencemode;

class TstByteStuffing : public QObject {
  Q_OBJECT

 private slots:
  void specialBytesAreEscapedWithTheKey() {
    std::vector<std::uint8_t> out;
    appendStuffed(out, 0xF0);
    appendStuffed(out, 0x0F);
    appendStuffed(out, 0x81);
    appendStuffed(out, 0x42);
    const std::vector<std::uint8_t> expected{0x81, 0xA5, 0x81, 0x5A, 0x81, 0xD4, 0x42};
    QCOMPARE(out, expected);
  }

  void forcedStuffingEscapesAnyByte() {
    std::vector<std::uint8_t> out;
    appendForcedStuffed(out, 0x00);  // SM2's length and checksum are always sent this way
    const std::vector<std::uint8_t> expected{0x81, 0x55};
    QCOMPARE(out, expected);
  }

  void everyByteSurvivesTheRoundTrip() {
    std::vector<std::uint8_t> plain, stuffed;
    for (int b = 0; b < 256; ++b) {
      plain.push_back(static_cast<std::uint8_t>(b));
      appendStuffed(stuffed, static_cast<std::uint8_t>(b));
    }
    QCOMPARE(stuffed.size(), plain.size() + 3);
    for (std::uint8_t b : stuffed) {
      QVERIFY(b != kStartByte && b != kStopByte);
    }
    const auto back = unstuff(stuffed);
    QVERIFY(back.has_value());
    QCOMPARE(*back, plain);
  }

  void tornFramesAreRefused() {
    const std::vector<std::uint8_t> endsInEscape{0x01, 0x81};
    QVERIFY(!unstuff(endsInEscape).has_value());
    const std::vector<std::uint8_t> rawStart{0x01, 0xF0, 0x02};
    QVERIFY(!unstuff(rawStart).has_value());
    const std::vector<std::uint8_t> rawStop{0x0F};
    QVERIFY(!unstuff(rawStop).has_value());
  }
};

QTEST_APPLESS_MAIN(TstByteStuffing)
#include "tst_byte_stuffing.moc"
