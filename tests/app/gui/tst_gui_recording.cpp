// The GUI records into the database as the headless trial does (app/gui/README.md "Recording"):
//   - a drinking trial run from the GUI (fast mode, the simulated user) is stored `completed`, and its
//     export equals the movements, timeseries and events files the GUI writes itself;
//   - an emergency stop during a trial is stored as `emergency_stop`;
//   - the wizard's result is stored as a calibration of the session, and a later run of the application
//     starts the set-up from it ("Use last good calibration");
//   - a corrupt or read-only file is left byte-identical and the GUI runs, saying it does not record; a
//     trial an earlier run left open is reported once, and so is a GUI process killed (SIGKILL) mid-trial,
//     with every committed sample kept;
//   - a session started in the dialog makes the virtual patient that day's, after the patient's earlier
//     sessions (electrodes placed again, fatigue, training), as `trial --patient --date` does;
//   - a failed write mid-trial shows the therapist's choice (non-modal): "Stop now" ends the trial at once
//     with nothing stimulated, "Stop at the end of this movement" holds the arm at the next question.
#include "app/backends/simulated_backends.h"
#include "app/bedside/files/calibration_json.h"
#include "app/bedside/simulated_setup.h"
#include "app/gui/gui_recording.h"
#include "app/gui/main_window.h"
#include "app/gui/progress_panel.h"
#include "app/gui/progress_tab.h"
#include "app/gui/recording_panel.h"
#include "app/gui/session_dialog.h"
#include "app/gui/session_records.h"
#include "app/gui/setup_tab.h"
#include "app/gui/trial_controller.h"
#include "app/gui/trial_panel.h"
#include "app/reports/trial_export.h"
#include "app/storage/sql_trial_store.h"
#include "devices/sim/session_variation.h"
#include "tests/support/simulated_bedside.h"
#include "tools/scripted_therapist/scripted_therapist.h"

#include <QApplication>
#include <QComboBox>
#include <QFile>
#include <QFileInfo>
#include <QFrame>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <atomic>

using namespace reachstim;
using reachstim::gui::MainWindow;

namespace {

constexpr std::uint64_t kSeed = 1;

QByteArray contents(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// The recorder's store with a switch that makes every later batch fail as a full disk does, or, with
// `unreachable`, as a database server that went away does (connectionLost()).
class FailingStore final : public storage::TrialStore {
 public:
  FailingStore(std::unique_ptr<storage::TrialStore> inner, std::shared_ptr<std::atomic<bool>> fail,
               bool unreachable = false)
      : inner_(std::move(inner)), fail_(std::move(fail)), unreachable_(unreachable) {}
  bool connectionLost() const override { return unreachable_ && fail_->load(); }
  Result<std::int64_t> addPatient(const storage::Patient& p) override { return inner_->addPatient(p); }
  Result<std::optional<storage::Patient>> patientByCode(const QString& c) override {
    return inner_->patientByCode(c);
  }
  Result<std::int64_t> addSession(const storage::SessionInfo& s) override { return inner_->addSession(s); }
  Result<storage::Patient> patientById(std::int64_t id) override { return inner_->patientById(id); }
  Result<std::vector<storage::SessionInfo>> sessionsOf(std::int64_t id) override {
    return inner_->sessionsOf(id);
  }
  Result<storage::SessionInfo> sessionById(std::int64_t id) override { return inner_->sessionById(id); }
  Result<std::int64_t> addCalibration(const storage::Calibration& c) override {
    return inner_->addCalibration(c);
  }
  Result<std::optional<storage::Calibration>> lastGoodCalibration(std::int64_t p, const QString& k) override {
    return inner_->lastGoodCalibration(p, k);
  }
  Result<std::vector<storage::Calibration>> calibrationsOf(std::int64_t s) override {
    return inner_->calibrationsOf(s);
  }
  Result<std::int64_t> beginTrial(const storage::TrialStart& s) override { return inner_->beginTrial(s); }
  storage::Status appendTelemetry(std::int64_t id, std::span<const TelemetryRecord> samples,
                                  std::span<const Event> events) override {
    if (fail_->load()) {
      return Error{unreachable_ ? "could not connect to server (test)" : "database or disk is full (test)"};
    }
    return inner_->appendTelemetry(id, samples, events);
  }
  storage::Status finishTrial(std::int64_t id, const storage::TrialEnd& end) override {
    return inner_->finishTrial(id, end);
  }
  storage::Status makeDurable() override { return inner_->makeDurable(); }
  Result<std::vector<storage::TrialInfo>> trials(std::int64_t s) override { return inner_->trials(s); }
  Result<storage::TrialInfo> trialInfo(std::int64_t id) override { return inner_->trialInfo(id); }
  Result<trials::TrialRecord> loadTrial(std::int64_t id) override { return inner_->loadTrial(id); }

 private:
  std::unique_ptr<storage::TrialStore> inner_;
  std::shared_ptr<std::atomic<bool>> fail_;
  bool unreachable_ = false;
};

}  // namespace

// The module link as the trial sees it (app/link): its events come from its own thread, stamped on the
// task clock, and are handed over when the trial ends; one of them lands between the tick's own events.
class RecordingCommander final : public bedside::TrialCommander {
 public:
  void attach(bedside::ArmSystem&, EmergencyStop&, std::function<double()>) override {}
  std::vector<Event> detach() override {
    return {Event::make(0.5, EventKind::Info, "link status seq 1"),
            Event::make(3.02, EventKind::Info, "link status seq 2")};
  }
};

class TstGuiRecording : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString calibration_;
  int windows_ = 0;

