// LatestValue, the triple buffer between the tick and the GUI: it never hands out a torn or older value.
#include "engine/runtime/latest_value.h"

#include <QtTest>

#include <array>
#include <thread>

using namespace reachstim;

namespace {

struct Pair {
  std::uint64_t a = 0;
  std::uint64_t b = 0;
  std::array<std::uint64_t, 32> padding{};  // big enough that a torn copy would show
};

}  // namespace

class TstLatestValue : public QObject {
  Q_OBJECT
 private slots:
  void latestValueIsNeverTornOrOlder() {
    LatestValue<Pair> box;
    constexpr std::uint64_t kCount = 200000;
    std::thread writer([&] {
      for (std::uint64_t i = 1; i <= kCount; ++i) {
        Pair p;
        p.a = p.b = i;
        p.padding.fill(i);
        box.publish(p);
      }
    });
    std::uint64_t last = 0;
    Pair p;
    while (last < kCount) {
      if (box.take(&p)) {
        QVERIFY(p.a == p.b && p.padding.back() == p.a);
        QVERIFY(p.a > last);  // every take is newer than the one before
        last = p.a;
      }
    }
    writer.join();
    QVERIFY(!box.take(&p));  // nothing new since the last value
  }
};

QTEST_GUILESS_MAIN(TstLatestValue)
#include "tst_latest_value.moc"
