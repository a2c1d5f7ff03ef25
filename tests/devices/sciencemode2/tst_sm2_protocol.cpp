// ScienceMode 2 on the wire: every test vector of docs/SCIENCEMODE.md 6.6, the refusals before
// encoding, the device packets, and the frame finder on garbage, truncated and bit-flipped input.
#include "devices/sciencemode2/sm2_protocol.h"

#include <QtTest>

#include <cmath>
#include <random>
#include <string>

using namespace reachstim;
using namespace reachstim::sciencemode2;

namespace {

Bytes hex(const char* text) {
  Bytes out;
  for (const QByteArray& h : QByteArray(text).split(' ')) {
    out.push_back(static_cast<std::uint8_t>(h.toUInt(nullptr, 16)));
  }
  return out;
}

QByteArray show(const Bytes& b) {
  return QByteArray(reinterpret_cast<const char*>(b.data()), static_cast<qsizetype>(b.size())).toHex(' ');
}

std::vector<Frame> findAll(const Bytes& stream, FrameFinder& finder) {
  std::vector<Frame> frames;
  finder.feed(stream, frames);
  return frames;
}

// A device packet as the RehaStim 2 would send it.
Bytes devicePacket(std::uint8_t number, Command command, std::vector<std::uint8_t> data) {
  return encodeFrame(number, static_cast<std::uint8_t>(command), data).value();
}

const ChannelPulse k200us20mA{200, 20, PulseMode::Single};

}  // namespace

class TstSm2Protocol : public QObject {
  Q_OBJECT

 private slots:
  void framesWithMoreDataThanAPacketCarriesAreRefused() {
    // A frame of packet number, command and n zero data bytes, framed by hand (encodeFrame refuses
    // n > kMaxData): the finder takes what the encoder can write, and nothing longer.
    const auto framed = [](std::size_t n) {
      Bytes content{0x01, 0x20};
      content.resize(2 + n, 0x00);
      Bytes wire{0xF0, 0x81, static_cast<std::uint8_t>(crc8(content) ^ 0x55), 0x81,
                 static_cast<std::uint8_t>(content.size() ^ 0x55)};
      wire.insert(wire.end(), content.begin(), content.end());
      wire.push_back(0x0F);
      return wire;
    };
    FrameFinder finder;
    QCOMPARE(findAll(framed(kMaxData), finder).size(), 1u);
    QCOMPARE(findAll(framed(kMaxData + 1), finder).size(), 0u);
    QCOMPARE(finder.badFrames(), 1u);
  }

  void crcIsSmbus() {
    const std::string check = "123456789";
    QCOMPARE(int(crc8({reinterpret_cast<const std::uint8_t*>(check.data()), check.size()})), 0xF4);
  }

  // Vectors 1-5 from pyRehaStim's protocol notes, 6-8 computed from the field definitions (6.6).
  void vector1InitAck() { QCOMPARE(show(encodeInitAck(0, 0)), show(hex("F0 81 7F 81 56 00 02 00 0F"))); }
  void vector2GetStimulationMode() {
    QCOMPARE(show(encodeGetStimulationMode(1)), show(hex("F0 81 76 81 57 01 0A 0F")));
  }
  void vector3InitChannelListModeOneChannel() {
    ChannelListInit init;
    init.active = 0x01;
    init.inter_pulse_code = 0;
    init.main_code = 0x40;
    init.execution = 1;
    auto bytes = encodeInitChannelListMode(2, init);
    QVERIFY(bytes.ok());
    QCOMPARE(show(*bytes), show(hex("F0 81 17 81 5C 02 1E 00 01 00 00 00 40 01 0F")));
  }
  void vector4StartChannelListModeOneChannel() {
    const ChannelPulse pulse{350, 5, PulseMode::Single};
    auto bytes = encodeStartChannelListMode(3, std::span(&pulse, 1));
    QVERIFY(bytes.ok());
    QCOMPARE(show(*bytes), show(hex("F0 81 E0 81 53 03 20 00 01 5E 05 0F")));
  }
  void vector5Watchdog() { QCOMPARE(show(encodeWatchdog(4)), show(hex("F0 81 1D 81 57 04 04 0F"))); }
  void vector6ReachstimList() {
    auto bytes = encodeInitChannelListMode(0, reachstimChannelList());
    QVERIFY(bytes.ok());
    // The active-channel byte 0x0F is the stop byte, so it is stuffed (81 5A) and counted as two.
    QCOMPARE(show(*bytes), show(hex("F0 81 D3 81 5F 00 1E 00 81 5A 00 0D 00 4E 00 0F")));
  }
  void vector7UpdateFourChannels() {
    const ChannelPulse pulses[4] = {k200us20mA, k200us20mA, k200us20mA, k200us20mA};
    auto bytes = encodeStartChannelListMode(1, pulses);
    QVERIFY(bytes.ok());
    QCOMPARE(show(*bytes),
             show(hex("F0 81 36 81 47 01 20 00 00 C8 14 00 00 C8 14 00 00 C8 14 00 00 C8 14 0F")));
  }
  void vector8Stop() { QCOMPARE(show(encodeStopChannelListMode(2)), show(hex("F0 81 91 81 57 02 22 0F"))); }