  std::unique_ptr<settings::AppSettings> settings() {
    return std::make_unique<settings::AppSettings>(std::make_unique<QSettings>(
        dir_.filePath(QString("gui%1.ini").arg(++windows_)), QSettings::IniFormat));
  }

 public:
  // Also the child process's (recordUntilKilled).
  static gui::BedsideOptions options(const QString& db, double factor) {
    gui::BedsideOptions o;
    o.subject = "S1";
    o.seed = kSeed;
    o.mode = settings::RunMode::Fast;
    o.fast_factor = factor;
    o.database = db;
    return o;
  }

  // The therapist opens the session dialog from the header, types the code and starts the session.
  static bool startSession(MainWindow& window, const QString& code) {
    gui::RecordingPanel* panel = window.recordingPanel();
    QTest::mouseClick(panel->sessionButton(), Qt::LeftButton);
    gui::SessionDialog* dialog = panel->sessionDialog();
    if (!dialog || !dialog->isVisible() || dialog->isModal()) {
      return false;
    }
    dialog->codeEdit()->setText(code);
    dialog->therapistEdit()->setText("A. Therapist");
    dialog->exoskeletonEdit()->setPlainText("spring 3, strap 2");
    dialog->electrodeEdit()->setPlainText("5x5 cm, anterior deltoid motor point");
    QTest::mouseClick(dialog->findChild<QPushButton*>("startSession"), Qt::LeftButton);
    return !dialog->isVisible() && window.recording().records().session().has_value();
  }

  // The trial recorder's store becomes `db` behind a FailingStore: its writes fail once the returned flag
  // is set (the disk "fills up" mid-trial).
  static std::shared_ptr<std::atomic<bool>> failWritesWhenAsked(MainWindow& window, const QString& db,
                                                                bool unreachable = false) {
    auto fail = std::make_shared<std::atomic<bool>>(false);
    window.recording().records().setRecorderStore(
        [db, fail, unreachable]() -> Result<std::unique_ptr<storage::TrialStore>> {
          auto inner = storage::storeAt(db)();
          if (!inner) {
            return Error{inner.error()};
          }
          return std::unique_ptr<storage::TrialStore>(
              new FailingStore(std::move(inner.value()), fail, unreachable));
        });
    return fail;
  }

  static bool runDrinking(MainWindow& window) {
    if (!window.trialSession().hasSetup()) {
      return false;
    }
    window.trialPanel()->selectTask("drinking");
    QTest::mouseClick(window.trialPanel()->runButton(), Qt::LeftButton);
    return window.trialSession().running();
  }

 private slots:
  void initTestCase() {
    sim::SubjectParams subject = *sim::subjectPreset("S1");
    subject.seed = kSeed;
    auto patient = sim::VirtualPatient::create(subject);
    QVERIFY(patient.ok());
    auto setup = bedside::runSimulatedSetup(backends::simulatedBackends(**patient));
    QVERIFY2(setup.ok(), setup.ok() ? "" : setup.error().c_str());
    calibration_ = dir_.filePath("calibration.json");
    QVERIFY(bedside::writeCalibrationFile(calibration_, *setup).ok());
  }

