// ScienceMode 4 frames, the mid and low level encoders and the acknowledgement decoders against every
// ScienceMode 3/4 test vector of docs/SCIENCEMODE.md 7.6 (the protocol document's examples and the
// computed ones), and the refusals before encoding.
#include "devices/sciencemode4/sm4_protocol.h"

#include <QtTest>

#include <cmath>
#include <sstream>
#include <string>

using namespace reachstim;
using namespace reachstim::sciencemode4;

namespace {

Bytes hex(const char* text) {
  Bytes out;
  std::istringstream in(text);
  std::string byte;
  while (in >> byte) {
    out.push_back(static_cast<std::uint8_t>(std::stoul(byte, nullptr, 16)));
  }
  return out;
}

ChannelConfig config(int ramp, double period_ms, std::vector<Point> points) {
  return ChannelConfig{true, ramp, period_ms, std::move(points)};
}

}  // namespace

class TstSm4Protocol : public QObject {
  Q_OBJECT

 private slots:
  void crcIsXmodem() {
    const std::string check = "123456789";
    QCOMPARE(crc16(Bytes(check.begin(), check.end())), std::uint16_t{0x31C3});
  }

  void lowLevelVectors() {
    QCOMPARE(encodeLlInit(0, 0).value(), hex("F0 81 55 81 58 81 55 81 55 00 00 00 0F"));  // 1
    const std::vector<Point> three{{250, 20.0}, {100, 0.0}, {250, -20.0}};
    QCOMPARE(encodeLlChannelConfig(1, true, 0, 0, three).value(),  // 2: 0x0F in a point is stuffed
             hex("F0 81 55 81 4E 81 D3 81 AF 04 02 82 81 5A A5 50 00 06 44 B0 00 81 5A A4 10 00 0F"));
    QCOMPARE(encodeLlStop(2), hex("F0 81 55 81 59 81 9C 81 78 08 04 0F"));  // 3
    const std::vector<Point> strong{{500, 127.0}, {100, 0.0}, {500, -127.0}};
    QCOMPARE(encodeLlChannelConfig(7, true, 0, 0, strong).value(),  // 10
             hex("F0 81 55 81 4C 81 19 81 1B 1C 02 82 1F 48 A8 00 06 44 B0 00 1F 40 B8 00 0F"));
    QCOMPARE(encodeLlInit(1, 4).value(), hex("F0 81 55 81 58 81 08 81 9D 04 00 08 0F"));  // 11: 90 V
  }

  void midLevelVectors() {
    QCOMPARE(encodeMlInit(0, false), hex("F0 81 55 81 58 81 75 81 29 00 1E 00 0F"));  // 4
    const std::vector<ChannelConfig> two{
        config(3, 20.0, {{200, 20.0}, {100, 0.0}, {200, -20.0}}),
        config(3, 10.0, {{100, 10.0}, {100, 0.0}, {100, -10.0}}),
    };
    QCOMPARE(
        encodeMlUpdate(1, two).value(),  // 5
        hex("F0 81 55 81 7E 81 5D 81 42 04 20 03 23 00 50 0C 85 50 00 06 44 B0 00 0C 84 10 00 23 00 28 06 45 "
            "00 00 06 44 B0 00 06 44 60 00 0F"));
    QCOMPARE(encodeMlGetCurrentData(2, DataSelection::Stimulation),
             hex("F0 81 55 81 58 81 16 81 94 08 24 02 0F"));
    QCOMPARE(encodeMlStop(3), hex("F0 81 55 81 59 81 14 81 18 0C 22 0F"));  // 7
    // 8: packet number 60 makes the first command byte 0xF0, which is stuffed.
    QCOMPARE(encodeMlGetCurrentData(60, DataSelection::Stimulation),
             hex("F0 81 55 81 5B 81 42 81 D5 81 A5 24 02 0F"));
    // 9: ReachStim's own pulse on channel 1 only: 200 us at 20 mA, 100 us pause, 40 ms, no ramp.
    const std::array<Pulse, kReachstimChannels> red{Pulse{200, 20.0}, Pulse{}, Pulse{}, Pulse{}};
    QCOMPARE(encodeReachstimUpdate(5, red).value(),
             hex("F0 81 55 81 49 81 FA 81 35 14 20 01 20 00 A0 0C 85 50 00 06 44 B0 00 0C 84 10 00 0F"));
  }

