#pragma once
// The clinician application's user-interface preferences, as ONE declarative schema over QSettings
// (STYLE.md item 12): every key has a type, a default, a range or a list of choices, a unit and a
// description, and is read and written only through the typed accessors below. A stored value that has
// the wrong type or lies outside its range reads as the default (or is clamped), so a hand-edited or
// stale settings file can never put the application into a state the schema does not allow.
// Calibration results are NOT settings: they are versioned calibration.json files.
//
// Threading: GUI thread only (QSettings itself is reentrant, but the application uses one instance).

#include <QByteArray>
#include <QSettings>
#include <QString>
#include <QStringList>
#include <QVariant>

#include <memory>
#include <vector>

namespace reachstim::settings {

enum class SettingType { Bool, Int, Double, String, Bytes };

struct SettingSpec {
  const char* key;
  SettingType type;
  QVariant defaultValue;
  QVariant minimum;  // Int/Double: inclusive range; invalid = unbounded
  QVariant maximum;
  QStringList choices;  // String: the allowed values; empty = any string
  const char* unit;     // "s", "normalised", "" ...
  const char* description;
};

// How the tick loop runs on the virtual patient: at 25 Hz of wall-clock time (what a clinic sees), or on a
// virtual clock faster than real time (demonstrations, tests).
enum class RunMode { RealTime, Fast };

class AppSettings {
 public:
  // GUI thread. Uses `backing` (e.g. an ini file in tests) or, when null, the application's QSettings.
  explicit AppSettings(std::unique_ptr<QSettings> backing = nullptr);

  // Any thread. The whole schema, in a stable order (for a settings dialog and for tests).
  static const std::vector<SettingSpec>& schema();
  // Any thread. The spec of `key`, nullptr for keys not in the schema.
  static const SettingSpec* spec(const QString& key);

  // GUI thread. The stored value of `key` validated against its spec (default when missing or invalid,
  // clamped into its range). Invalid QVariant for keys not in the schema.
  QVariant value(const QString& key) const;
  // GUI thread. Stores `v` after the same validation; false (nothing stored) for unknown keys and values
  // that cannot be converted to the key's type.
  bool setValue(const QString& key, const QVariant& v);
  // GUI thread. Removes the stored value, so the default applies again.
  void reset(const QString& key);

  // GUI thread. Typed accessors (one per schema key).
  QByteArray windowGeometry() const;
  void setWindowGeometry(const QByteArray& geometry);
  QByteArray windowState() const;
  void setWindowState(const QByteArray& state);
  QString language() const;  // "system" (the system locale's, see app/i18n/language.h), "en", "de", "it"
  void setLanguage(const QString& language);
  double monitorWindowSeconds() const;  // live plots' visible window
  void setMonitorWindowSeconds(double seconds);
  double gazeDwellSeconds() const;  // fixation time that selects a target on the gaze screen
  void setGazeDwellSeconds(double seconds);
  double gazeDispersion() const;  // fixation dispersion, normalised screen units
  void setGazeDispersion(double dispersion);
  RunMode runMode() const;
  void setRunMode(RunMode mode);
  double fastSpeedFactor() const;  // how many times faster than real time the fast mode runs
  void setFastSpeedFactor(double factor);
  QString backend() const;  // the devices' backend spec (--backend): "sim"
  void setBackend(const QString& backend);
  QString stimulator() const;  // --stimulator: "" (the backend's own) or e.g. "rehastim1:/dev/ttyUSB0"
  void setStimulator(const QString& spec);
  QString exoskeleton() const;  // --exoskeleton: "" (the backend's own) or e.g. "exoboard:/dev/ttyACM0"
  void setExoskeleton(const QString& spec);
  QString gaze() const;  // --gaze: "" (the mouse), "mouse" or e.g. "pupil:tcp://127.0.0.1:50020/screen"
  void setGaze(const QString& spec);
  QString tracker() const;  // --tracker: "" (the backend's own) or e.g. "kinect1", "replay:/data/session"
  void setTracker(const QString& spec);
  QString subject() const;  // virtual patient preset
  void setSubject(const QString& subject);
  int seed() const;  // virtual patient noise and object placement
  void setSeed(int seed);
  QString exportDirectory() const;  // where trial reports and calibration.json go
  void setExportDirectory(const QString& dir);
  QString databasePath() const;  // the recording database; empty = the default file
  void setDatabasePath(const QString& path);

  // GUI thread. Writes pending changes (QSettings also does this on destruction).
  void sync();
  // GUI thread. The backing store (for tests that inspect the file).
  QSettings& store() { return *settings_; }

 private:
  std::unique_ptr<QSettings> settings_;
};

}  // namespace reachstim::settings