  void drinkingTrialIsStoredAndExportsTheSameFiles() {
    const QString db = dir_.filePath("drinking.sqlite");
    auto s = settings();
    MainWindow window(*s, options(db, 0.0), support::simulatedFor(options(db, 0.0)));
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY2(window.recordingPanel()->databaseLabel()->text().startsWith("Recording into"),
             qPrintable(window.recordingPanel()->databaseLabel()->text()));
    QVERIFY(startSession(window, "P-0042"));
    QVERIFY(window.recordingPanel()->patientLabel()->text().contains("P-0042"));
    QVERIFY(window.setupTab()->loadCalibration(calibration_).ok());
    RecordingCommander link;
    window.trialSession().setCommander(&link);
    QSignalSpy finished(&window.trialSession(), &gui::TrialController::trialFinished);
    QVERIFY(runDrinking(window));
    QVERIFY(window.recording().current() && window.recording().current()->recording());
    QVERIFY(finished.wait(60000));
    const trials::TrialRecord& record = window.trialSession().trials().front();
    QCOMPARE(int(record.outcome), int(trials::TrialOutcome::Completed));

    // The files the GUI writes itself, and the stored trial's export.
    const QString guiDir = dir_.filePath("drinking-gui");
    const QString dbDir = dir_.filePath("drinking-db");
    QVERIFY(window.trialSession().exportTo(guiDir).ok());
    storage::TrialStore& store = *window.recording().records().store();
    auto trials = store.trials();
    QVERIFY(trials.ok());
    QCOMPARE(trials->size(), std::size_t(1));
    auto stored = store.trialInfo(trials->front().id);  // with the counts
    QVERIFY(stored.ok());
    const storage::TrialInfo& info = *stored;
    QCOMPARE(int(info.outcome), int(trials::TrialOutcome::Completed));
    QVERIFY(!info.running);
    QCOMPARE(info.session_id, window.recording().records().sessionId());
    QCOMPARE(info.samples, std::int64_t(record.samples.size()));
    QCOMPARE(info.events, std::int64_t(record.events.size()));
    QCOMPARE(info.movements, std::int64_t(8));
    QCOMPARE(info.samples_dropped, std::uint64_t(0));
    QCOMPARE(info.events_dropped, std::uint64_t(0));
    QVERIFY(reports::exportTrial(store, info.id, dbDir).ok());
    for (const char* file : {"movements.csv", "timeseries.csv", "events.csv"}) {
      const QByteArray gui = contents(guiDir + "/" + file);
      QVERIFY2(!gui.isEmpty() && gui == contents(dbDir + "/" + file), file);
    }
    // The link's events are stored with the trial's, in time order (before, only the CSV export had them).
    const QByteArray events = contents(dbDir + "/events.csv");
    QVERIFY(events.contains("link status seq 1") && events.contains("link status seq 2"));
    QVERIFY(events.indexOf("0.500,info,link status seq 1") < events.indexOf("confirmation"));
    window.trialSession().setCommander(nullptr);
    QVERIFY(window.recordingPanel()->trialLabel()->text().contains("stored (completed"));
    const qint64 size = QFileInfo(db).size() + QFileInfo(db + "-wal").size();
    qInfo("database after one GUI drinking trial: %lld bytes (file + WAL), %lld samples, %lld events",
          static_cast<long long>(size), static_cast<long long>(info.samples),
          static_cast<long long>(info.events));
  }