  // Computed here (6.6): the checksum's value byte is itself a stop or start byte (CRC 0x5A, 0xA5). The
  // checksum is always sent behind a stuffing byte, so the finder must take it as a value.
  void checksumThatLooksLikeAFrameMark() {
    const Bytes stop101 = encodeStopChannelListMode(101);
    const Bytes stop125 = encodeStopChannelListMode(125);
    auto init32 = encodeInitChannelListMode(0x20, reachstimChannelList());
    QCOMPARE(show(stop101), show(hex("F0 81 0F 81 57 65 22 0F")));
    QCOMPARE(show(stop125), show(hex("F0 81 F0 81 57 7D 22 0F")));
    QCOMPARE(show(*init32), show(hex("F0 81 F0 81 5F 20 1E 00 81 5A 00 0D 00 4E 00 0F")));
    FrameFinder finder;
    Bytes stream = stop101;
    stream.insert(stream.end(), stop125.begin(), stop125.end());
    stream.insert(stream.end(), init32->begin(), init32->end());
    const auto frames = findAll(stream, finder);
    QCOMPARE(int(frames.size()), 3);
    QCOMPARE(int(frames[0].number), 101);
    QCOMPARE(int(frames[1].number), 125);
    QCOMPARE(int(frames[2].number), 0x20);
    QCOMPARE(finder.badFrames(), std::uint64_t{0});
  }

  void everyVectorIsFoundAndDecodedBack() {
    const char* vectors[] = {"F0 81 7F 81 56 00 02 00 0F",
                             "F0 81 76 81 57 01 0A 0F",
                             "F0 81 17 81 5C 02 1E 00 01 00 00 00 40 01 0F",
                             "F0 81 E0 81 53 03 20 00 01 5E 05 0F",
                             "F0 81 1D 81 57 04 04 0F",
                             "F0 81 D3 81 5F 00 1E 00 81 5A 00 0D 00 4E 00 0F",
                             "F0 81 36 81 47 01 20 00 00 C8 14 00 00 C8 14 00 00 C8 14 00 00 C8 14 0F",
                             "F0 81 91 81 57 02 22 0F"};
    const std::uint8_t numbers[] = {0, 1, 2, 3, 4, 0, 1, 2};
    const std::uint8_t commands[] = {2, 10, 30, 32, 4, 30, 32, 34};
    FrameFinder finder;
    Bytes stream;
    for (const char* v : vectors) {
      const Bytes b = hex(v);
      stream.insert(stream.end(), b.begin(), b.end());
    }
    const std::vector<Frame> frames = findAll(stream, finder);
    QCOMPARE(int(frames.size()), 8);
    for (int i = 0; i < 8; ++i) {
      QCOMPARE(frames[i].number, numbers[i]);
      QCOMPARE(frames[i].command, commands[i]);
    }
    QCOMPARE(show(frames[5].data), show(hex("00 0F 00 0D 00 4E 00")));  // unstuffed
    QCOMPARE(finder.garbageBytes(), std::uint64_t{0});
    QCOMPARE(finder.badFrames(), std::uint64_t{0});
  }

