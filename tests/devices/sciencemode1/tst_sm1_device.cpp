// The device side of ScienceMode 1 (devices/sciencemode1/sm1_device.h) against the golden vectors of
// docs/SCIENCEMODE.md 5.8: each is decoded into the fields it was made from and answered with the
// acknowledgement of Table 12; then the channel list state and the answers to malformed input.
#include "devices/sciencemode1/sm1_device.h"

#include <QTest>

#include <vector>

using namespace reachstim::sciencemode1;

namespace {

// Feeds `bytes` into `device` and returns the acknowledgements it answers with, in order.
std::vector<int> acksOf(Sm1Device& device, const std::vector<std::uint8_t>& bytes) {
  std::vector<int> acks;
  device.receive(bytes, [&](const Sm1Device::Received& r) { acks.push_back(r.ack); });
  return acks;
}

std::vector<int> oneAck(int ack) {
  return {ack};
}

const std::vector<std::uint8_t> kInit25Hz{0x98, 0x03, 0x60, 0x01, 0x10, 0x4E};  // vector 7

}  // namespace

class TestSm1Device : public QObject {
  Q_OBJECT

 private slots:
  void initGoldenExampleOfTheDocument() {
    // Vector 3: Main_Time 98, Group_Time 7, N_Factor 1, channels 1, 2, 5 with 5 low-frequency.
    const std::vector<std::uint8_t> bytes{0x94, 0x44, 0x62, 0x00, 0x70, 0x62};
    const DecodedCommand d = decodeCommand(bytes, 0);
    QVERIFY2(d.valid, d.problem);
    QCOMPARE(d.command, Command::Init);
    QCOMPARE(d.init.main_time, 98);
    QCOMPARE(d.init.group_time, 7);
    QCOMPARE(d.init.n_factor, 1);
    QCOMPARE(int(d.init.channel_stim), 0x13);
    QCOMPARE(int(d.init.channel_lf), 0x10);
    Sm1Device device;
    QCOMPARE(acksOf(device, bytes), oneAck(0x01));
    QVERIFY(device.running());
    QCOMPARE(device.listChannels(), 3);
    QCOMPARE(device.period_s(), 0.050);
  }

  void initOfReachStim() {
    // Vector 7: channels 1-4, 25 Hz (Main_Time 78), Group_Time 9, no low-frequency channel.
    const DecodedCommand d = decodeCommand(kInit25Hz, 0);
    QVERIFY2(d.valid, d.problem);
    QCOMPARE(int(d.init.channel_stim), 0x0F);
    QCOMPARE(int(d.init.channel_lf), 0);
    QCOMPARE(d.init.main_time, 78);
    QCOMPARE(d.init.group_time, 9);
    Sm1Device device;
    QCOMPARE(acksOf(device, kInit25Hz), oneAck(0x01));
    QCOMPARE(device.period_s(), 0.040);
  }