  // Three sessions of P-0300 on earlier dates and one on a later date are in the file: the dialog's session
  // of today is the patient's fourth, and the virtual patient the GUI drives becomes that day's.
  void aSessionMakesTheVirtualPatientThatDays() {
    const QString db = dir_.filePath("session-day.sqlite");
    const QDate today = QDate::currentDate();
    {
      auto store = storage::SqlTrialStore::open(db);
      QVERIFY2(store.ok(), store.ok() ? "" : store.error().c_str());
      storage::Patient p;
      p.code = "P-0300";
      auto id = (*store)->addPatient(p);
      QVERIFY(id.ok());
      for (int daysAgo : {30, 20, 10, -5}) {
        storage::SessionInfo session;
        session.patient_id = *id;
        session.date = today.addDays(-daysAgo);
        QVERIFY((*store)->addSession(session).ok());
      }
    }
    sim::SubjectParams base = *sim::subjectPreset("S1");
    base.seed = kSeed;
    auto patient = sim::VirtualPatient::create(base);
    QVERIFY(patient.ok());
    {
      auto s = settings();
      MainWindow window(*s, options(db, 0.0), backends::simulatedBackends(**patient));
      window.show();
      QVERIFY(QTest::qWaitForWindowExposed(&window));
      QSignalSpy messages(&window.recording(), &gui::GuiRecording::message);
      QVERIFY(startSession(window, "P-0300"));
      QCOMPARE(window.recording().records().earlierSessions(), 3);
      QVERIFY(!messages.isEmpty());
      const QString said = messages.last().front().toString();
      QVERIFY2(said.contains("after 3 earlier session") && said.contains(today.toString(Qt::ISODate)),
               qPrintable(said));
      window.setupSession().hold();  // the tick runs: nothing stimulated, so the day is taken over
      QTRY_VERIFY_WITH_TIMEOUT(window.controller().running(), 5000);
      QTest::qWait(300);
    }  // the runner is joined: the patient is this thread's again
    const sim::SubjectParams day = sim::sessionSubject(base, today.toJulianDay(), 3);
    for (Muscle m : kAllMuscles) {
      QCOMPARE((*patient)->toleratedCharge_uC(m), day.max_tolerated_uC[index(m)]);
    }
    QVERIFY((*patient)->toleratedCharge_uC(Muscle::Biceps) != base.max_tolerated_uC[index(Muscle::Biceps)]);
  }

  // The progress tab follows the header's patient: one point per recorded session (two sessions of one
  // patient, a drinking trial each), and the current session's PDF report is written from the GUI.
  void progressTabShowsThePatientsSessionsAndWritesTheSessionReport() {
    const QString db = dir_.filePath("progress.sqlite");
    for (int session = 0; session < 2; ++session) {
      auto s = settings();
      MainWindow window(*s, options(db, 0.0), support::simulatedFor(options(db, 0.0)));
      window.show();
      QVERIFY(QTest::qWaitForWindowExposed(&window));
      QVERIFY(window.progressTab()->status().startsWith("Choose the patient"));
      QVERIFY(!window.progressTab()->sessionReportButton()->isEnabled());
      QVERIFY(startSession(window, "P-0100"));
      QVERIFY(window.setupTab()->loadCalibration(calibration_).ok());
      QSignalSpy finished(&window.trialSession(), &gui::TrialController::trialFinished);
      QVERIFY(runDrinking(window));
      QVERIFY(finished.wait(60000));
      QVERIFY(QTest::qWaitFor(
          [&] { return !window.recording().current() || !window.recording().current()->recording(); },
          20000));

      window.tabs()->setCurrentIndex(MainWindow::kProgressTab);
      gui::ProgressPanel* panel = window.progressTab()->panel();
      QVERIFY(panel);
      QCOMPARE(panel->rows().size(), std::size_t(session + 1));
      QCOMPARE(panel->rows().back().completed, 1);
      QVERIFY(window.progressTab()->sessionReportButton()->isEnabled());
      const QString pdf = dir_.filePath(QString("session%1.pdf").arg(session));
      auto pages = window.progressTab()->writeSessionReport(pdf);
      QVERIFY2(pages.ok(), pages.ok() ? "" : pages.error().c_str());
      QVERIFY(*pages >= 1);
      QFile file(pdf);
      QVERIFY(file.open(QIODevice::ReadOnly));
      QVERIFY(file.read(5) == "%PDF-");
    }
  }

