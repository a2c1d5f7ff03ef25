// ScienceMode 1 encoder and decoder (docs/SCIENCEMODE.md section 5). The init is checked against the
// golden bytes of the protocol description's worked example; every other expected byte is derived below
// by hand from the field definitions (ident, checksum, fields MSB-first over 7 bits per byte, start bit 7
// on byte 1 only), not copied from an example.
#include "devices/sciencemode1/sm1_protocol.h"

#include <QtTest>

#include <cmath>
#include <vector>

using namespace reachstim;
using namespace reachstim::sciencemode1;

namespace {

std::vector<int> bytesOf(const Packet& p) {
  return {p.bytes.begin(), p.bytes.begin() + static_cast<std::ptrdiff_t>(p.size)};
}

}  // namespace

class TstSm1Protocol : public QObject {
  Q_OBJECT

 private slots:
  void initMatchesTheGoldenExample() {
    // Main_Time 98 (50 ms), Group_Time 7 (5 ms), N_Factor 1, channels 1, 2, 5 active, channel 5
    // low-frequency.
    ChannelListInit init;
    init.channel_stim = 0x13;
    init.channel_lf = 0x10;
    init.n_factor = 1;
    init.group_time = 7;
    init.main_time = 98;
    auto p = encodeInit(init);
    QVERIFY2(p.ok(), p.ok() ? "" : p.error().c_str());
    QCOMPARE(bytesOf(*p), (std::vector<int>{0x94, 0x44, 0x62, 0x00, 0x70, 0x62}));
  }

  void reachstimInitIs25HzOnChannels1To4() {
    // Fields: ident 00, check (0 + 0x0F + 0 + 9 + 78) % 8 = 102 % 8 = 6 = 110, N 000, S 00001111,
    // L 00000000, X 00, G 01001, M 00001001110 (78). Bit string in 7-bit groups:
    //   0011000 | 0000011 | 1100000 | 0000001 | 0010000 | 1001110
    //   -> 0x98 (start bit) 0x03 0x60 0x01 0x10 0x4E
    const ChannelListInit init = reachstimChannelList();
    QCOMPARE(init.main_time * 0.5 + 1.0, 40.0);  // t1 = 40 ms: 25 Hz (paper 2.3)
    auto p = encodeInit(init);
    QVERIFY(p.ok());
    QCOMPARE(bytesOf(*p), (std::vector<int>{0x98, 0x03, 0x60, 0x01, 0x10, 0x4E}));
  }

  void channelMappingFollowsTheMuscleOrder() {
    QCOMPARE(channelOf(Muscle::Biceps), 1);
    QCOMPARE(channelOf(Muscle::DeltoidAnterior), 2);
    QCOMPARE(channelOf(Muscle::DeltoidPosterior), 3);
    QCOMPARE(channelOf(Muscle::DeltoidMedial), 4);
    QCOMPARE(int(reachstimChannelList().channel_stim), 0x0F);
  }

  void updateOfFourChannels() {
    // Each channel 200 us, 20 mA, single: check (4 x 220) % 32 = 880 % 32 = 16 -> 1 01 10000 = 0xB0;
    // per channel: 0 00 000 P8 P7 (200 = 0 1100 1000 -> P8 0, P7 1) = 0x01, P6..P0 = 1001000 = 0x48,
    // current 20 = 0x14.
    const std::vector<ChannelPulse> pulses(4, ChannelPulse{200, 20});
    auto p = encodeUpdate(pulses);
    QVERIFY(p.ok());
    QCOMPARE(bytesOf(*p), (std::vector<int>{0xB0, 0x01, 0x48, 0x14, 0x01, 0x48, 0x14, 0x01, 0x48, 0x14, 0x01,
                                            0x48, 0x14}));
    // All zero keeps the list running without output: check 0 -> 0xA0, then zeros.
    auto zero = encodeUpdate(std::vector<ChannelPulse>(4));
    QVERIFY(zero.ok());
    QCOMPARE(bytesOf(*zero), (std::vector<int>{0xA0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}));
  }

