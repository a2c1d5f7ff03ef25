// SpscQueue: ring semantics in one thread, then ordered, loss-free (or exactly counted) transfer
// between two threads.
#include "engine/runtime/spsc_queue.h"

#include <QtTest>

#include <atomic>
#include <cstdint>
#include <memory>
#include <thread>
#include <vector>

using reachstim::SpscQueue;

class TstSpscQueue : public QObject {
  Q_OBJECT

 private slots:
  void emptyAndFull() {
    SpscQueue<int, 4> q;
    int out = -1;
    QVERIFY(!q.tryPop(out));
    QCOMPARE(q.sizeApprox(), std::size_t(0));
    for (int i = 0; i < 4; ++i) {
      QVERIFY(q.tryPush(i));
    }
    QCOMPARE(q.sizeApprox(), std::size_t(4));
    QVERIFY(!q.tryPush(99));
    QVERIFY(!q.tryPush(100));
    QCOMPARE(q.dropped(), std::uint64_t(2));
    for (int i = 0; i < 4; ++i) {
      QVERIFY(q.tryPop(out));
      QCOMPARE(out, i);  // the refused 99 and 100 are not in the ring
    }
    QVERIFY(!q.tryPop(out));
    QCOMPARE(q.dropped(), std::uint64_t(2));  // popping does not change the loss count
  }

  void wrapsAroundManyTimes() {
    SpscQueue<int, 4> q;
    int next = 0;
    int expected = 0;
    for (int lap = 0; lap < 50; ++lap) {
      const int n = 1 + lap % 4;  // 1..4 values per lap, so the indices cross the end in every phase
      for (int i = 0; i < n; ++i) {
        QVERIFY(q.tryPush(next++));
      }
      QCOMPARE(q.sizeApprox(), std::size_t(n));
      int out = -1;
      while (q.tryPop(out)) {
        QCOMPARE(out, expected++);
      }
    }
    QCOMPARE(expected, next);
    QCOMPARE(q.dropped(), std::uint64_t(0));
  }

  void popBatchTakesOldestFirstAndAtMostMax() {
    SpscQueue<int, 8> q;
    for (int i = 0; i < 6; ++i) {
      q.tryPush(i);
    }
    int out[8] = {};
    QCOMPARE(q.popBatch(out, 0), std::size_t(0));
    QCOMPARE(q.popBatch(out, 4), std::size_t(4));
    QCOMPARE(out[0], 0);
    QCOMPARE(out[3], 3);
    for (int i = 6; i < 12; ++i) {
      QVERIFY(q.tryPush(i));  // wraps: slots 6, 7, 0, 1, 2, 3
    }
    QCOMPARE(q.popBatch(out, 8), std::size_t(8));
    for (int i = 0; i < 8; ++i) {
      QCOMPARE(out[i], 4 + i);
    }
    QCOMPARE(q.popBatch(out, 8), std::size_t(0));
  }

  void twoThreadsTransferAMillionInOrder() {
    constexpr std::uint64_t kCount = 1'000'000;
    auto q = std::make_unique<SpscQueue<std::uint64_t, 1024>>();
    std::uint64_t refusedSeenByProducer = 0;
    std::thread producer([&] {
      for (std::uint64_t i = 0; i < kCount; ++i) {
        while (!q->tryPush(i)) {  // the test's producer retries; the real tick never would
          ++refusedSeenByProducer;
          std::this_thread::yield();
        }
      }
    });
    std::uint64_t expected = 0;
    bool inOrder = true;
    std::uint64_t batch[256];
    while (expected < kCount) {
      const std::size_t n = q->popBatch(batch, 256);
      for (std::size_t i = 0; i < n; ++i) {
        inOrder = inOrder && batch[i] == expected;
        ++expected;
      }
    }
    producer.join();
    QVERIFY(inOrder);
    QCOMPARE(expected, kCount);
    QCOMPARE(q->dropped(), refusedSeenByProducer);  // every refusal counted, none invented
    QCOMPARE(q->sizeApprox(), std::size_t(0));
  }

  void stalledConsumerLosesOnlyWhatIsCounted() {
    constexpr std::uint64_t kCount = 200'000;
    auto q = std::make_unique<SpscQueue<std::uint64_t, 256>>();
    std::atomic<bool> firstPartPushed{false};
    std::uint64_t refused = 0;
    std::thread producer([&] {
      for (std::uint64_t i = 0; i < kCount; ++i) {
        if (!q->tryPush(i)) {
          ++refused;  // a real-time producer never waits
        }
        if (i == 10'000) {
          firstPartPushed.store(true);
        }
      }
    });
    while (!firstPartPushed.load()) {  // the consumer stalls until the ring has overflowed
      std::this_thread::yield();
    }
    std::vector<std::uint64_t> received;
    received.reserve(kCount);
    std::uint64_t value = 0;
    bool producerDone = false;
    while (true) {
      while (q->tryPop(value)) {
        received.push_back(value);
      }
      if (producerDone) {
        break;
      }
      if (received.size() + q->dropped() >= kCount) {
        producer.join();
        producerDone = true;  // drain once more after the producer's last push
      }
    }
    QVERIFY(refused >= 10'000 - 256);  // the stall guaranteed losses
    QCOMPARE(q->dropped(), refused);
    QCOMPARE(received.size() + q->dropped(), kCount);
    for (std::size_t i = 1; i < received.size(); ++i) {
      QVERIFY2(received[i] > received[i - 1], "values arrive in order, with gaps only where dropped");
    }
  }
};

QTEST_GUILESS_MAIN(TstSpscQueue)
#include "tst_spsc_queue.moc"