  void emergencyStopIsStored() {
    const QString db = dir_.filePath("estop.sqlite");
    auto s = settings();
    MainWindow window(*s, options(db, 10.0), support::simulatedFor(options(db, 10.0)));
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.setupTab()->loadCalibration(calibration_).ok());
    QVERIFY(runDrinking(window));
    auto& trials = window.trialSession();
    QVERIFY(QTest::qWaitFor([&] { return trials.status().movement == 0; }, 20000));
    QTest::keyClick(&window, Qt::Key_Space);
    QVERIFY(QTest::qWaitFor([&] { return !trials.trials().empty(); }, 20000));
    QCOMPARE(int(trials.trials().front().outcome), int(trials::TrialOutcome::EmergencyStop));
    auto stored = window.recording().records().store()->trials();
    QVERIFY(stored.ok() && stored->size() == 1);
    QCOMPARE(int(stored->front().outcome), int(trials::TrialOutcome::EmergencyStop));
    auto info = window.recording().records().store()->trialInfo(stored->front().id);
    QVERIFY(info.ok());
    QCOMPARE(info->samples, std::int64_t(trials.trials().front().samples.size()));
    QCOMPARE(info->events, std::int64_t(trials.trials().front().events.size()));
  }

  void wizardCalibrationIsStoredAndLastGoodGetsItBack() {
    const QString db = dir_.filePath("calibration.sqlite");
    QJsonObject stored;
    {
      auto s = settings();
      s->setExportDirectory(dir_.filePath("wizard-export"));
      MainWindow window(*s, options(db, 20.0), support::simulatedFor(options(db, 20.0)));
      window.show();
      QVERIFY(QTest::qWaitForWindowExposed(&window));
      QVERIFY(startSession(window, "P-0007"));
      QVERIFY(!window.setupTab()->lastGoodButton()->isEnabled());  // a new patient has none
      tools::ScriptedTherapist therapist(*window.setupTab()->wizard(), {});
      auto done = therapist.runSetup();
      QVERIFY2(done.ok(), done.ok() ? "" : done.error().c_str());
      QVERIFY(QTest::qWaitFor([&] { return window.trialSession().hasSetup(); }, 10000));
      auto calibrations =
          window.recording().records().store()->calibrationsOf(window.recording().records().sessionId());
      QVERIFY(calibrations.ok());
      QCOMPARE(calibrations->size(), std::size_t(1));
      const storage::Calibration& c = calibrations->front();
      QVERIFY(c.good);
      QCOMPARE(c.kind, QString("setup"));
      QCOMPARE(c.format_version, 1);
      QCOMPARE(c.result, bedside::calibrationToJson(window.trialSession().setup()));
      stored = c.result;
      QVERIFY(window.setupTab()->lastGoodButton()->isEnabled());
    }
    // The next day: a new run of the application, a new session of the same patient, no wizard.
    auto s = settings();
    MainWindow window(*s, options(db, 20.0), support::simulatedFor(options(db, 20.0)));
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(!window.trialSession().hasSetup());
    QVERIFY(startSession(window, "P-0007"));
    QVERIFY(window.setupTab()->lastGoodButton()->isEnabled());
    QTest::mouseClick(window.setupTab()->lastGoodButton(), Qt::LeftButton);
    QVERIFY(window.trialSession().hasSetup());
    // As `trial --calibration` reads it (the controller design recomputed from the stored model).
    auto expected = bedside::calibrationFromJson(stored);
    QVERIFY(expected.ok());
    QCOMPARE(bedside::calibrationToJson(window.trialSession().setup()),
             bedside::calibrationToJson(*expected));
    QCOMPARE(bedside::calibrationToJson(window.trialSession().setup())["stimulation"], stored["stimulation"]);
    QCOMPARE(bedside::calibrationToJson(window.trialSession().setup())["shoulder_model"],
             stored["shoulder_model"]);
    QCOMPARE(window.tabs()->currentIndex(), int(MainWindow::kTrialTab));
    auto sessions =
        window.recording().records().store()->sessionsOf(window.recording().records().patient()->id);
    QVERIFY(sessions.ok());
    QCOMPARE(sessions->size(), std::size_t(2));
  }

  void corruptFileIsLeftAloneAndTheGuiRunsWithoutRecording() {
    const QString db = dir_.filePath("corrupt.sqlite");
    QByteArray bytes = "SQLite format 3";
    bytes.append('\0');
    bytes.append(QByteArray(8000, '\x5a'));  // a header that promises pages this file does not have
    {
      QFile f(db);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write(bytes);
    }
    {
      auto s = settings();
      MainWindow window(*s, options(db, 0.0), support::simulatedFor(options(db, 0.0)));
      window.show();
      QVERIFY(QTest::qWaitForWindowExposed(&window));
      const QString text = window.recordingPanel()->databaseLabel()->text();
      QVERIFY2(text.startsWith("Not recording") && text.contains("left untouched"), qPrintable(text));
      QVERIFY(!window.recordingPanel()->sessionButton()->isEnabled());
      QVERIFY(!window.trialSession().recording());
      // The application still runs a whole trial.
      QVERIFY(window.setupTab()->loadCalibration(calibration_).ok());
      QVERIFY(runDrinking(window));
      QVERIFY(QTest::qWaitFor([&] { return !window.trialSession().trials().empty(); }, 60000));
      QCOMPARE(int(window.trialSession().trials().front().outcome), int(trials::TrialOutcome::Completed));
      QVERIFY(!window.recording().current());
    }
    QCOMPARE(contents(db), bytes);
    QVERIFY(!QFileInfo::exists(db + "-wal"));
  }

  void aReadOnlyFileIsNotWritten() {
    const QString db = dir_.filePath("archived.sqlite");
    { QVERIFY(storage::SqlTrialStore::open(db).ok()); }
    QFile::setPermissions(db, QFileDevice::ReadOwner | QFileDevice::ReadGroup | QFileDevice::ReadOther);
    const QByteArray bytes = contents(db);
    {
      auto s = settings();
      MainWindow window(*s, options(db, 0.0), support::simulatedFor(options(db, 0.0)));
      window.show();
      QVERIFY(QTest::qWaitForWindowExposed(&window));
      const QString text = window.recordingPanel()->databaseLabel()->text();
      QVERIFY2(text.startsWith("Not recording") && text.contains("read-only"), qPrintable(text));
      QVERIFY(!window.trialSession().recording());
    }
    QCOMPARE(contents(db), bytes);
  }

  void anInterruptedTrialOfAnEarlierRunIsReportedOnce() {
    const QString db = dir_.filePath("interrupted.sqlite");
    {
      auto store = storage::SqlTrialStore::open(db);
      QVERIFY(store.ok());
      storage::TrialStart start;
      start.subject = "S1";
      start.task = "drinking";
      QVERIFY((*store)->beginTrial(start).ok());  // never finished: the process "died"
    }
    auto s = settings();
    MainWindow window(*s, options(db, 0.0), support::simulatedFor(options(db, 0.0)));
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QCOMPARE(window.recording().records().interruptedTrials(), 1);
    QLabel* notice = window.recordingPanel()->noticeLabel();
    QVERIFY2(notice->isVisible() &&
                 notice->text().contains("1 trial(s) of an earlier run was interrupted and kept"),
             qPrintable(notice->text()));
    auto trials = window.recording().records().store()->trials();
    QVERIFY(trials.ok() && trials->size() == 1);
    QCOMPARE(int(trials->front().outcome), int(trials::TrialOutcome::Interrupted));
    QVERIFY(!trials->front().running);
    // Once: the next trial replaces the notice.
    QVERIFY(window.setupTab()->loadCalibration(calibration_).ok());
    QVERIFY(runDrinking(window));
    QVERIFY(!notice->isVisible());
    window.trialSession().abort();
    QVERIFY(QTest::qWaitFor([&] { return !window.trialSession().trials().empty(); }, 20000));
  }

  void killedDuringATrialIsFoundInterruptedAtTheNextStart() {
    const QString db = dir_.filePath("killed.sqlite");
    QProcess child;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("REACHSTIM_TEST_CHILD_DB", db);
    env.insert("REACHSTIM_TEST_CHILD_CALIBRATION", calibration_);
    env.insert("REACHSTIM_TEST_CHILD_SETTINGS", dir_.filePath("child.ini"));
    env.insert("QT_QPA_PLATFORM", "offscreen");
    child.setProcessEnvironment(env);
    child.start(QCoreApplication::applicationFilePath(), {});
    QVERIFY(child.waitForStarted());
    QByteArray out;
    QVERIFY(QTest::qWaitFor(
        [&] {
          out += child.readAllStandardOutput();
          return out.contains("RECORDING ");
        },
        60000));
    const qint64 committedBefore = out.mid(out.indexOf("RECORDING ") + 10).trimmed().toLongLong();
    QTest::qWait(1000);  // a few more batches committed
    child.kill();        // SIGKILL: no destructor runs, the trial stays "running" in the file
    QVERIFY(child.waitForFinished());

    auto s = settings();
    MainWindow window(*s, options(db, 0.0), support::simulatedFor(options(db, 0.0)));
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QCOMPARE(window.recording().records().interruptedTrials(), 1);
    QVERIFY(window.recordingPanel()->noticeLabel()->isVisible());
    auto trials = window.recording().records().store()->trials();
    QVERIFY(trials.ok() && trials->size() == 1);
    auto info = window.recording().records().store()->trialInfo(trials->front().id);
    QVERIFY(info.ok());
    QCOMPARE(int(info->outcome), int(trials::TrialOutcome::Interrupted));
    QVERIFY(!info->running);
    QVERIFY(committedBefore > 0 && info->samples > committedBefore);
    qInfo("killed after %lld samples were committed; all kept", static_cast<long long>(info->samples));
  }

  // A database server that goes away mid-trial is no write failure: the trial goes on, the header says the
  // samples wait in memory, and once the server is back every sample is written and the trial stored.
  void anUnreachableServerIsShownAndTheTrialGoesOn() {
    const QString db = dir_.filePath("server-away.sqlite");
    auto s = settings();
    MainWindow window(*s, options(db, 10.0), support::simulatedFor(options(db, 10.0)));
    const auto away = failWritesWhenAsked(window, db, true);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.setupTab()->loadCalibration(calibration_).ok());
    QSignalSpy finished(&window.trialSession(), &gui::TrialController::trialFinished);
    QVERIFY(runDrinking(window));
    QVERIFY(QTest::qWaitFor([&] { return window.recording().current()->samplesWritten() > 0; }, 20000));
    away->store(true);
    gui::RecordingPanel* panel = window.recordingPanel();
    QVERIFY2(
        QTest::qWaitFor([&] { return panel->trialLabel()->text().contains("server is unreachable"); }, 5000),
        qPrintable(panel->trialLabel()->text()));
    QVERIFY(!panel->failureBox()->isVisible());
    QVERIFY(window.trialSession().running());
    QTest::qWait(500);
    away->store(false);
    QVERIFY(QTest::qWaitFor([&] { return !panel->trialLabel()->text().contains("unreachable"); }, 5000));
    QVERIFY(finished.wait(60000));
    const trials::TrialRecord& record = window.trialSession().trials().front();
    QCOMPARE(int(record.outcome), int(trials::TrialOutcome::Completed));
    auto trials = window.recording().records().store()->trials();
    QVERIFY(trials.ok() && trials->size() == 1);
    auto info = window.recording().records().store()->trialInfo(trials->front().id);
    QVERIFY(info.ok());
    QCOMPARE(info->samples, std::int64_t(record.samples.size()));  // nothing lost while it was away
  }

  void writeFailureStopNowEndsTheTrialAtOnce() {
    const QString db = dir_.filePath("fail-now.sqlite");
    auto s = settings();
    MainWindow window(*s, options(db, 10.0), support::simulatedFor(options(db, 10.0)));
    const auto fail = failWritesWhenAsked(window, db);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.setupTab()->loadCalibration(calibration_).ok());
    QVERIFY(runDrinking(window));
    auto& trials = window.trialSession();
    QVERIFY(QTest::qWaitFor([&] { return trials.status().movement == 0; }, 20000));
    QVERIFY(QTest::qWaitFor([&] { return window.recording().current()->samplesWritten() > 0; }, 5000));
    fail->store(true);
    gui::RecordingPanel* panel = window.recordingPanel();
    QVERIFY(QTest::qWaitFor([&] { return panel->failureBox()->isVisible(); }, 5000));
    QVERIFY2(panel->failureLabel()->text().contains("disk is full"),
             qPrintable(panel->failureLabel()->text()));
    QVERIFY(panel->stopAtEndButton()->isDefault());
    QVERIFY(QApplication::activeModalWidget() == nullptr);  // the emergency stop stays in reach
    QVERIFY(trials.running());
    const std::uint64_t written = window.recording().current()->samplesWritten();

    QTest::mouseClick(panel->stopNowButton(), Qt::LeftButton);
    // The abort is in the activity's mailbox now: every tick that starts from here on takes it first.
    const std::uint64_t postedBy = trials.activity()->ticksStarted();
    QVERIFY(!panel->failureBox()->isVisible());
    QVERIFY(QTest::qWaitFor([&] { return !trials.trials().empty(); }, 10000));
    const trials::TrialRecord& record = trials.trials().front();
    QCOMPARE(int(record.outcome), int(trials::TrialOutcome::Aborted));
    // The tick that takes the abort stops the mover and stimulates nothing, nor does any after it.
    QVERIFY(record.samples.size() > postedBy);
    for (std::size_t i = postedBy; i < record.samples.size(); ++i) {
      const auto& c = record.samples[i].charge_uC;
      QVERIFY2(c == MuscleArray{}, qPrintable(QString("record %1 (posted by %2, %3 records): %4 %5 %6 %7")
                                                  .arg(i)
                                                  .arg(postedBy)
                                                  .arg(record.samples.size())
                                                  .arg(c[0])
                                                  .arg(c[1])
                                                  .arg(c[2])
                                                  .arg(c[3])));
    }
    // What was committed before the failure is in the file; the trial, not closable, reads as interrupted.
    auto info = window.recording().records().store()->trialInfo(window.recording().current()->trialId());
    QVERIFY(info.ok());
    QCOMPARE(std::uint64_t(info->samples), written);
    QVERIFY(info->samples > 0);
    QCOMPARE(int(info->outcome), int(trials::TrialOutcome::Interrupted));
  }

  void writeFailureStopAtTheEndOfTheMovementHolds() {
    const QString db = dir_.filePath("fail-end.sqlite");
    auto s = settings();
    MainWindow window(*s, options(db, 10.0), support::simulatedFor(options(db, 10.0)));
    const auto fail = failWritesWhenAsked(window, db);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.setupTab()->loadCalibration(calibration_).ok());
    QVERIFY(runDrinking(window));
    auto& trials = window.trialSession();
    QVERIFY(QTest::qWaitFor([&] { return trials.status().movement == 0; }, 20000));
    fail->store(true);
    gui::RecordingPanel* panel = window.recordingPanel();
    QVERIFY(QTest::qWaitFor([&] { return panel->failureBox()->isVisible(); }, 5000));
    QTest::mouseClick(panel->stopAtEndButton(), Qt::LeftButton);
    QVERIFY(trials.paused());
    QVERIFY(trials.running());
    // The running movement ends, then the trial holds at its next question: nothing stimulated, brakes
    // locked, no further movement.
    QVERIFY(QTest::qWaitFor([&] { return trials.status().question != tasks::Question::None; }, 30000));
    const auto& records = trials.activity()->log().telemetry;
    const std::size_t heldFrom = records.size();
    const std::size_t movements = trials.movements().size();
    QVERIFY(QTest::qWaitFor([&] { return records.size() > heldFrom + 50; }, 10000));  // 2 s held
    QCOMPARE(trials.movements().size(), movements);
    for (std::size_t i = heldFrom; i < records.size(); ++i) {
      QCOMPARE(records[i].charge_uC, MuscleArray{});
      QVERIFY(records[i].brakes_locked[0] && records[i].brakes_locked[1] && records[i].brakes_locked[2]);
    }
    QVERIFY(trials.running());
    trials.abort();
    QVERIFY(QTest::qWaitFor([&] { return !trials.trials().empty(); }, 10000));
  }
};

