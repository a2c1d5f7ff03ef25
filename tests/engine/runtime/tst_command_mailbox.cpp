// CommandMailbox: several producer threads, one draining tick; nothing lost or reordered per
// producer, and a full mailbox refuses (and counts) rather than blocking.
#include "engine/runtime/command_mailbox.h"

#include <QtTest>

#include <array>
#include <thread>

using reachstim::Command;
using reachstim::CommandKind;
using reachstim::CommandMailbox;
using reachstim::kFirstTaskCommand;

class TstCommandMailbox : public QObject {
  Q_OBJECT

 private slots:
  void fullMailboxRefusesAndCounts() {
    CommandMailbox<4> box;
    for (int i = 0; i < 4; ++i) {
      QVERIFY(box.post(Command::of(CommandKind::TherapistReset)));
    }
    QVERIFY(!box.post(Command::of(CommandKind::TherapistReset)));
    QCOMPARE(box.refused(), std::uint64_t(1));
    Command out[8];
    QCOMPARE(box.drain(out, 8), std::size_t(4));
    QVERIFY(out[0].is(CommandKind::TherapistReset));
    QCOMPARE(box.drain(out, 8), std::size_t(0));
  }

  void twoProducersOneConsumerKeepEachProducersOrder() {
    constexpr int kPerProducer = 20000;
    CommandMailbox<64> box;
    auto produce = [&box](std::uint16_t kind) {
      for (int i = 0; i < kPerProducer; ++i) {
        Command c;
        c.kind = kind;
        c.argument = i;
        while (!box.post(c)) {
          std::this_thread::yield();
        }
      }
    };
    std::thread gui(produce, std::uint16_t(kFirstTaskCommand));
    std::thread udp(produce, std::uint16_t(kFirstTaskCommand + 1));
    std::array<int, 2> next{0, 0};
    bool ordered = true;
    Command batch[16];
    while (next[0] < kPerProducer || next[1] < kPerProducer) {
      const std::size_t n = box.drain(batch, 16);
      for (std::size_t i = 0; i < n; ++i) {
        const int p = batch[i].kind - kFirstTaskCommand;
        ordered = ordered && (p == 0 || p == 1) && batch[i].argument == next[p];
        ++next[p & 1];
      }
    }
    gui.join();
    udp.join();
    QVERIFY(ordered);
    QCOMPARE(next[0], kPerProducer);
    QCOMPARE(next[1], kPerProducer);
  }
};

QTEST_GUILESS_MAIN(TstCommandMailbox)
#include "tst_command_mailbox.moc"
