#include "app/settings/app_settings.h"

#include <QDir>
#include <QStandardPaths>

#include <algorithm>
#include <cmath>

namespace reachstim::settings {

namespace {

constexpr const char* kGeometry = "window/geometry";
constexpr const char* kState = "window/state";
constexpr const char* kLanguage = "ui/language";
constexpr const char* kMonitorWindow = "monitor/window_s";
constexpr const char* kGazeDwell = "gaze/dwell_s";
constexpr const char* kGazeDispersion = "gaze/dispersion";
constexpr const char* kRunMode = "session/run_mode";
constexpr const char* kFastFactor = "session/fast_factor";
constexpr const char* kBackend = "devices/backend";
constexpr const char* kStimulator = "devices/stimulator";
constexpr const char* kExoskeleton = "devices/exoskeleton";
constexpr const char* kGaze = "devices/gaze";
constexpr const char* kTracker = "devices/tracker";
constexpr const char* kSubject = "session/subject";
constexpr const char* kSeed = "session/seed";
constexpr const char* kExportDir = "reports/export_dir";
constexpr const char* kDatabase = "storage/database";

QString defaultExportDirectory() {
  const QString docs = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
  return QDir(docs.isEmpty() ? QDir::homePath() : docs).filePath("ReachStim");
}

// Converts and range-checks one value; invalid QVariant when it does not fit the spec.
QVariant validated(const SettingSpec& spec, const QVariant& v) {
  if (!v.isValid()) {
    return {};
  }
  switch (spec.type) {
    case SettingType::Bool: {
      const QString s = v.toString().trimmed().toLower();
      if (s == "true" || s == "1") {
        return true;
      }
      if (s == "false" || s == "0") {
        return false;
      }
      return {};
    }
    case SettingType::Int: {
      bool ok = false;
      int i = v.toInt(&ok);
      if (!ok) {
        return {};
      }
      if (spec.minimum.isValid()) {
        i = std::max(i, spec.minimum.toInt());
      }
      if (spec.maximum.isValid()) {
        i = std::min(i, spec.maximum.toInt());
      }
      return i;
    }
    case SettingType::Double: {
      bool ok = false;
      double d = v.toDouble(&ok);
      if (!ok || !std::isfinite(d)) {
        return {};
      }
      if (spec.minimum.isValid()) {
        d = std::max(d, spec.minimum.toDouble());
      }
      if (spec.maximum.isValid()) {
        d = std::min(d, spec.maximum.toDouble());
      }
      return d;
    }
    case SettingType::String: {
      const QString s = v.toString();
      if (!spec.choices.isEmpty() && !spec.choices.contains(s)) {
        return {};
      }
      return s;
    }
    case SettingType::Bytes:
      return v.toByteArray();
  }
  return {};
}

}  // namespace

const std::vector<SettingSpec>& AppSettings::schema() {
  static const std::vector<SettingSpec> kSchema = {
      {kGeometry,
       SettingType::Bytes,
       QByteArray(),
       {},
       {},
       {},
       "",
       "main window geometry (restored at start)"},
      {kState, SettingType::Bytes, QByteArray(), {}, {}, {}, "", "main window tool bars and docks"},
      {kLanguage,
       SettingType::String,
       "system",
       {},
       {},
       {"system", "en", "de", "it"},
       "",
       "user-interface language; \"system\" follows the system locale (English when it has no translation)"},
      {kMonitorWindow,
       SettingType::Double,
       60.0,
       10.0,
       120.0,
       {},
       "s",
       "visible time window of the live plots"},
      {kGazeDwell, SettingType::Double, 1.0, 0.3, 5.0, {}, "s", "gaze fixation time that selects a target"},
      {kGazeDispersion,
       SettingType::Double,
       0.06,
       0.01,
       0.3,
       {},
       "normalised",
       "largest spread of the gaze samples of one fixation (x range + y range)"},
      {kRunMode,
       SettingType::String,
       "realtime",
       {},
       {},
       {"realtime", "fast"},
       "",
       "virtual patient: 25 Hz wall clock, or a virtual clock faster than real time"},
      {kFastFactor, SettingType::Double, 20.0, 1.0, 1000.0, {}, "x real time", "speed of the fast mode"},
      {kBackend,
       SettingType::String,
       "sim",
       {},
       {},
       {"sim"},
       "",
       "the devices: sim = the virtual patient (hardware backends join here)"},
      {kStimulator,
       SettingType::String,
       QString(),
       {},
       {},
       {},
       "",
       "a real stimulator in place of the backend's own (rehastim1:PORT, rehastim2:PORT or rehamove3:PORT); "
       "empty = the backend's own"},
      {kExoskeleton,
       SettingType::String,
       QString(),
       {},
       {},
       {},
       "",
       "a real exoskeleton in place of the backend's own (exoboard:PORT[@BAUD]); empty = the backend's own"},
      {kGaze,
       SettingType::String,
       QString(),
       {},
       {},
       {},
       "",
       "the gaze source (mouse, or pupil:tcp://HOST:PORT[/SURFACE] for Pupil Core); empty = the mouse"},
      {kTracker,
       SettingType::String,
       QString(),
       {},
       {},
       {},
       "",
       "the camera that tracks the hand and the objects (kinect1[:DIR] or replay:DIR); empty = the backend's "
       "own"},
      {kSubject,
       SettingType::String,
       "S1",
       {},
       {},
       {"S1", "S2", "S3", "S4", "S5"},
       "",
       "virtual patient preset"},
      {kSeed, SettingType::Int, 1, 1, 1000000, {}, "", "virtual patient noise and object placement seed"},
      {kExportDir,
       SettingType::String,
       QString(),
       {},
       {},
       {},
       "",
       "folder for trial reports and calibration.json"},
      {kDatabase,
       SettingType::String,
       QString(),
       {},
       {},
       {},
       "",
       "SQLite file the trials are recorded into (empty: reachstim.sqlite in the user's data folder)"},
  };
  return kSchema;
}

const SettingSpec* AppSettings::spec(const QString& key) {
  for (const auto& s : schema()) {
    if (key == QLatin1String(s.key)) {
      return &s;
    }
  }
  return nullptr;
}

AppSettings::AppSettings(std::unique_ptr<QSettings> backing)
    : settings_(backing ? std::move(backing) : std::make_unique<QSettings>()) {}

QVariant AppSettings::value(const QString& key) const {
  const SettingSpec* s = spec(key);
  if (!s) {
    return {};
  }
  const QVariant stored = validated(*s, settings_->value(key));
  return stored.isValid() ? stored : s->defaultValue;
}

bool AppSettings::setValue(const QString& key, const QVariant& v) {
  const SettingSpec* s = spec(key);
  const QVariant checked = s ? validated(*s, v) : QVariant();
  if (!checked.isValid()) {
    return false;
  }
  settings_->setValue(key, checked);
  return true;
}

void AppSettings::reset(const QString& key) {
  settings_->remove(key);
}

QByteArray AppSettings::windowGeometry() const {
  return value(kGeometry).toByteArray();
}
void AppSettings::setWindowGeometry(const QByteArray& geometry) {
  setValue(kGeometry, geometry);
}
QByteArray AppSettings::windowState() const {
  return value(kState).toByteArray();
}
void AppSettings::setWindowState(const QByteArray& state) {
  setValue(kState, state);
}
QString AppSettings::language() const {
  return value(kLanguage).toString();
}
void AppSettings::setLanguage(const QString& language) {
  setValue(kLanguage, language);
}
double AppSettings::monitorWindowSeconds() const {
  return value(kMonitorWindow).toDouble();
}
void AppSettings::setMonitorWindowSeconds(double seconds) {
  setValue(kMonitorWindow, seconds);
}
double AppSettings::gazeDwellSeconds() const {
  return value(kGazeDwell).toDouble();
}
void AppSettings::setGazeDwellSeconds(double seconds) {
  setValue(kGazeDwell, seconds);
}
double AppSettings::gazeDispersion() const {
  return value(kGazeDispersion).toDouble();
}
void AppSettings::setGazeDispersion(double dispersion) {
  setValue(kGazeDispersion, dispersion);
}
RunMode AppSettings::runMode() const {
  return value(kRunMode).toString() == "fast" ? RunMode::Fast : RunMode::RealTime;
}
void AppSettings::setRunMode(RunMode mode) {
  setValue(kRunMode, mode == RunMode::Fast ? "fast" : "realtime");
}
double AppSettings::fastSpeedFactor() const {
  return value(kFastFactor).toDouble();
}
void AppSettings::setFastSpeedFactor(double factor) {
  setValue(kFastFactor, factor);
}
QString AppSettings::backend() const {
  return value(kBackend).toString();
}
void AppSettings::setBackend(const QString& backend) {
  setValue(kBackend, backend);
}
QString AppSettings::stimulator() const {
  return value(kStimulator).toString();
}
void AppSettings::setStimulator(const QString& spec) {
  setValue(kStimulator, spec);
}
QString AppSettings::exoskeleton() const {
  return value(kExoskeleton).toString();
}
void AppSettings::setExoskeleton(const QString& spec) {
  setValue(kExoskeleton, spec);
}
QString AppSettings::gaze() const {
  return value(kGaze).toString();
}
void AppSettings::setGaze(const QString& spec) {
  setValue(kGaze, spec);
}
QString AppSettings::tracker() const {
  return value(kTracker).toString();
}
void AppSettings::setTracker(const QString& spec) {
  setValue(kTracker, spec);
}
QString AppSettings::subject() const {
  return value(kSubject).toString();
}
void AppSettings::setSubject(const QString& subject) {
  setValue(kSubject, subject);
}
int AppSettings::seed() const {
  return value(kSeed).toInt();
}
void AppSettings::setSeed(int seed) {
  setValue(kSeed, seed);
}
QString AppSettings::exportDirectory() const {
  const QString dir = value(kExportDir).toString();
  return dir.isEmpty() ? defaultExportDirectory() : dir;
}
void AppSettings::setExportDirectory(const QString& dir) {
  setValue(kExportDir, dir);
}

QString AppSettings::databasePath() const {
  return value(kDatabase).toString();
}
void AppSettings::setDatabasePath(const QString& path) {
  setValue(kDatabase, path);
}

void AppSettings::sync() {
  settings_->sync();
}

}  // namespace reachstim::settings