// The child process of killedDuringATrialIsFoundInterruptedAtTheNextStart (the environment names its
// database): records a drinking trial until the parent kills it. Exit 1 if it cannot get that far.
int recordUntilKilled(const QString& db) {
  settings::AppSettings s(std::make_unique<QSettings>(qEnvironmentVariable("REACHSTIM_TEST_CHILD_SETTINGS"),
                                                      QSettings::IniFormat));
  const gui::BedsideOptions o = TstGuiRecording::options(db, 1.0);
  MainWindow window(s, o, support::simulatedFor(o));
  window.show();
  if (!QTest::qWaitForWindowExposed(&window) ||
      !window.setupTab()->loadCalibration(qEnvironmentVariable("REACHSTIM_TEST_CHILD_CALIBRATION")).ok() ||
      !TstGuiRecording::runDrinking(window) ||
      !QTest::qWaitFor([&] { return window.recording().current()->samplesWritten() > 0; }, 10000)) {
    return 1;
  }
  std::printf("RECORDING %llu\n",
              static_cast<unsigned long long>(window.recording().current()->samplesWritten()));
  std::fflush(stdout);
  QTest::qWait(60000);  // killed long before
  return 1;
}

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  if (const QString db = qEnvironmentVariable("REACHSTIM_TEST_CHILD_DB"); !db.isEmpty()) {
    return recordUntilKilled(db);
  }
  TstGuiRecording test;
  QTEST_SET_MAIN_SOURCE_PATH
  return QTest::qExec(&test, argc, argv);
}

#include "tst_gui_recording.moc"
