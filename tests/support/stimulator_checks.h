#pragma once
// What the tests of the serial stimulator backends (tests/devices/sciencemode*) share: opening a backend
// on its fake device, the counts that must add up, and the checks every backend passes alike (a device
// that vanished, stopAll() from another thread while the tick sends).

#include "devices/interfaces/stimulator.h"

#include <QtTest>

#include <atomic>
#include <chrono>
#include <memory>
#include <thread>

namespace reachstim::support {

// Backend::open(options); a failure is logged and gives nullptr (the test's QVERIFY names the line).
template <class Backend, class Options>
std::unique_ptr<Backend> openOrWarn(const Options& options) {
  auto opened = Backend::open(options);
  if (!opened) {
    qWarning("%s", opened.error().c_str());
    return nullptr;
  }
  return std::move(opened.value());
}

// Every command that expects an acknowledgement had it, a refusal, or its timeout.
template <class Counts>
bool settled(const Counts& c) {
  return c.sent == c.acked + c.nacked + c.missing;
}

// After the device vanished: the backend shows it disconnected, send() fails at once (five calls within
// 50 ms), and stopAll() and closing do not crash. Fails the current test otherwise.
template <class Backend>
void checkGone(std::unique_ptr<Backend>& stim, const MuscleArray& charges) {
  QTRY_VERIFY(!stim->connected());
  QVERIFY2(stim->description().find("disconnected") != std::string::npos, stim->description().c_str());
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 5; ++i) {
    QVERIFY(!stim->send(charges));
  }
  QVERIFY(std::chrono::steady_clock::now() - t0 <
          std::chrono::milliseconds(50));  // no waiting on a dead port
  stim->stopAll();
  stim.reset();  // closing a vanished port does not crash
}

// Another thread calls stopAll() every `stopEvery` while the tick calls send(i) at least `sends` times
// and until ten stops went in; returns how many sends returned true.
template <class Send>
int sendWhileStopping(Stimulator& stim, std::chrono::milliseconds stopEvery, int sends, Send send) {
  std::atomic<bool> done{false};
  std::atomic<int> stops{0};
  std::thread stopper([&] {
    while (!done) {
      stim.stopAll();
      ++stops;
      std::this_thread::sleep_for(stopEvery);
    }
  });
  int accepted = 0;
  for (int i = 0; i < sends || stops < 10; ++i) {
    accepted += send(i) ? 1 : 0;
  }
  done = true;
  stopper.join();
  return accepted;
}

}  // namespace reachstim::support
