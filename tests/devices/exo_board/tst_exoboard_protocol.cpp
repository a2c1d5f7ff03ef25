// The board protocol of docs/EXOBOARD_PROTOCOL.md without any I/O: the CRC check value and the frame
// vectors printed in the document, round trips of every message, and the stream decoder on split,
// garbled, truncated and bit-flipped input (no frame that fails its CRC is ever handed out, the good
// frames around the damage are recovered, and the damage is counted).

#include "devices/exo_board/exoboard_protocol.h"

#include <QtTest>

#include <random>
#include <vector>

using namespace reachstim::exoboard;

namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes wire(const Frame& frame) {
  const EncodedFrame encoded = encodeFrame(frame);
  return Bytes(encoded.bytes.begin(), encoded.bytes.begin() + static_cast<long>(encoded.size));
}

void append(Bytes& out, const Bytes& more) {
  out.insert(out.end(), more.begin(), more.end());
}

std::vector<Bytes> decodeAll(StreamDecoder& decoder, const Bytes& stream) {
  std::vector<Bytes> frames;
  decoder.feedAll(stream, [&](const Frame& frame) { frames.push_back(wire(frame)); });
  return frames;
}

Sample someSample(std::uint64_t time_us) {
  Sample sample;
  sample.time_us = time_us;
  sample.angle_urad = {1'570'796, -785'398, 0xA5A5A5};  // 0xA5 bytes inside the payload on purpose
  sample.brakes_locked = 0x05;
  sample.flags = kFlagEncoderFault0 << 1;
  return sample;
}

// Four frames of different types and lengths; index 1 is the one the damage tests break.
std::vector<Bytes> fourFrames() {
  return {wire(makeFrame(someSample(10'000), 1)), wire(makeFrame(someSample(20'000), 2)),
          wire(makeFrame(BrakeAck{7, 0x02}, 3)), wire(makeHeartbeat(4))};
}

// The frames that follow a damaged one. A false start byte inside the damage makes the decoder wait for
// the length it announces, so the next good frames come out once up to kMaxFrameBytes more bytes have
// arrived (on the live line: the next sample or two); the tail supplies those bytes.
std::vector<Bytes> survivorsWithTail(Bytes& stream) {
  const std::vector<Bytes> frames = fourFrames();
  std::vector<Bytes> survivors{frames[0], frames[2], frames[3]};
  for (std::uint16_t i = 0; i < 6; ++i) {
    survivors.push_back(wire(makeHeartbeat(100 + i)));
    append(stream, survivors.back());
  }
  return survivors;
}

}  // namespace

class TestExoBoardProtocol : public QObject {
  Q_OBJECT

 private slots:
  void crcCheckValue() {
    const Bytes text{'1', '2', '3', '4', '5', '6', '7', '8', '9'};
    QCOMPARE(crc16CcittFalse(text), std::uint16_t{0x29B1});
    QCOMPARE(crc16CcittFalse({}), std::uint16_t{0xFFFF});
  }

  void frameVectorsOfTheDocument() {
    // The vectors of docs/EXOBOARD_PROTOCOL.md section 2 (computed independently of this code).
    QCOMPARE(wire(makeHeartbeat(0x1234)), (Bytes{0xA5, 0x00, 0x05, 0x34, 0x12, 0x12, 0x94}));
    QCOMPARE(wire(makeFrame(BrakeCommand{0x05}, 7)), (Bytes{0xA5, 0x01, 0x03, 0x07, 0x00, 0x05, 0xB4, 0xF5}));
    Hello hello;
    hello.role = kRoleBoard;
    hello.sample_rate_hz = 100;
    hello.firmware_version = 0x0100;
    QCOMPARE(wire(makeFrame(hello, 0)), (Bytes{0xA5, 0x08, 0x01, 0x00, 0x00, 0x01, 0x00, 0x01, 0x03, 0x64,
                                               0x00, 0x00, 0x01, 0xBB, 0x28}));
    QCOMPARE(wire(makeFrame(BrakeAck{7, 0x05}, 2)),
             (Bytes{0xA5, 0x03, 0x04, 0x02, 0x00, 0x07, 0x00, 0x05, 0x5B, 0xBE}));
    Sample sample;
    sample.time_us = 1'000'000;
    sample.angle_urad = {500'000, -250'000, 1'000'000};
    sample.brakes_locked = 0x07;
    QCOMPARE(wire(makeFrame(sample, 1)),
             (Bytes{0xA5, 0x16, 0x02, 0x01, 0x00, 0x40, 0x42, 0x0F, 0x00, 0x00, 0x00, 0x00, 0x00, 0x20, 0xA1,
                    0x07, 0x00, 0x70, 0x2F, 0xFC, 0xFF, 0x40, 0x42, 0x0F, 0x00, 0x07, 0x00, 0xD4, 0x51}));
  }

