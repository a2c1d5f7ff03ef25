// The Pupil Core client against a fake Pupil (tests/support/fake_pupil.h) on loopback: SUB_PORT and the
// clock asked of Pupil Remote, the surface topic matched whole, zero to many samples per message filtered
// on on_surf and confidence with y flipped, malformed msgpack skipped without losing the stream, and the
// publisher vanishing reported as Lost; with no Pupil Remote at all, a one-line error.
#include "devices/eye_tracker/pupil_client.h"
#include "devices/eye_tracker/pupil_surface.h"
#include "tests/support/fake_pupil.h"

#include <QtTest>

#include <memory>
#include <vector>

using namespace reachstim;
using reachstim::pupil::SurfaceGaze;
using reachstim::testing::FakePupil;

namespace {

pupil::PupilOptions optionsFor(const FakePupil& fake) {
  pupil::PupilOptions o;
  o.remote_port = fake.remotePort();
  o.lost_after_s = 0.3;
  return o;
}

std::vector<GazePoint> drainAll(GazeSource& source) {
  std::vector<GazePoint> out;
  GazePoint buffer[64];
  while (const std::size_t n = source.drain(buffer, 64)) {
    out.insert(out.end(), buffer, buffer + n);
  }
  return out;
}

// ZeroMQ's SUB joins late: publish empty surface messages until the client has seen one.
bool joined(FakePupil& fake, pupil::PupilClient& client) {
  return QTest::qWaitFor(
      [&] {
        fake.publish("surfaces.screen", FakePupil::surfacePayload("screen", {}));
        return client.messages() > 0;
      },
      5000);
}

}  // namespace

class TstPupilClient : public QObject {
  Q_OBJECT
 private slots:
  void onSurfaceConfidentGazeOnTheLocalClock() {
    FakePupil fake(1000.0);
    auto client = pupil::PupilClient::create(optionsFor(fake));
    QVERIFY2(client, client ? "" : client.error().c_str());
    QVERIFY(fake.requests() >= 2);  // SUB_PORT and t
    QVERIFY2(std::abs((*client)->clockOffset() - 1000.0) < 0.05,
             qPrintable(QString::number((*client)->clockOffset())));
    QVERIFY(joined(fake, **client));
    QCOMPARE((*client)->state(), GazeSourceState::Tracking);
    QVERIFY(drainAll(**client).empty());  // empty messages carry no gaze

    const double t = fake.pupilTime();
    fake.publish("surfaces.screen2", FakePupil::surfacePayload("screen2", {{t, 0.9, 0.9, 1.0, true}}));
    fake.publish("surfaces.screen",
                 FakePupil::surfacePayload("screen", {
                                                         {t, 0.25, 0.8, 0.95, true},
                                                         {t, 0.5, 0.5, 0.95, false},  // off the surface
                                                         {t, 0.5, 0.5, 0.30, true},   // unsure
                                                         {t + 0.01, 0.75, 0.1, 0.6, true},
                                                     }));
    std::vector<GazePoint> got;
    QVERIFY(QTest::qWaitFor(
        [&] {
          for (const GazePoint& p : drainAll(**client)) {
            got.push_back(p);
          }
          return got.size() >= 2;
        },
        5000));
    QTest::qWait(50);
    for (const GazePoint& p : drainAll(**client)) {
      got.push_back(p);
    }
    QCOMPARE(got.size(), std::size_t(2));  // not screen2's, not off-surface, not the unsure one
    QVERIFY(got[0].valid);
    QCOMPARE(got[0].x, 0.25);
    QVERIFY(std::abs(got[0].y - 0.2) < 1e-12);  // norm_pos has its origin bottom left
    QCOMPARE(got[1].x, 0.75);
    QVERIFY(std::abs(got[1].y - 0.9) < 1e-12);
    QVERIFY2(std::abs(got[0].time_s - pupil::localSeconds()) < 1.0,
             "Pupil time not brought to the local clock");
    QVERIFY(std::abs(got[1].time_s - got[0].time_s - 0.01) < 1e-6);
    QCOMPARE((*client)->malformed(), std::uint64_t(0));
  }

  void malformedMsgpackIsSkipped() {
    FakePupil fake;
    auto client = pupil::PupilClient::create(optionsFor(fake));
    QVERIFY(client);
    QVERIFY(joined(fake, **client));
    fake.publish("surfaces.screen", std::string("\xde\xad\xbe\xef", 4));  // not msgpack
    fake.publish("surfaces.screen", std::string("\x81\xa1x\x01", 4));     // a map without gaze
    fake.publish("surfaces.screen", FakePupil::surfacePayload("screen", {}).substr(0, 10));  // cut short
    fake.publish("surfaces.screen",
                 FakePupil::surfacePayload("screen", {{fake.pupilTime(), 0.5, 0.5, 1.0, true}}));
    QTRY_COMPARE_WITH_TIMEOUT((*client)->malformed(), std::uint64_t(3), 5000);
    std::vector<GazePoint> got;
    QVERIFY(QTest::qWaitFor(
        [&] {
          got = drainAll(**client);
          return !got.empty();
        },
        5000));
    QCOMPARE(got.front().x, 0.5);
    QCOMPARE((*client)->state(), GazeSourceState::Tracking);
  }

  void publisherVanishing() {
    auto fake = std::make_unique<FakePupil>();
    auto client = pupil::PupilClient::create(optionsFor(*fake));
    QVERIFY(client);
    QVERIFY(joined(*fake, **client));
    QCOMPARE((*client)->state(), GazeSourceState::Tracking);
    fake.reset();  // Pupil Capture quits: no more messages
    QTRY_COMPARE_WITH_TIMEOUT((*client)->state(), GazeSourceState::Lost, 5000);
  }

  void noPupilRemote() {
    pupil::PupilOptions o;
    {
      FakePupil fake;  // a port that was just free
      o.remote_port = fake.remotePort();
    }
    o.request_timeout_ms = 200;
    auto client = pupil::PupilClient::create(o);
    QVERIFY(!client);
    QVERIFY2(QString::fromStdString(client.error()).contains("did not answer SUB_PORT"),
             client.error().c_str());
  }

  void decoderRefusesWhatIsNotASurfaceMessage() {
    QVERIFY(!pupil::decodeSurfaceGaze("", 0));
    const std::string good = FakePupil::surfacePayload("screen", {{1.0, 0.1, 0.2, 0.9, true}});
    auto decoded = pupil::decodeSurfaceGaze(good.data(), good.size());
    QVERIFY(decoded);
    QCOMPARE(decoded->size(), std::size_t(1));
    const std::string trailing = good + "x";
    QVERIFY(!pupil::decodeSurfaceGaze(trailing.data(), trailing.size()));
  }
};

QTEST_GUILESS_MAIN(TstPupilClient)
#include "tst_pupil_client.moc"
