// The incremental ScienceMode 4 frame finder: garbage, truncation, bit flips, a start byte seen twice
// before a stop, header bytes that look like start or stop bytes, oversized frames, byte-wise feeding.
#include "devices/sciencemode4/sm4_frame_finder.h"

#include <QtTest>

using namespace reachstim::sciencemode4;

namespace {

std::vector<Frame> feed(FrameFinder& finder, const Bytes& bytes) {
  std::vector<Frame> found;
  for (std::uint8_t b : bytes) {  // one byte at a time, as a slow line delivers them
    finder.feed({&b, 1});
    while (auto f = finder.take()) {
      found.push_back(std::move(*f));
    }
  }
  return found;
}

Bytes ack(int pn, std::uint8_t result = 0) {
  return encodeFrame(pn, Command::MlUpdateAck, Bytes{result}).value();
}

Bytes operator+(Bytes a, const Bytes& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

class TstSm4FrameFinder : public QObject {
  Q_OBJECT

 private slots:
  void framesAmongGarbage() {
    FrameFinder finder;
    const auto found =
        feed(finder, Bytes{0x00, 0x55, 0x0F, 0x81} + ack(1) + Bytes{0x12, 0x0F} + ack(2) + Bytes{0x99});
    QCOMPARE(int(found.size()), 2);
    QCOMPARE(found[0].packet_number, 1);
    QCOMPARE(found[1].packet_number, 2);
    QCOMPARE(finder.skipped(), std::uint64_t{7});
    QCOMPARE(finder.rejected(), std::uint64_t{0});
  }

  void truncatedFrameThenAWholeOne() {
    FrameFinder finder;
    const Bytes whole = ack(3);
    const Bytes cut(whole.begin(), whole.begin() + 7);  // a start byte seen twice before a stop
    const auto found = feed(finder, cut + ack(4));
    QCOMPARE(int(found.size()), 1);
    QCOMPARE(found[0].packet_number, 4);
    QCOMPARE(finder.rejected(), std::uint64_t{1});
    // Cut inside the header: the next start byte sits where a CRC value would; found on the second look.
    const Bytes cutHeader(whole.begin(), whole.begin() + 6);
    QCOMPARE(int(feed(finder, cutHeader + ack(6)).size()), 1);
    // Cut after the header: the data stop early at the next frame's start byte.
    const Bytes cutLate(whole.begin(), whole.end() - 2);
    QCOMPARE(int(feed(finder, cutLate + ack(5)).size()), 1);
  }

  void everySingleBitFlipIsDroppedOrStillCorrect() {
    const Bytes good =
        encodeFrame(17, Command::MlGetCurrentDataAck, Bytes{0, 4, 0x0F, 0x01, 0, 0, 0}).value();
    for (std::size_t i = 0; i < good.size(); ++i) {
      for (int bit = 0; bit < 8; ++bit) {
        Bytes bad = good;
        bad[i] ^= static_cast<std::uint8_t>(1U << bit);
        FrameFinder finder;
        const auto found = feed(finder, bad + ack(9));
        // The flipped frame never comes out; the next one always does.
        QVERIFY2(!found.empty() && found.back().packet_number == 9,
                 qPrintable(QString("byte %1 bit %2").arg(i).arg(bit)));
        QCOMPARE(int(found.size()), 1);
      }
    }
  }

  void headerValuesThatLookLikeFrameBytes() {
    // Find frames whose CRC bytes go out as 0xF0 or 0x0F (value 0xA5 or 0x5A, ^0x55).
    int seen = 0;
    FrameFinder finder;
    for (int pn = 0; pn < 64; ++pn) {
      for (int result = 0; result < 256 && seen < 6; ++result) {
        const Bytes f = ack(pn, static_cast<std::uint8_t>(result));
        if (f[6] == 0xF0 || f[8] == 0xF0 || f[6] == 0x0F || f[8] == 0x0F) {
          ++seen;
          const auto found = feed(finder, f);
          QCOMPARE(int(found.size()), 1);
          QCOMPARE(int(found[0].data[0]), result);
        }
      }
    }
    QVERIFY(seen >= 2);
    QCOMPARE(finder.rejected(), std::uint64_t{0});
  }

  void oversizedFrameIsDropped() {
    FrameFinder finder;
    Bytes endless{0xF0, 0x81, 0x55, 0x81, 0x55, 0x81, 0x55, 0x81, 0x55};
    endless.resize(1500, 0x11);
    QVERIFY(feed(finder, endless + ack(2)).size() == 1);
    QVERIFY(finder.rejected() >= 1);
  }
};

QTEST_APPLESS_MAIN(TstSm4FrameFinder)
#include "tst_sm4_frame_finder.moc"