  void stuffedHeaderBytes() {
    // Packet number 0xF0 and command 0x81 are special bytes: stuffed, and the CRC is over the stuffed form.
    const Bytes frame = encodeFrame(0xF0, 0x81, {}).value();
    QCOMPARE(frame[5], std::uint8_t{0x81});
    QCOMPARE(frame[6], std::uint8_t{0xA5});
    QCOMPARE(frame[7], std::uint8_t{0x81});
    QCOMPARE(frame[8], std::uint8_t{0xD4});
    QCOMPARE(int(frame[4] ^ 0x55), 4);
    FrameFinder finder;
    const auto frames = findAll(frame, finder);
    QCOMPARE(int(frames.size()), 1);
    QCOMPARE(frames[0].number, std::uint8_t{0xF0});
    QCOMPARE(frames[0].command, std::uint8_t{0x81});
  }

  void refusesInvalidParameters() {
    const auto refused = [](ChannelPulse p) { return !encodeStartChannelListMode(0, std::span(&p, 1)).ok(); };
    QVERIFY(refused({501, 20, PulseMode::Single}));
    QVERIFY(refused({19, 20, PulseMode::Single}));  // the firmware would raise it to 20 us
    QVERIFY(refused({1, 20, PulseMode::Single}));
    QVERIFY(refused({-1, 20, PulseMode::Single}));
    QVERIFY(refused({200, 131, PulseMode::Single}));
    QVERIFY(refused({200, -1, PulseMode::Single}));
    QVERIFY(refused({200, 20, static_cast<PulseMode>(3)}));
    QVERIFY(!refused({0, 0, PulseMode::Single}));
    QVERIFY(!refused({500, 130, PulseMode::Triplet}));
    QVERIFY(!refused({20, 1, PulseMode::Doublet}));
    const std::vector<ChannelPulse> tooLong{{600, 10}};
    auto error = encodeStartChannelListMode(0, tooLong);
    QVERIFY2(error.error().find("pulse width") != std::string::npos, error.error().c_str());
    QVERIFY(!encodeStartChannelListMode(0, {}).ok());
    QVERIFY(!encodeStartChannelListMode(0, std::vector<ChannelPulse>(9)).ok());

    ChannelListInit init = reachstimChannelList();
    QVERIFY(encodeInitChannelListMode(0, init).ok());
    init.low_frequency = 0x10;
    QVERIFY(!encodeInitChannelListMode(0, init).ok());
    init = reachstimChannelList();
    init.active = 0;
    QVERIFY(!encodeInitChannelListMode(0, init).ok());
    init = reachstimChannelList();
    init.main_code = 2049;
    QVERIFY(!encodeInitChannelListMode(0, init).ok());
    init = reachstimChannelList();
    init.low_frequency_factor = 8;
    QVERIFY(!encodeInitChannelListMode(0, init).ok());
    init = reachstimChannelList();
    init.execution = 2;
    QVERIFY(!encodeInitChannelListMode(0, init).ok());

    QVERIFY(!encodeSinglePulse(0, 0, k200us20mA).ok());
    QVERIFY(!encodeSinglePulse(0, 9, k200us20mA).ok());
    QVERIFY(!encodeSinglePulse(0, 1, {200, 140}).ok());
    QVERIFY(!encodeFrame(0, 32, Bytes(61)).ok());
    QVERIFY(encodeFrame(0, 32, Bytes(60)).ok());
  }

  void singlePulseLayout() {
    // channel 3 (number 2), 300 us = 01 2C, 40 mA = 28.
    auto bytes = encodeSinglePulse(7, 3, {300, 40});
    QVERIFY(bytes.ok());
    FrameFinder finder;
    const auto frames = findAll(*bytes, finder);
    QCOMPARE(int(frames.size()), 1);
    QCOMPARE(frames[0].command, std::uint8_t{36});
    QCOMPARE(show(frames[0].data), show(hex("02 01 2C 28")));
  }