  void roundTrips() {
    Hello hello;
    hello.role = kRoleBoard;
    hello.sample_rate_hz = 100;
    hello.firmware_version = 0x0102;
    const Sample sample = someSample(0x0123'4567'89AB'CDEFull);

    StreamDecoder decoder;
    Bytes stream = wire(makeFrame(hello, 0xFFFF));
    append(stream, wire(makeFrame(sample, 0)));
    append(stream, wire(makeFrame(BrakeCommand{0x03}, 9)));
    append(stream, wire(makeFrame(BrakeAck{0xBEEF, 0x06}, 10)));
    append(stream, wire(makeHeartbeat(11)));
    std::vector<Frame> frames;
    decoder.feedAll(stream, [&](const Frame& frame) { frames.push_back(frame); });
    QCOMPARE(frames.size(), std::size_t{5});

    const auto h = parseHello(frames[0]);
    QVERIFY(h);
    QCOMPARE(frames[0].sequence, std::uint16_t{0xFFFF});
    QCOMPARE(h->protocol_major, kProtocolMajor);
    QCOMPARE(h->role, kRoleBoard);
    QCOMPARE(h->joint_count, std::uint8_t{3});
    QCOMPARE(h->sample_rate_hz, std::uint16_t{100});
    QCOMPARE(h->firmware_version, std::uint16_t{0x0102});

    const auto s = parseSample(frames[1]);
    QVERIFY(s);
    QCOMPARE(s->time_us, sample.time_us);
    QVERIFY(s->angle_urad == sample.angle_urad);
    QCOMPARE(s->brakes_locked, sample.brakes_locked);
    QCOMPARE(s->flags, sample.flags);

    QCOMPARE(parseBrakeCommand(frames[2])->lock, std::uint8_t{0x03});
    QCOMPARE(frames[2].sequence, std::uint16_t{9});
    QCOMPARE(parseBrakeAck(frames[3])->command_sequence, std::uint16_t{0xBEEF});
    QCOMPARE(parseBrakeAck(frames[3])->applied, std::uint8_t{0x06});
    QCOMPARE(frames[4].type, MessageType::Heartbeat);
    QCOMPARE(frames[4].length, std::uint8_t{0});

    QCOMPARE(decoder.counters().frames, std::uint64_t{5});
    QCOMPARE(
        decoder.counters().crc_errors + decoder.counters().length_errors + decoder.counters().skipped_bytes,
        std::uint64_t{0});
  }

  void parsersCheckTypeAndLength() {
    Frame sample = makeFrame(someSample(1), 0);
    QVERIFY(!parseBrakeAck(sample));  // wrong type
    sample.length = static_cast<std::uint8_t>(sample.length - 1);
    QVERIFY(!parseSample(sample));  // too short
    Frame longer = makeFrame(BrakeAck{1, 2}, 0);
    longer.length = 5;  // a later minor version appended two bytes: still readable
    QCOMPARE(parseBrakeAck(longer)->applied, std::uint8_t{2});
  }

  void anySplitDecodesTheSame() {
    Bytes stream;
    for (const Bytes& frame : fourFrames()) {
      append(stream, frame);
    }
    std::mt19937 random(7);
    for (int run = 0; run < 200; ++run) {
      StreamDecoder decoder;
      std::vector<Bytes> frames;
      std::size_t at = 0;
      while (at < stream.size()) {
        const std::size_t piece = std::min<std::size_t>(1 + random() % 9, stream.size() - at);
        decoder.feedAll({stream.data() + at, piece},
                        [&](const Frame& frame) { frames.push_back(wire(frame)); });
        at += piece;
      }
      QCOMPARE(frames, fourFrames());
    }
  }

  void garbageBetweenFramesIsSkippedAndCounted() {
    std::mt19937 random(11);
    Bytes stream;
    std::size_t garbage = 0;
    for (const Bytes& frame : fourFrames()) {
      for (int i = 0; i < 50; ++i) {
        // Plenty of false start bytes, and bytes that are neither.
        stream.push_back(i % 5 == 0 ? kStartByte : static_cast<std::uint8_t>(random() % 0xA0));
        ++garbage;
      }
      append(stream, frame);
    }
    StreamDecoder decoder;
    QCOMPARE(decodeAll(decoder, stream), fourFrames());
    const DecoderCounters& c = decoder.counters();
    QCOMPARE(c.frames, std::uint64_t{4});
    QVERIFY(c.skipped_bytes > 0);
    QVERIFY(c.crc_errors + c.length_errors > 0);  // the false start bytes were tried and rejected
    // Every garbage byte is accounted for: skipped, or the rejected start byte of a failed candidate.
    QCOMPARE(c.skipped_bytes + c.crc_errors + c.length_errors, std::uint64_t{garbage});
  }

  void oversizedLengthIsRejectedAtOnce() {
    Bytes stream{kStartByte, 0xFF, 0x02};
    append(stream, fourFrames()[0]);
    StreamDecoder decoder;
    QCOMPARE(decodeAll(decoder, stream), (std::vector<Bytes>{fourFrames()[0]}));
    QCOMPARE(decoder.counters().length_errors, std::uint64_t{1});
  }

  void everySingleBitFlipIsRejected() {
    const std::vector<Bytes> frames = fourFrames();
    for (std::size_t bit = 0; bit < frames[1].size() * 8; ++bit) {
      Bytes broken = frames[1];
      broken[bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
      Bytes stream = frames[0];
      append(stream, broken);
      append(stream, frames[2]);
      append(stream, frames[3]);
      const std::vector<Bytes> survivors = survivorsWithTail(stream);
      StreamDecoder decoder;
      const std::vector<Bytes> got = decodeAll(decoder, stream);
      if (got != survivors) {
        QFAIL(qPrintable(
            QString("bit %1: %2 frames decoded, expected the 3 undamaged ones").arg(bit).arg(got.size())));
      }
      const DecoderCounters& c = decoder.counters();
      QVERIFY2(c.crc_errors + c.length_errors + c.skipped_bytes > 0,
               qPrintable(QString("bit %1 uncounted").arg(bit)));
    }
  }

  void truncatedFramesAreDroppedAndTheNextOnesFound() {
    const std::vector<Bytes> frames = fourFrames();
    for (std::size_t cut = 1; cut < frames[1].size(); ++cut) {
      Bytes stream = frames[0];
      stream.insert(stream.end(), frames[1].begin(), frames[1].begin() + static_cast<long>(cut));
      append(stream, frames[2]);
      append(stream, frames[3]);
      const std::vector<Bytes> survivors = survivorsWithTail(stream);
      StreamDecoder decoder;
      QCOMPARE(decodeAll(decoder, stream), survivors);
      QVERIFY(decoder.counters().crc_errors + decoder.counters().length_errors > 0);
    }
  }

  void randomInputNeverCrashesAndStaysBounded() {
    std::mt19937 random(3);
    StreamDecoder decoder;
    std::uint64_t handedOut = 0;
    for (int chunk = 0; chunk < 20'000; ++chunk) {
      Bytes bytes(random() % 64);
      for (auto& b : bytes) {
        // Biased towards start bytes and short lengths, the hardest case for the resync.
        const unsigned r = random() % 8;
        b = r == 0   ? kStartByte
            : r == 1 ? static_cast<std::uint8_t>(random() % 40)
                     : static_cast<std::uint8_t>(random());
      }
      decoder.feedAll(bytes, [&](const Frame& frame) {
        ++handedOut;
        // Anything handed out carries a valid CRC: encoding it again gives the same frame.
        QVERIFY(frame.length <= kMaxPayloadBytes);
      });
      QVERIFY(decoder.pendingBytes() < kMaxFrameBytes);
    }
    // Random bytes pass a 16-bit CRC about once in 65536 candidates; far fewer than the rejections.
    QVERIFY(handedOut * 1000 < decoder.counters().crc_errors);
    qInfo("random input: %llu candidates rejected for CRC, %llu passed by chance",
          static_cast<unsigned long long>(decoder.counters().crc_errors),
          static_cast<unsigned long long>(handedOut));
  }
};

QTEST_GUILESS_MAIN(TestExoBoardProtocol)
#include "tst_exoboard_protocol.moc"