  void everyVectorDecodesBack() {
    const Bytes update = encodeMlUpdate(1, std::vector<ChannelConfig>{config(0, 40.0, {{10, 1.5}})}).value();
    auto frame = decodeFrame(update);
    QVERIFY2(frame.ok(), frame.ok() ? "" : frame.error().c_str());
    QCOMPARE(frame->packet_number, 1);
    QCOMPARE(frame->command, Command::MlUpdate);
    auto wrapped = decodeFrame(hex("F0 81 55 81 5B 81 42 81 D5 81 A5 24 02 0F"));
    QVERIFY(wrapped.ok());
    QCOMPARE(wrapped->packet_number, 60);
    QCOMPARE(wrapped->command, Command::MlGetCurrentData);
    QCOMPARE(wrapped->data, Bytes{2});
    Bytes flipped = hex("F0 81 55 81 59 81 14 81 18 0C 22 0F");
    flipped[10] ^= 0x04;
    QVERIFY(!decodeFrame(flipped).ok());  // CRC
    Bytes shorter = hex("F0 81 55 81 58 81 16 81 94 08 24 02 0F");
    shorter.erase(shorter.begin() + 11);
    QVERIFY(!decodeFrame(shorter).ok());  // length
  }

  void reachstimUpdateForFourChannels() {
    const std::array<Pulse, kReachstimChannels> pulses{Pulse{198, 50.0}, Pulse{}, Pulse{140, 35.5},
                                                       Pulse{500, 127.0}};
    auto frame = decodeFrame(encodeReachstimUpdate(9, pulses).value());
    QVERIFY(frame.ok());
    QCOMPARE(int(frame->data[0]), 0x0D);  // channels 1, 3, 4; the zero pulse's channel is off
    QCOMPARE(frame->data.size(), std::size_t{1 + 3 * (3 + 3 * 4)});
    QCOMPARE(int(frame->data[1]), 0x20);                        // three points, no ramp
    QCOMPARE((frame->data[2] << 8 | frame->data[3]) >> 1, 80);  // 40 ms in 0.5 ms
    // Channel 4's first point: 500 us (0x1F4), 2 * 127 + 300 = 554 (0x22A).
    const std::size_t p = 1 + 2 * 15 + 3;
    QCOMPARE((frame->data[p] << 4) | (frame->data[p + 1] >> 4), 500);
    QCOMPARE(((frame->data[p + 1] & 0x0F) << 6) | (frame->data[p + 2] >> 2), 554);
  }

  void refusedBeforeEncoding() {
    QVERIFY(!encodeReachstimUpdate(0, {Pulse{10, 20.0}, Pulse{}, Pulse{}, Pulse{}}).ok());   // under 20 us
    QVERIFY(!encodeReachstimUpdate(0, {Pulse{501, 20.0}, Pulse{}, Pulse{}, Pulse{}}).ok());  // over 500 us
    QVERIFY(!encodeReachstimUpdate(0, {Pulse{200, 128.0}, Pulse{}, Pulse{}, Pulse{}}).ok());
    QVERIFY(!encodeReachstimUpdate(0, {Pulse{200, 20.25}, Pulse{}, Pulse{}, Pulse{}}).ok());
    QVERIFY(!encodeReachstimUpdate(0, {Pulse{200, std::nan("")}, Pulse{}, Pulse{}, Pulse{}}).ok());
    QVERIFY(!encodeMlUpdate(0, std::vector<ChannelConfig>{config(0, 40.0, {{4096, 1.0}})}).ok());
    QVERIFY(!encodeMlUpdate(0, std::vector<ChannelConfig>{config(0, 40.0, {{100, 131.0}})}).ok());
    QVERIFY(!encodeMlUpdate(0, std::vector<ChannelConfig>{config(16, 40.0, {{100, 1.0}})}).ok());
    QVERIFY(!encodeMlUpdate(0, std::vector<ChannelConfig>{config(0, 40.25, {{100, 1.0}})}).ok());
    QVERIFY(!encodeMlUpdate(0, std::vector<ChannelConfig>{config(0, 40.0, {})}).ok());
    QVERIFY(!encodeMlUpdate(0, std::vector<ChannelConfig>(9)).ok());
    QVERIFY(!encodeFrame(64, Command::MlStop, {}).ok());
    QVERIFY(!encodeLlInit(0, 7).ok());
  }