  void chargesUseThePaperSplitRoundedDown() {
    // 10 uC -> 198.4 us, 50.4 mA -> 198 us, 50 mA; 63.5 uC -> 500 us, 127 mA -> 126 mA (2 mA steps).
    auto p = pulseForCharge(10.0, 63.5);
    QVERIFY(p.ok());
    QCOMPARE(p->pulse_width_us, 198);
    QCOMPARE(p->current_mA, 50);
    auto top = pulseForCharge(63.5, 63.5);
    QCOMPARE(top->pulse_width_us, 500);
    QCOMPARE(top->current_mA, 126);
    auto tiny = pulseForCharge(0.05, 63.5);  // 14 us: shorter than the firmware's 20 us -> no pulse
    QCOMPARE(tiny->pulse_width_us, 0);
    QCOMPARE(tiny->current_mA, 0);
    QVERIFY(!pulseForCharge(20.1, 20.0).ok());  // above the calibrated maximum
    QVERIFY(pulseForCharge(20.1, 20.0).error().find("calibrated maximum") != std::string::npos);
    QVERIFY(!pulseForCharge(64.0, 100.0).ok());  // above the device's 63.5 uC
    QVERIFY(!pulseForCharge(-0.1, 63.5).ok());
    QVERIFY(!pulseForCharge(std::nan(""), 63.5).ok());
    // Every valid charge gives an encodable pulse that delivers no more than asked.
    for (double q = 0.0; q <= 63.5; q += 0.25) {
      auto pulse = pulseForCharge(q, 63.5);
      QVERIFY(pulse.ok());
      QCOMPARE(QString(pulseProblem(*pulse)), QString());
      QVERIFY(pulse->pulse_width_us * pulse->current_mA / 1000.0 <= q + 1e-9);
    }
  }

  void decodesDevicePackets() {
    FrameFinder finder;
    Bytes stream = devicePacket(9, Command::Init, {kInitProtocolVersion});
    const Bytes ack = devicePacket(5, Command::StartChannelListModeAck, {0xFE});  // -2
    const Bytes error = devicePacket(10, Command::StimulationError, {0xFE});
    const Bytes unknown = devicePacket(6, Command::UnknownCommand, {});
    for (const Bytes* b : {&ack, &error, &unknown}) {
      stream.insert(stream.end(), b->begin(), b->end());
    }
    const auto frames = findAll(stream, finder);
    QCOMPARE(int(frames.size()), 4);
    auto init = decodeDevicePacket(frames[0]);
    QVERIFY(init.ok());
    QCOMPARE(init->kind, DevicePacket::Kind::Init);
    QCOMPARE(init->number, std::uint8_t{9});
    QCOMPARE(init->version, 1);
    auto nack = decodeDevicePacket(frames[1]);
    QCOMPARE(nack->kind, DevicePacket::Kind::Ack);
    QCOMPARE(nack->acknowledges, Command::StartChannelListMode);
    QCOMPARE(nack->result, -2);
    QCOMPARE(QString(resultText(nack->result)), QString("parameter error"));
    auto stim = decodeDevicePacket(frames[2]);
    QCOMPARE(stim->kind, DevicePacket::Kind::StimulationError);
    QCOMPARE(stim->result, -2);
    QVERIFY(std::string(stimulationErrorText(stim->result)).find("check the electrodes") !=
            std::string::npos);
    QVERIFY(std::string(stimulationErrorText(-1)).find("emergency switch") != std::string::npos);
    QVERIFY(std::string(stimulationErrorText(-3)).find("module") != std::string::npos);
    QCOMPARE(decodeDevicePacket(frames[3])->kind, DevicePacket::Kind::UnknownCommand);
    // An ack or error without its result byte is refused, not read past its end.
    Frame empty;
    empty.command = static_cast<std::uint8_t>(Command::InitChannelListModeAck);
    QVERIFY(!decodeDevicePacket(empty).ok());
    empty.command = static_cast<std::uint8_t>(Command::StimulationError);
    QVERIFY(!decodeDevicePacket(empty).ok());
    empty.command = static_cast<std::uint8_t>(Command::Init);
    QVERIFY(!decodeDevicePacket(empty).ok());
  }

  void finderSkipsGarbageAndFindsFramesInPieces() {
    const Bytes a = devicePacket(1, Command::InitChannelListModeAck, {0});
    const Bytes b = devicePacket(2, Command::StartChannelListModeAck, {0});
    Bytes stream{0x00, 0x55, 0x81, 0x0F, 0x42};  // garbage, including a stray stop byte
    stream.insert(stream.end(), a.begin(), a.end());
    stream.insert(stream.end(), {0x13, 0x37});
    stream.insert(stream.end(), b.begin(), b.end());
    stream.insert(stream.end(), {0x99});
    // Byte by byte: the same frames as all at once.
    FrameFinder finder;
    std::vector<Frame> frames;
    for (std::uint8_t byte : stream) {
      finder.feed(std::span(&byte, 1), frames);
    }
    QCOMPARE(int(frames.size()), 2);
    QCOMPARE(frames[0].number, std::uint8_t{1});
    QCOMPARE(frames[1].number, std::uint8_t{2});
    QCOMPARE(finder.garbageBytes(), std::uint64_t{8});
    QCOMPARE(finder.badFrames(), std::uint64_t{0});
  }

