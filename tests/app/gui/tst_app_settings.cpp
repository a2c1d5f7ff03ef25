// The settings schema: defaults, ranges, choices and type checks hold for values written through the
// typed accessors and for values a hand-edited settings file contains.
#include "app/settings/app_settings.h"

#include <QTemporaryDir>
#include <QtTest>

using reachstim::settings::AppSettings;
using reachstim::settings::RunMode;

class TstAppSettings : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

  std::unique_ptr<QSettings> iniFile(const QString& name) {
    return std::make_unique<QSettings>(dir_.filePath(name), QSettings::IniFormat);
  }

 private slots:
  void defaultsComeFromTheSchema() {
    AppSettings s(iniFile("defaults.ini"));
    QCOMPARE(s.language(), QString("system"));
    QCOMPARE(s.monitorWindowSeconds(), 60.0);
    QCOMPARE(s.gazeDwellSeconds(), 1.0);
    QCOMPARE(s.gazeDispersion(), 0.06);
    QCOMPARE(s.runMode(), RunMode::RealTime);
    QCOMPARE(s.subject(), QString("S1"));
    QVERIFY(s.windowGeometry().isEmpty());
    QVERIFY(!s.exportDirectory().isEmpty());
    for (const auto& spec : AppSettings::schema()) {
      QVERIFY2(
          s.value(spec.key) == spec.defaultValue || spec.type == reachstim::settings::SettingType::String,
          spec.key);
      QVERIFY(QString(spec.description).size() > 5);
    }
  }

  void valuesAreClampedAndChoicesEnforced() {
    AppSettings s(iniFile("ranges.ini"));
    s.setMonitorWindowSeconds(500.0);
    QCOMPARE(s.monitorWindowSeconds(), 120.0);
    s.setMonitorWindowSeconds(1.0);
    QCOMPARE(s.monitorWindowSeconds(), 10.0);
    s.setLanguage("fr");  // not offered: nothing stored
    QCOMPARE(s.language(), QString("system"));
    s.setLanguage("de");
    QCOMPARE(s.language(), QString("de"));
    s.setRunMode(RunMode::Fast);
    QCOMPARE(s.runMode(), RunMode::Fast);
    QVERIFY(!s.setValue("no/such/key", 3));
    QVERIFY(!s.value("no/such/key").isValid());
    s.setWindowGeometry(QByteArray("geometry"));
    QCOMPARE(s.windowGeometry(), QByteArray("geometry"));
  }

  void deviceSpecsAreStoredUnderDevices() {
    AppSettings s(iniFile("devices.ini"));
    QVERIFY(s.exoskeleton().isEmpty());  // the backend's own
    s.setExoskeleton("exoboard:/dev/ttyACM0");
    s.setStimulator("rehastim1:/dev/ttyUSB0");
    QVERIFY(s.gaze().isEmpty());  // the mouse
    s.setGaze("pupil:tcp://127.0.0.1:50020/screen");
    s.sync();
    QSettings raw(dir_.filePath("devices.ini"), QSettings::IniFormat);
    QCOMPARE(raw.value("devices/exoskeleton").toString(), QString("exoboard:/dev/ttyACM0"));
    QCOMPARE(raw.value("devices/stimulator").toString(), QString("rehastim1:/dev/ttyUSB0"));
    QCOMPARE(raw.value("devices/gaze").toString(), QString("pupil:tcp://127.0.0.1:50020/screen"));
  }

  void theTrackerSpecIsStoredUnderDevices() {
    AppSettings s(iniFile("tracker.ini"));
    QVERIFY(s.tracker().isEmpty());  // the backend's own
    s.setTracker("replay:/data/session");
    s.sync();
    QSettings raw(dir_.filePath("tracker.ini"), QSettings::IniFormat);
    QCOMPARE(raw.value("devices/tracker").toString(), QString("replay:/data/session"));
    QCOMPARE(AppSettings(iniFile("tracker.ini")).tracker(), QString("replay:/data/session"));
  }

  void aHandEditedFileCannotLeaveTheSchema() {
    {
      QSettings raw(dir_.filePath("edited.ini"), QSettings::IniFormat);
      raw.setValue("monitor/window_s", "banana");
      raw.setValue("gaze/dwell_s", "-4");
      raw.setValue("session/run_mode", "warp");
      raw.setValue("session/seed", "42");
    }
    AppSettings s(iniFile("edited.ini"));
    QCOMPARE(s.monitorWindowSeconds(), 60.0);  // not a number: default
    QCOMPARE(s.gazeDwellSeconds(), 0.3);       // below range: clamped
    QCOMPARE(s.runMode(), RunMode::RealTime);  // not a choice: default
    QCOMPARE(s.seed(), 42);
    s.reset("session/seed");
    QCOMPARE(s.seed(), 1);
  }
};

QTEST_GUILESS_MAIN(TstAppSettings)
#include "tst_app_settings.moc"