  void updateAtTheUpperBoundsAndWithADoublet() {
    // 500 us, 126 mA: check (500 + 126) % 32 = 626 % 32 = 18 = 10010 -> 0xB2; 500 = 1 1111 0100:
    // P8 P7 = 11 -> 0x03, P6..P0 = 1110100 = 0x74; 126 = 0x7E.
    auto top = encodeUpdate(std::vector<ChannelPulse>{{500, 126}});
    QVERIFY(top.ok());
    QCOMPARE(bytesOf(*top), (std::vector<int>{0xB2, 0x03, 0x74, 0x7E}));
    // Doublet (mode 1), 300 us, 40 mA: check (1 + 300 + 40) % 32 = 21 = 10101 -> 0xB5; 300 = 1 0010 1100:
    // 0 01 000 10 = 0x22, 0101100 = 0x2C; 40 = 0x28.
    auto doublet = encodeUpdate(std::vector<ChannelPulse>{{300, 40, PulseGroup::Doublet}});
    QVERIFY(doublet.ok());
    QCOMPARE(bytesOf(*doublet), (std::vector<int>{0xB5, 0x22, 0x2C, 0x28}));
  }

  void stopAndSinglePulse() {
    // Stop: ident 10, checksum 0 -> 1 10 00000.
    QCOMPARE(bytesOf(encodeStop()), (std::vector<int>{0xC0}));
    // Channel 3 (number 2), 200 us, 120 mA: check (2 + 200 + 120) % 32 = 2 -> 1 11 00010 = 0xE2;
    // 0 010 00 01 = 0x21 (number, X, P8 P7); 0x48; 120 = 0x78.
    auto p = encodeSinglePulse(3, ChannelPulse{200, 120});
    QVERIFY(p.ok());
    QCOMPARE(bytesOf(*p), (std::vector<int>{0xE2, 0x21, 0x48, 0x78}));
    // Channel 1, 100 us, 10 mA: check 110 % 32 = 14 -> 0xEE; 0x00; 100 = 0x64; 10 = 0x0A.
    auto q = encodeSinglePulse(1, ChannelPulse{100, 10});
    QVERIFY(q.ok());
    QCOMPARE(bytesOf(*q), (std::vector<int>{0xEE, 0x00, 0x64, 0x0A}));
  }

  void onlyTheFirstByteHasBit7() {
    std::vector<ChannelPulse> pulses(8, ChannelPulse{500, 126});
    auto p = encodeUpdate(pulses);
    QVERIFY(p.ok());
    QCOMPARE(int(p->size), 25);
    QVERIFY(p->bytes[0] & 0x80);
    for (std::size_t i = 1; i < p->size; ++i) {
      QVERIFY2(!(p->bytes[i] & 0x80), qPrintable(QString("byte %1").arg(i + 1)));
    }
  }

  void invalidPulsesAreRefusedBeforeEncoding_data() {
    QTest::addColumn<int>("width");
    QTest::addColumn<int>("current");
    QTest::newRow("width below 20 us") << 19 << 20;
    QTest::newRow("width above 500 us") << 501 << 20;
    QTest::newRow("negative width") << -1 << 20;
    QTest::newRow("current 127 mA") << 200 << 127;
    QTest::newRow("odd current") << 200 << 25;
    QTest::newRow("negative current") << 200 << -2;
  }
  void invalidPulsesAreRefusedBeforeEncoding() {
    QFETCH(int, width);
    QFETCH(int, current);
    auto update = encodeUpdate(std::vector<ChannelPulse>{{200, 20}, {width, current}});
    QVERIFY(!update.ok());
    QVERIFY2(update.error().find("list entry 2") != std::string::npos, update.error().c_str());
    QVERIFY(!encodeSinglePulse(1, ChannelPulse{width, current}).ok());
  }

  void invalidCommandsAreRefused() {
    QVERIFY(!encodeUpdate(std::vector<ChannelPulse>{}).ok());
    QVERIFY(!encodeUpdate(std::vector<ChannelPulse>(9)).ok());
    QVERIFY(!encodeSinglePulse(0, ChannelPulse{}).ok());
    QVERIFY(!encodeSinglePulse(9, ChannelPulse{}).ok());
    ChannelListInit init = reachstimChannelList();
    init.channel_stim = 0;
    QVERIFY(!encodeInit(init).ok());
    init = reachstimChannelList();
    init.channel_lf = 0x10;  // channel 5 is not in the list
    QVERIFY(!encodeInit(init).ok());
    init = reachstimChannelList();
    init.n_factor = 8;
    QVERIFY(!encodeInit(init).ok());
    init = reachstimChannelList();
    init.group_time = 8;  // 5.5 ms < 4 channels x 1.5 ms
    auto shortGroup = encodeInit(init);
    QVERIFY(!shortGroup.ok());
    QVERIFY2(shortGroup.error().find("1.5 ms per channel") != std::string::npos, shortGroup.error().c_str());
    init = reachstimChannelList();
    init.main_time = 12;  // t1 7 ms < t2 6 ms + 1.5 ms
    QVERIFY(!encodeInit(init).ok());
    init.main_time = 2046;
    QVERIFY(!encodeInit(init).ok());
  }