  void finderDropsTruncatedFrames() {
    const Bytes a = devicePacket(1, Command::StartChannelListModeAck, {0});
    const Bytes b = devicePacket(2, Command::StartChannelListModeAck, {0});
    FrameFinder finder;
    // A frame cut short, then a whole one: the second start byte restarts the search there.
    Bytes stream(a.begin(), a.end() - 3);
    stream.insert(stream.end(), b.begin(), b.end());
    auto frames = findAll(stream, finder);
    QCOMPARE(int(frames.size()), 1);
    QCOMPARE(frames[0].number, std::uint8_t{2});
    QCOMPARE(finder.badFrames(), std::uint64_t{1});
    // A frame whose tail is missing, ending at a stop byte: the length no longer matches.
    Bytes torn(a.begin(), a.end() - 2);
    torn.push_back(0x0F);
    QCOMPARE(int(findAll(torn, finder).size()), 0);
    QCOMPARE(finder.badFrames(), std::uint64_t{2});
    // Just the header.
    QCOMPARE(int(findAll(hex("F0 81 00 0F"), finder).size()), 0);
    QCOMPARE(finder.badFrames(), std::uint64_t{3});
    // Cut right after a stuffing byte of the header, where the next frame's start byte reads as a
    // header value: the finder searches again from there and still finds the next frame.
    for (std::size_t cut : {2, 4}) {
      Bytes afterHeader(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(cut));
      afterHeader.insert(afterHeader.end(), b.begin(), b.end());
      FrameFinder fresh;
      frames = findAll(afterHeader, fresh);
      QCOMPARE(int(frames.size()), 1);
      QCOMPARE(frames[0].number, std::uint8_t{2});
      QCOMPARE(fresh.badFrames(), std::uint64_t{1});
    }
    // A start byte and then endless bytes without a stop: dropped once too long, then found again.
    Bytes endless{0xF0};
    endless.insert(endless.end(), 400, 0x11);
    endless.insert(endless.end(), b.begin(), b.end());
    frames = findAll(endless, finder);
    QCOMPARE(int(frames.size()), 1);
    QCOMPARE(finder.badFrames(), std::uint64_t{4});
  }

  void finderRejectsEveryBitFlip() {
    // Flip every bit of every byte of a real frame: never a different valid frame.
    const Bytes good = devicePacket(17, Command::StartChannelListModeAck, {0});
    int accepted = 0;
    for (std::size_t i = 0; i < good.size(); ++i) {
      for (int bit = 0; bit < 8; ++bit) {
        Bytes bad = good;
        bad[i] ^= static_cast<std::uint8_t>(1U << bit);
        FrameFinder finder;
        for (const Frame& f : findAll(bad, finder)) {
          ++accepted;
          qWarning("byte %zu bit %d gave command %d number %d", i, bit, f.command, f.number);
        }
      }
    }
    QCOMPARE(accepted, 0);
    // And a random stream of junk with frames in it finds every frame (the junk has no 0xF0).
    std::mt19937 rng(7);
    FrameFinder finder;
    std::vector<Frame> frames;
    Bytes junk;
    for (int k = 0; k < 50; ++k) {
      junk.clear();
      for (int n = 0; n < 20; ++n) {
        auto b = static_cast<std::uint8_t>(rng());
        junk.push_back(b == 0xF0 ? 0x00 : b);
      }
      junk.push_back(0x0F);  // ends any torn frame the junk might look like
      finder.feed(junk, frames);
      const Bytes f = devicePacket(static_cast<std::uint8_t>(k), Command::StopChannelListModeAck, {0});
      finder.feed(f, frames);
    }
    QCOMPARE(int(frames.size()), 50);
    for (int k = 0; k < 50; ++k) {
      QCOMPARE(int(frames[k].number), k);
    }
  }
};

QTEST_GUILESS_MAIN(TstSm2Protocol)
#include "tst_sm2_protocol.moc"
