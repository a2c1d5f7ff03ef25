// reachstim-cli stim run as a bench engineer runs it, against the fake RehaStim 1 on a pseudo-terminal
// (tests/devices/sciencemode1/fake_rehastim1.h): the ramp on the one channel asked for, never above the
// charge, then Stop; refused input before any byte reaches the device; a negative and a missing
// acknowledgement, a vanished device and SIGINT each end stimulation at once with exit 1 and one line.
// The acknowledgement wait is 1 s (--ack-timeout-ms) so that a loaded machine cannot miss one; a pty has
// no parity and no modem lines, so nothing here covers 8N2 or RTS/CTS.
#include "devices/interfaces/stimulator.h"
#include "devices/sciencemode1/sm1_device.h"
#include "devices/sciencemode1/sm1_protocol.h"
#include "tests/devices/sciencemode1/fake_rehastim1.h"
#include "tests/support/cli_process.h"

#include <QJsonObject>
#include <QProcess>
#include <QtTest>

#include <signal.h>

using namespace reachstim;
using namespace reachstim::sciencemode1;
using namespace reachstim::sciencemode1::testing;
using reachstim::testing::CliRun;
using reachstim::testing::runCli;

namespace {

// The stim command names channels by the interface's mapping; the RehaStim 1 backend must agree.
static_assert(muscleOnChannel(1) == Muscle::Biceps && channelOf(Muscle::Biceps) == 1);
static_assert(channelOf(*muscleOnChannel(2)) == 2 && channelOf(*muscleOnChannel(3)) == 3 &&
              channelOf(*muscleOnChannel(4)) == 4);

QStringList stimArgs(const FakeRehastim1& peer, int channel, double charge, double seconds) {
  return {"stim",
          "--device",
          QString::fromStdString("rehastim1:" + peer.path()),
          "--channel",
          QString::number(channel),
          "--charge",
          QString::number(charge),
          "--seconds",
          QString::number(seconds),
          "--ack-timeout-ms",
          "1000"};
}

constexpr double kDeviceMax_uC = 63.5;

QByteArray lastLine(const QByteArray& text) {
  const QList<QByteArray> lines = text.trimmed().split('\n');
  return lines.isEmpty() ? QByteArray() : lines.back();
}

// Index of the first frame of `command` at or after `from`, or -1.
int find(const std::vector<Frame>& frames, Command command, std::size_t from) {
  for (std::size_t i = from; i < frames.size(); ++i) {
    if (frames[i].command == command) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

// Started in the background, so the test can act while it runs.
struct Running {
  QProcess process;
  explicit Running(const QStringList& args) {
    process.setProcessEnvironment(reachstim::testing::englishEnvironment());
    process.start(REACHSTIM_BINARY_DIR "/reachstim-cli", args);
  }
  CliRun finish(int timeout_ms = 60000) {
    CliRun run;
    if (!process.waitForFinished(timeout_ms)) {
      process.kill();
      process.waitForFinished();
      return run;
    }
    run.exitCode = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
    run.out = process.readAllStandardOutput();
    run.err = process.readAllStandardError();
    return run;
  }
};

// After a failure at frame `failed`: Stop follows, and nothing stimulates after it.
void checkStoppedAfter(const std::vector<Frame>& frames, int failed) {
  QVERIFY(failed >= 0);
  QVERIFY2(find(frames, Command::Stop, static_cast<std::size_t>(failed) + 1) > failed, "no Stop after it");
  for (std::size_t i = static_cast<std::size_t>(failed) + 1; i < frames.size(); ++i) {
    for (const ChannelPulse& p : frames[i].pulses) {
      QCOMPARE(p.pulse_width_us * p.current_mA, 0);
    }
  }
}

}  // namespace

class TstCliStim : public QObject {
  Q_OBJECT

 private slots:
  void rampOnOneChannelThenStop() {
    FakeRehastim1 peer;
    QVERIFY(peer.ok());
    const double q = 0.5;  // uC: reached after 0.5 s at 1 uC/s, then held
    const CliRun run = runCli(stimArgs(peer, 3, q, 1.2));
    QVERIFY2(run.exitCode == 0, run.err.constData());
    const QJsonObject json = run.json();
    QCOMPARE(json["channel"].toInt(), 3);
    QCOMPARE(json["muscle"].toString(), QString("deltoid_post"));
    QCOMPARE(json["outcome"].toString(), QString("completed"));
    const int sent = json["updates"].toInt();  // 1.2 s at 25 Hz: 30, fewer only if periods were skipped
    QVERIFY2(sent >= 15 && sent <= 30, qPrintable(QString::number(sent)));
    QCOMPARE(json["peak_charge_uC"].toDouble(), q);
    const QJsonObject acks = json["acks"].toObject();
    QCOMPARE(acks["nacked"].toInt(), 0);
    QCOMPARE(acks["missing"].toInt(), 0);
    QCOMPARE(acks["sent"].toInt(), acks["acked"].toInt());
    // Init + the updates + the zero update + Stop, counted before the device was closed.
    QCOMPARE(acks["sent"].toInt(), sent + 3);

    const std::vector<Frame> frames = peer.frames();
    QCOMPARE(peer.malformed(), 0);
    QCOMPARE(frames.front().command, Command::Init);
    double previous = 0.0, peak = 0.0;
    int updates = 0;
    for (const Frame& f : frames) {
      if (f.command != Command::Update) {
        continue;
      }
      QCOMPARE(int(f.pulses.size()), 4);
      for (std::size_t c = 0; c < 4; ++c) {
        if (c != 2) {
          QCOMPARE(f.pulses[c].pulse_width_us, 0);  // only channel 3
        }
      }
      const double charge = chargeOf(f.pulses[2]);
      QVERIFY(charge <= q + 1e-12);  // never above Q (pulseForCharge rounds down)
      if (updates < sent) {
        QVERIFY(charge >= previous);  // a ramp, then held
      }
      previous = charge;
      peak = std::max(peak, charge);
      ++updates;
    }
    QCOMPARE(updates, sent + 1);
    // Held at Q as the paper 2.3 split rounds it down to the device's steps (1 us, 2 mA).
    QCOMPARE(peak, chargeOf(pulseForCharge(q, kDeviceMax_uC).value()));
    QCOMPARE(previous, 0.0);  // the zero update
    const int stop = find(frames, Command::Stop, 0);
    QVERIFY(stop > 0);
    QCOMPARE(find(frames, Command::Update, static_cast<std::size_t>(stop)), -1);  // nothing after Stop
  }

  void refusedInputNeverReachesTheDevice() {
    FakeRehastim1 peer;
    QVERIFY(peer.ok());
    const CliRun high = runCli(stimArgs(peer, 1, 40.5, 1.0));
    QCOMPARE(high.exitCode, 2);
    QVERIFY2(high.err.contains("above the limit of 40 uC"), high.err.constData());
    QCOMPARE(lastLine(high.err), high.err.trimmed());  // one line
    for (const QStringList& args :
         {stimArgs(peer, 5, 1.0, 1.0), stimArgs(peer, 0, 1.0, 1.0), stimArgs(peer, 1, -1.0, 1.0),
          stimArgs(peer, 1, 1.0, 0.0), stimArgs(peer, 1, 70.0, 1.0)}) {
      const CliRun bad = runCli(args);
      QVERIFY2(bad.exitCode == 2, qPrintable(args.join(' ')));
    }
    QCOMPARE(int(peer.frames().size()), 0);
    const CliRun other = runCli(
        {"stim", "--device", "rehastim9:/dev/ttyUSB0", "--channel", "1", "--charge", "1", "--seconds", "1"});
    QCOMPARE(other.exitCode, 2);
    QVERIFY2(other.err.contains("unknown stimulator"), other.err.constData());
  }

  void negativeAcknowledgementStopsAtOnce() {
    FakeRehastim1 peer;
    QVERIFY(peer.ok());
    peer.setScript(
        [](Command c, int n) { return c == Command::Update && n == 20 ? Reply::Nack : Reply::Ack; });
    const CliRun run = runCli(stimArgs(peer, 1, 2.0, 10.0));
    QCOMPARE(run.exitCode, 1);
    QVERIFY2(lastLine(run.err).contains("negative acknowledgement at"), run.err.constData());
    QCOMPARE(run.json()["outcome"].toString(), QString("negative acknowledgement"));
    QCOMPARE(run.json()["acks"].toObject()["nacked"].toInt(), 1);
    QCOMPARE(run.json()["updates"].toInt(), 21);  // ended in the tick of the refusal
    const std::vector<Frame> frames = peer.frames();
    int nacked = -1, seen = 0;
    for (std::size_t i = 0; i < frames.size() && nacked < 0; ++i) {
      if (frames[i].command == Command::Update && seen++ == 20) {
        nacked = static_cast<int>(i);
      }
    }
    checkStoppedAfter(frames, nacked);
  }

  void missingAcknowledgementStopsAtOnce() {
    FakeRehastim1 peer;
    QVERIFY(peer.ok());
    peer.setScript(
        [](Command c, int n) { return c == Command::Update && n == 10 ? Reply::Silent : Reply::Ack; });
    const CliRun run = runCli(stimArgs(peer, 2, 2.0, 10.0));
    QCOMPARE(run.exitCode, 1);
    QVERIFY2(lastLine(run.err).contains("no acknowledgement at"), run.err.constData());
    QCOMPARE(run.json()["acks"].toObject()["missing"].toInt(), 1);
    const std::vector<Frame> frames = peer.frames();
    int silent = -1, seen = 0;
    for (std::size_t i = 0; i < frames.size() && silent < 0; ++i) {
      if (frames[i].command == Command::Update && seen++ == 10) {
        silent = static_cast<int>(i);
      }
    }
    checkStoppedAfter(frames, silent);
  }

  void vanishedDeviceEndsTheRun() {
    FakeRehastim1 peer;
    QVERIFY(peer.ok());
    Running stim(stimArgs(peer, 4, 2.0, 30.0));
    QVERIFY(QTest::qWaitFor([&] { return peer.count(Command::Update) >= 10; }, 30000));
    peer.vanish();
    const CliRun run = stim.finish();
    QCOMPARE(run.exitCode, 1);
    // A vanished pty shows first as silence (the backend names the vanished port only once it sees the
    // read error), so the line says what stopped the run and on which device.
    const QByteArray line = lastLine(run.err);
    QVERIFY2(line.contains("no acknowledgement at") && line.contains(peer.path().c_str()),
             run.err.constData());
    QCOMPARE(run.json()["outcome"].toString(), QString("missing acknowledgement"));
    QVERIFY(run.json()["updates"].toInt() < 30 * 25 / 2);  // ended long before the 30 s
  }

  void sigintStopsAtOnce() {
    for (int sig : {SIGINT, SIGTERM}) {
      FakeRehastim1 peer;
      QVERIFY(peer.ok());
      Running stim(stimArgs(peer, 1, 2.0, 30.0));
      QVERIFY(QTest::qWaitFor([&] { return peer.count(Command::Update) >= 10; }, 30000));
      const int updatesBefore = peer.count(Command::Update);
      ::kill(static_cast<pid_t>(stim.process.processId()), sig);
      const CliRun run = stim.finish();
      QCOMPARE(run.exitCode, 1);
      QVERIFY2(lastLine(run.err).contains(sig == SIGINT ? "interrupted by SIGINT" : "interrupted by SIGTERM"),
               run.err.constData());
      QCOMPARE(run.json()["outcome"].toString(), QString("interrupted"));
      const std::vector<Frame> frames = peer.frames();
      int lastStimulating = -1;
      for (std::size_t i = 0; i < frames.size(); ++i) {
        for (const ChannelPulse& p : frames[i].pulses) {
          lastStimulating = p.pulse_width_us * p.current_mA > 0 ? static_cast<int>(i) : lastStimulating;
        }
      }
      QVERIFY(lastStimulating > 0);
      QVERIFY(find(frames, Command::Stop, static_cast<std::size_t>(lastStimulating)) > lastStimulating);
      QVERIFY(peer.count(Command::Update) < updatesBefore + 25);  // within a second, not the 30 s
    }
  }
};

QTEST_GUILESS_MAIN(TstCliStim)
#include "tst_cli_stim.moc"