  void acknowledgements() {
    // Bits 7..6 the ident, bit 0 OK; everything else (other commands, garbage) is Unknown.
    int positive = 0, negative = 0;
    for (int b = 0; b < 256; ++b) {
      const Ack a = decodeAck(static_cast<std::uint8_t>(b), Command::Update);
      positive += a == Ack::Positive ? 1 : 0;
      negative += a == Ack::Negative ? 1 : 0;
    }
    QCOMPARE(positive, 1);
    QCOMPARE(negative, 1);
    QCOMPARE(decodeAck(0x41, Command::Update), Ack::Positive);
    QCOMPARE(decodeAck(0x40, Command::Update), Ack::Negative);
    QCOMPARE(decodeAck(0x01, Command::Init), Ack::Positive);
    QCOMPARE(decodeAck(0x00, Command::Init), Ack::Negative);
    QCOMPARE(decodeAck(0x81, Command::Stop), Ack::Positive);
    QCOMPARE(decodeAck(0xC1, Command::SinglePulse), Ack::Positive);
    QCOMPARE(decodeAck(0x41, Command::Stop), Ack::Unknown);  // an update's ack never answers a stop
    // Every single bit flip of a positive update ack is Unknown, except bit 0, which reads as an error
    // (the safe side).
    for (int bit = 1; bit < 8; ++bit) {
      QCOMPARE(decodeAck(static_cast<std::uint8_t>(0x41 ^ (1 << bit)), Command::Update), Ack::Unknown);
    }
    QCOMPARE(decodeAck(0x41 ^ 1, Command::Update), Ack::Negative);
  }

  void chargeToDevicePulse() {
    // 10 uC = 10000 nC: pw = sqrt(10000 * 500 / 127) = 198.4 us, I = sqrt(10000 * 127 / 500) = 50.4 mA,
    // rounded down to the device steps: 198 us, 50 mA.
    auto p = pulseForCharge(10.0, 20.0);
    QVERIFY(p.ok());
    QCOMPARE(p->pulse_width_us, 198);
    QCOMPARE(p->current_mA, 50);
    auto top = pulseForCharge(63.5, 63.5);
    QVERIFY(top.ok());
    QCOMPARE(top->pulse_width_us, 500);
    QCOMPARE(top->current_mA, 126);
    auto none = pulseForCharge(0.0, 20.0);
    QVERIFY(none.ok());
    QCOMPARE(none->pulse_width_us, 0);
    QCOMPARE(none->current_mA, 0);
    auto tiny = pulseForCharge(0.05, 20.0);  // pw 19.8 us: below the shortest pulse, so no pulse
    QVERIFY(tiny.ok());
    QCOMPARE(tiny->pulse_width_us, 0);
    // Never more than commanded, and every result is encodable.
    for (double q = 0.0; q <= 63.5; q += 0.05) {
      auto r = pulseForCharge(q, 63.5);
      QVERIFY(r.ok());
      QVERIFY(r->pulse_width_us * r->current_mA / 1000.0 <= q + 1e-12);
      QVERIFY(*pulseProblem(*r) == '\0');
      QVERIFY(encodeUpdate(std::vector<ChannelPulse>{*r}).ok());
    }
  }

  void invalidChargesAreRefused() {
    auto nan = pulseForCharge(std::nan(""), 20.0);
    QVERIFY(!nan.ok());
    QVERIFY(nan.error().find("not a number") != std::string::npos);
    QVERIFY(!pulseForCharge(10.0, std::nan("")).ok());
    QVERIFY(!pulseForCharge(-1.0, 20.0).ok());
    auto over = pulseForCharge(25.0, 20.0);
    QVERIFY(!over.ok());
    QVERIFY2(over.error().find("calibrated maximum 20") != std::string::npos, over.error().c_str());
    auto device = pulseForCharge(64.0, 70.0);
    QVERIFY(!device.ok());
    QVERIFY2(device.error().find("device limit 63.5") != std::string::npos, device.error().c_str());
  }
};

QTEST_APPLESS_MAIN(TstSm1Protocol)
#include "tst_sm1_protocol.moc"