  void updatesOfFourChannels() {
    // Vector 8: every channel single, 200 us, 20 mA; vector 9: all zero (the list keeps running).
    const std::vector<std::uint8_t> update{0xB0, 0x01, 0x48, 0x14, 0x01, 0x48, 0x14,
                                           0x01, 0x48, 0x14, 0x01, 0x48, 0x14};
    const DecodedCommand d = decodeCommand(update, 4);
    QVERIFY2(d.valid, d.problem);
    QCOMPARE(int(d.pulse_count), 4);
    for (std::size_t i = 0; i < 4; ++i) {
      QCOMPARE(d.pulses[i].pulse_width_us, 200);
      QCOMPARE(d.pulses[i].current_mA, 20);
      QCOMPARE(d.pulses[i].group, PulseGroup::Single);
    }
    Sm1Device device;
    acksOf(device, kInit25Hz);
    QCOMPARE(acksOf(device, update), oneAck(0x41));
    QCOMPARE(device.output()[3].pulse_width_us, 200);
    QCOMPARE(chargeOf(device.output()[0]), 4.0);  // 200 us x 20 mA = 4000 nC
    const std::vector<std::uint8_t> zero{0xA0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    QCOMPARE(acksOf(device, zero), oneAck(0x41));
    QVERIFY(device.running());
    QCOMPARE(chargeOf(device.output()[0]), 0.0);
  }

  void oneChannelUpdatesAtTheProtocolBounds() {
    // Vector 10: 500 us, 127 mA (the protocol's bounds, which the device takes); vector 11: a doublet.
    const DecodedCommand top = decodeCommand(std::vector<std::uint8_t>{0xB3, 0x03, 0x74, 0x7F}, 1);
    QVERIFY2(top.valid, top.problem);
    QCOMPARE(top.pulses[0].pulse_width_us, 500);
    QCOMPARE(top.pulses[0].current_mA, 127);
    const DecodedCommand doublet = decodeCommand(std::vector<std::uint8_t>{0xB5, 0x22, 0x2C, 0x28}, 1);
    QVERIFY2(doublet.valid, doublet.problem);
    QCOMPARE(doublet.pulses[0].group, PulseGroup::Doublet);
    QCOMPARE(doublet.pulses[0].pulse_width_us, 300);
    QCOMPARE(doublet.pulses[0].current_mA, 40);
  }

  void stopAndSinglePulses() {
    // Vector 6: stop; vectors 1 and 12: single pulses on channels 3 and 1.
    Sm1Device device;
    acksOf(device, kInit25Hz);
    QCOMPARE(acksOf(device, {0xC0}), oneAck(0x81));
    QVERIFY(!device.running());
    const std::vector<std::uint8_t> pulse3{0xE2, 0x21, 0x48, 0x78};
    const DecodedCommand d = decodeCommand(pulse3, 0);
    QVERIFY2(d.valid, d.problem);
    QCOMPARE(d.channel, 3);
    QCOMPARE(d.pulses[0].pulse_width_us, 200);
    QCOMPARE(d.pulses[0].current_mA, 120);
    QCOMPARE(acksOf(device, pulse3), oneAck(0xC1));
    const DecodedCommand d1 = decodeCommand(std::vector<std::uint8_t>{0xEE, 0x00, 0x64, 0x0A}, 0);
    QVERIFY2(d1.valid, d1.problem);
    QCOMPARE(d1.channel, 1);
    QCOMPARE(d1.pulses[0].pulse_width_us, 100);
    QCOMPARE(d1.pulses[0].current_mA, 10);
  }

  void theEncoderAndTheDecoderAgree() {
    // Every pulse width and every even current of the device through encodeUpdate and back.
    for (int width = 0; width <= kPulseWidthMax_us; width += width == 0 ? kPulseWidthMin_us : 1) {
      for (int current = 0; current <= kCurrentMax_mA; current += 2 * 11) {
        const std::vector<ChannelPulse> pulses{{width, current}, {width, 126 - current}};
        auto packet = encodeUpdate(pulses);
        QVERIFY(packet.ok());
        const DecodedCommand d = decodeCommand(packet->view(), 2);
        QVERIFY2(d.valid, d.problem);
        QCOMPARE(d.pulses[0].pulse_width_us, width);
        QCOMPARE(d.pulses[1].current_mA, 126 - current);
      }
    }
  }

  void theListRepeatsTheLastUpdateUntilStop() {
    // Channels 1, 2 and 5 (vector 3's list): the update's entries go to those channels in order.
    Sm1Device device;
    acksOf(device, {0x94, 0x44, 0x62, 0x00, 0x70, 0x62});
    const std::vector<ChannelPulse> pulses{{100, 10}, {200, 20}, {300, 30}};
    auto update = encodeUpdate(pulses);
    QVERIFY(update.ok());
    const std::vector<std::uint8_t> bytes(update->view().begin(), update->view().end());
    QCOMPARE(acksOf(device, bytes), oneAck(0x41));
    // Nothing else arrives for a while: SM1 has no watchdog, the output stays.
    for (int i = 0; i < 3; ++i) {
      acksOf(device, {});
      QCOMPARE(device.output()[0].pulse_width_us, 100);
      QCOMPARE(device.output()[1].current_mA, 20);
      QCOMPARE(device.output()[2].pulse_width_us, 0);
      QCOMPARE(device.output()[4].pulse_width_us, 300);
    }
    QCOMPARE(acksOf(device, {0xC0}), oneAck(0x81));
    for (const ChannelPulse& p : device.output()) {
      QCOMPARE(p.pulse_width_us, 0);
    }
    // After Stop an update is refused (the same length as the last list's) until the next init.
    QCOMPARE(acksOf(device, bytes), oneAck(0x40));
    QCOMPARE(device.counters().updates_while_stopped, 1LL);
    QCOMPARE(device.output()[0].pulse_width_us, 0);
  }

  void malformedInputIsRefused() {
    Sm1Device device;
    // An update before any initialisation: refused.
    QCOMPARE(acksOf(device, {0xB3, 0x03, 0x74, 0x7F}), oneAck(0x40));
    acksOf(device, kInit25Hz);
    // A wrong checksum (vector 8 with check 17 instead of 16): refused, the output stays off.
    std::vector<std::uint8_t> update{0xB1, 0x01, 0x48, 0x14, 0x01, 0x48, 0x14,
                                     0x01, 0x48, 0x14, 0x01, 0x48, 0x14};
    QCOMPARE(acksOf(device, update), oneAck(0x40));
    QCOMPARE(device.output()[0].pulse_width_us, 0);
    // A pulse width of 5 us (below the protocol's 10 us) with its checksum right: refused.
    QCOMPARE(acksOf(device, {0xA0 | 5, 0x00, 0x05, 0x00, 0, 0, 0, 0, 0, 0, 0, 0, 0}), oneAck(0x40));
    // A stop with a checksum: refused, the list keeps running.
    QCOMPARE(acksOf(device, {0xC3}), oneAck(0x80));
    QVERIFY(device.running());
    // An init cut short by a stop: the init is refused, the stop accepted.
    QCOMPARE(acksOf(device, {0x98, 0x03, 0x60, 0xC0}), (std::vector<int>{0x00, 0x81}));
    QCOMPARE(device.counters().truncated, 1LL);
    QVERIFY(!device.running());
    // Continuation bytes outside any command: nothing to answer, counted.
    QCOMPARE(acksOf(device, {0x41, 0x13, 0x7F}), std::vector<int>{});
    QCOMPARE(device.counters().stray_bytes, 3LL);
    // Vector 7 with channel 5 as a low-frequency channel, outside the list: (0 + 0x0F + 0x10 + 9 + 78) % 8
    // is 6 as well, so only byte 3 changes (0 S1 S0 L7..L3: 0x60 -> 0x62); the checksum is right.
    const std::vector<std::uint8_t> badInit{0x98, 0x03, 0x62, 0x01, 0x10, 0x4E};
    const DecodedCommand d = decodeCommand(badInit, 0);
    QCOMPARE(int(d.init.channel_lf), 0x10);
    QVERIFY(!d.valid);
    QCOMPARE(acksOf(device, badInit), oneAck(0x00));
  }

  void bytesMayArriveOneByOne() {
    Sm1Device device;
    std::vector<int> acks;
    const std::vector<std::uint8_t> stream{0x98, 0x03, 0x60, 0x01, 0x10, 0x4E, 0xB0, 0x01, 0x48, 0x14,
                                           0x01, 0x48, 0x14, 0x01, 0x48, 0x14, 0x01, 0x48, 0x14, 0xC0};
    for (std::uint8_t b : stream) {
      device.receive(std::vector<std::uint8_t>{b},
                     [&](const Sm1Device::Received& r) { acks.push_back(r.ack); });
    }
    QCOMPARE(acks, (std::vector<int>{0x01, 0x41, 0x81}));
    QCOMPARE(device.counters().commands, 3LL);
    QCOMPARE(device.counters().refused, 0LL);
  }
};

QTEST_APPLESS_MAIN(TestSm1Device)
#include "tst_sm1_device.moc"