  void chargeSplitAsThePaper() {
    // 10 uC -> sqrt(10000 * 500 / 127) = 198.4 us, sqrt(10000 * 127 / 500) = 50.40 mA -> 198 us, 50 mA.
    auto p = pulseForCharge(10.0, 20.0);
    QVERIFY(p.ok());
    QCOMPARE(p->phase_us, 198);
    QCOMPARE(p->current_mA, 50.0);
    // 5 uC -> 140.3 us, 35.64 mA -> 35.5 mA (0.5 mA steps; SM1 would send 34 mA).
    QCOMPARE(pulseForCharge(5.0, 63.5)->current_mA, 35.5);
    QCOMPARE(pulseForCharge(63.5, 63.5)->current_mA, 127.0);
    QCOMPARE(pulseForCharge(0.05, 63.5)->phase_us, 0);  // 19.8 us: no pulse
    for (double q = 0.0; q <= 63.5; q += 0.05) {
      auto r = pulseForCharge(q, 63.5);
      QVERIFY(r.ok());
      QVERIFY(r->phase_us * r->current_mA / 1000.0 <= q + 1e-12);
      QVERIFY(*pulseProblem(*r) == '\0');
    }
    auto over = pulseForCharge(25.0, 20.0);
    QVERIFY(!over.ok());
    QVERIFY2(over.error().find("calibrated maximum 20") != std::string::npos, over.error().c_str());
    QVERIFY(!pulseForCharge(64.0, 70.0).ok());
    QVERIFY(!pulseForCharge(-1.0, 20.0).ok());
    QVERIFY(!pulseForCharge(std::nan(""), 20.0).ok());
  }

  void acknowledgementsAndResults() {
    const auto ackFrame = [](int pn, Command c, Bytes data) {
      return decodeFrame(encodeFrame(pn, c, data).value()).value();
    };
    auto ok = decodeAck(ackFrame(5, Command::MlUpdateAck, {0}));
    QVERIFY(ok.ok());
    QCOMPARE(ok->packet_number, 5);
    QCOMPARE(ok->command, Command::MlUpdateAck);
    QCOMPARE(int(ok->result), 0);
    for (int code : {2, 10, 16, 28}) {
      auto r = decodeAck(ackFrame(1, Command::MlUpdateAck, {static_cast<std::uint8_t>(code)}));
      QCOMPARE(int(r->result), code);
    }
    QCOMPARE(std::string(resultName(2)), std::string("parameter error"));
    QCOMPARE(std::string(resultName(10)), std::string("electrode error"));
    QCOMPARE(std::string(resultName(16)), std::string("pulse timeout"));
    QCOMPARE(std::string(resultName(28)), std::string("pulse low current"));
    QVERIFY(isDeviceFault(10) && isDeviceFault(16) && isDeviceFault(28));
    QVERIFY(!isDeviceFault(0) && !isDeviceFault(2) && !isDeviceFault(7));
    QVERIFY(!decodeAck(ackFrame(1, Command::MlStopAck, {})).ok());
    QCOMPARE(int(decodeAck(ackFrame(1, Command::UnknownCommand, {}))->result), 11);
    // Channel states: channels 1 and 2 stimulating; 2 electrode error, 3 timeout, 4 low current.
    auto states =
        decodeChannelStates(ackFrame(3, Command::MlGetCurrentDataAck, {0, 4, 0x03, 0x10, 0x32, 0, 0}));
    QVERIFY(states.ok());
    QVERIFY(states->stimulating[0] && states->stimulating[1] && !states->stimulating[2]);
    QCOMPARE(int(states->state[0]), int(ChannelState::Ok));
    QCOMPARE(int(states->state[1]), int(ChannelState::ElectrodeError));
    QCOMPARE(int(states->state[2]), int(ChannelState::Timeout));
    QCOMPARE(int(states->state[3]), int(ChannelState::LowCurrent));
    QVERIFY(!decodeChannelStates(ackFrame(3, Command::MlGetCurrentDataAck, {0, 2, 0})).ok());
  }
};

QTEST_APPLESS_MAIN(TstSm4Protocol)
#include "tst_sm4_protocol.moc"
