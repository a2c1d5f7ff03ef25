// Database rows read back (docs/SAFETY.md "Fuzzing"): the input is turned into rows of every table the
// application reads (patients, sessions, calibrations, trials, samples, events, movements), each column a
// value of any SQLite type the input chooses (NULL, integers, reals including NaN and infinities, text,
// blobs, or words the schema knows), written by a second connection that checks nothing, as a foreign or
// damaged file would hold them. Then everything is read back through the application's own code:
// SqlTrialStore (trials, trialInfo, loadTrial, sessions, calibrations), the exports of `reachstim-cli
// export` (trial and session files), the session report's content and the patient's progress figures.
// Properties: a trial that loads has the sample and event counts trialInfo() gives, every event detail is
// valid UTF-8 text, and a loaded trial saved again loads back the same.
#include "app/bedside/files/calibration_json.h"
#include "app/reports/patient_progress.h"
#include "app/reports/session_export.h"
#include "app/reports/session_report.h"
#include "app/reports/trial_export.h"
#include "app/storage/sql_trial_store.h"
#include "app/storage/trial_record_io.h"

#include <QCoreApplication>
#include <QDir>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTemporaryDir>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>

using namespace reachstim;

namespace {

struct Table {
  const char* name;
  std::initializer_list<const char*> columns;
};

// The schema's tables (app/storage/schema.cpp, latest version) with every column.
const Table kTables[] = {
    {"patients", {"id", "code", "notes", "created_at"}},
    {"sessions", {"id", "patient_id", "date", "therapist", "exoskeleton_notes", "electrode_notes"}},
    {"calibrations", {"id", "session_id", "kind", "format_version", "good", "result_json", "created_at"}},
    {"trials",
     {"id", "session_id", "subject", "trial_number", "task", "started_at", "ended_at", "running", "outcome",
      "end_s", "samples_dropped", "events_dropped"}},
    {"samples",
     {"trial_id",      "seq",           "time_s",      "theta_u",       "phi_u",         "theta_f",
      "ref_theta_u",   "ref_phi_u",     "ref_theta_f", "q_biceps",      "q_deltoid_ant", "q_deltoid_post",
      "q_deltoid_med", "brake_theta_u", "brake_phi_u", "brake_theta_f", "tracker_x_k",   "tracker_y_k",
      "tracker_z_k",   "tracker_valid", "movement",    "active_joint",  "phase"}},
    {"events", {"trial_id", "seq", "time_s", "kind", "detail"}},
    {"movements",
     {"trial_id", "ordinal", "name", "start_s", "end_s", "active_s", "target_x", "target_y", "target_z",
      "exo_x", "exo_y", "exo_z", "tracker_x", "tracker_y", "tracker_z", "tracker_valid", "slips",
      "corrections", "outcome"}},
};

// Words the readers look for, so the fuzzer reaches past the enum checks.
const char* const kWords[] = {
    "completed",
    "aborted",
    "emergency_stop",
    "interrupted",
    "reached",
    "saturated",
    "timed_out",
    "off_target",
    "unreachable",
    "info",
    "phase",
    "confirmation",
    "brake_slip",
    "safety_fault",
    "overrun",
    "setup",
    "2026-01-02",
    "2026-01-02T10:00:00Z",
    "drinking",
    "S1",
    "",
    "nan",
    "1e308",
    (R"({"stimulation":{"biceps":{"threshold_uC":4,"max_uC":12},"deltoid_ant":{"threshold_uC":5,"max_uC":15},)"
     R"("deltoid_post":{"threshold_uC":5,"max_uC":15},"deltoid_med":{"threshold_uC":6,"max_uC":18}}})"),
};

class Input {
 public:
  Input(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool empty() const { return at_ >= size_; }
  std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
  QByteArray bytes(std::size_t n) {
    n = std::min(n, size_ - std::min(at_, size_));
    QByteArray out(reinterpret_cast<const char*>(data_ + at_), static_cast<qsizetype>(n));
    at_ += n;
    return out;
  }
  template <typename T>
  T raw() {
    T value{};
    const QByteArray b = bytes(sizeof(T));
    std::memcpy(&value, b.constData(), static_cast<std::size_t>(b.size()));
    return value;
  }

  // One column value of the type the input chooses.
  QVariant value() {
    switch (byte() % 8) {
      case 0:
        return QVariant();
      case 1:
        return QVariant::fromValue(static_cast<qint64>(static_cast<std::int8_t>(byte())));  // ids, flags
      case 2:
        return QVariant::fromValue(raw<qint64>());
      case 3:
        return raw<double>();  // any bit pattern: NaN, infinities, denormals
      case 4:
        return QString::fromUtf8(bytes(byte()));
      case 5:
        return bytes(byte());  // a BLOB, where the schema says REAL or TEXT
      case 6:
        return QString::fromUtf8(kWords[byte() % std::size(kWords)]);
      default:
        return static_cast<double>(static_cast<std::int8_t>(byte())) / 4.0;
    }
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

// In memory when the machine has a tmpfs: the rows are rewritten for every input.
QString scratchTemplate() {
  return QDir("/dev/shm").exists() ? QString("/dev/shm/fuzz_db_rows-XXXXXX")
                                   : QDir::tempPath() + "/fuzz_db_rows-XXXXXX";
}

struct Fixture {
  QTemporaryDir dir{scratchTemplate()};
  std::unique_ptr<storage::SqlTrialStore> store;
  QSqlDatabase writer;

  Fixture() {
    auto opened = storage::SqlTrialStore::open(dir.filePath("fuzz.sqlite"));
    if (!opened) {
      std::fprintf(stderr, "fuzz_db_rows: %s\n", opened.error().c_str());
      std::abort();
    }
    store = std::move(opened.value());
    writer = QSqlDatabase::addDatabase("QSQLITE", "fuzz_db_rows_writer");
    writer.setDatabaseName(dir.filePath("fuzz.sqlite"));
    if (!writer.open()) {
      std::abort();
    }
    QSqlQuery(writer).exec("PRAGMA synchronous = OFF");  // the writer's commits need not survive a power cut
  }
};

Fixture& fixture() {
  static int argc = 1;
  static char name[] = "fuzz_db_rows";
  static char* argv[] = {name, nullptr};
  static QCoreApplication app(argc, argv);  // Qt SQL finds its drivers through the application
  static Fixture f;
  return f;
}

void writeRows(QSqlDatabase& db, Input& in) {
  QSqlQuery query(db);
  query.exec("BEGIN");
  for (const Table& t : kTables) {
    query.exec(QString("DELETE FROM %1").arg(t.name));
  }
  for (int rows = 0; rows < 200 && !in.empty(); ++rows) {
    const Table& t = kTables[in.byte() % std::size(kTables)];
    QStringList columns;
    QStringList marks;
    for (const char* c : t.columns) {
      columns << c;
      marks << "?";
    }
    query.prepare(QString("INSERT INTO %1 (%2) VALUES (%3)").arg(t.name, columns.join(','), marks.join(',')));
    for (std::size_t c = 0; c < t.columns.size(); ++c) {
      query.addBindValue(in.value());
    }
    query.exec();  // a row the schema refuses (NOT NULL, CHECK, a duplicate key) is simply not there
  }
  query.exec("COMMIT");
}

bool sameDouble(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || a == b;
}

bool sameSample(const TelemetryRecord& a, const TelemetryRecord& b) {
  bool same = sameDouble(a.time_s, b.time_s) && a.brakes_locked == b.brakes_locked &&
              a.tracker_valid == b.tracker_valid && a.movement == b.movement &&
              a.active_joint == b.active_joint && a.phase == b.phase;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    same = same && sameDouble(a.angles[j], b.angles[j]) && sameDouble(a.reference[j], b.reference[j]) &&
           sameDouble(a.tracker_k[j], b.tracker_k[j]);
  }
  for (std::size_t m = 0; m < kMuscleCount; ++m) {
    same = same && sameDouble(a.charge_uC[m], b.charge_uC[m]);
  }
  return same;
}

void check(bool property, const char* what) {
  if (!property) {
    std::fprintf(stderr, "fuzz_db_rows: %s\n", what);
    std::abort();
  }
}

void readTrial(storage::SqlTrialStore& store, std::int64_t id, const QString& out) {
  auto info = store.trialInfo(id);
  auto record = store.loadTrial(id);
  if (!info || !record) {
    return;  // refused with a message: fine
  }
  check(static_cast<std::int64_t>(record->samples.size()) == info->samples,
        "loaded samples != trialInfo count");
  check(static_cast<std::int64_t>(record->events.size()) == info->events, "loaded events != trialInfo count");
  for (const Event& e : record->events) {
    const QByteArray detail(e.detail.data(),
                            static_cast<qsizetype>(strnlen(e.detail.data(), e.detail.size())));
    check(QString::fromUtf8(detail).toUtf8() == detail, "an event detail is not valid UTF-8");
  }
  (void)reports::trialPlots(*record);
  (void)reports::exportTrial(store, id, out);
  // Saved again, it reads back the same.
  auto saved = storage::saveTrialRecord(store, *record);
  check(saved.ok(), "a loaded trial could not be saved again");
  auto again = store.loadTrial(*saved);
  check(again.ok(), "a saved trial could not be loaded");
  check(again->samples.size() == record->samples.size() && again->events.size() == record->events.size() &&
            again->movements.size() == record->movements.size() && again->outcome == record->outcome,
        "a trial saved again reads back different counts");
  for (std::size_t i = 0; i < record->samples.size(); ++i) {
    check(sameSample(record->samples[i], again->samples[i]), "a sample saved again reads back different");
  }
  for (std::size_t i = 0; i < record->events.size(); ++i) {
    // The detail is NUL-terminated text: what follows an embedded NUL is not part of it.
    check(std::strcmp(record->events[i].detail.data(), again->events[i].detail.data()) == 0 &&
              record->events[i].kind == again->events[i].kind,
          "an event saved again reads back different");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Fixture& f = fixture();
  Input in(data, size);
  writeRows(f.writer, in);
  storage::SqlTrialStore& store = *f.store;
  const QString out = f.dir.filePath("export");

  auto trials = store.trials(0);
  if (trials) {
    for (std::size_t i = 0; i < trials->size() && i < 4; ++i) {
      readTrial(store, (*trials)[i].id, out);
    }
  }
  QSqlQuery ids(f.writer);
  ids.exec("SELECT id, code FROM patients LIMIT 4");
  std::vector<std::pair<std::int64_t, QString>> patients;
  while (ids.next()) {
    patients.emplace_back(ids.value(0).toLongLong(), ids.value(1).toString());
  }
  for (const auto& [id, code] : patients) {
    (void)store.patientById(id);
    (void)store.patientByCode(code);
    (void)store.lastGoodCalibration(id, "setup");
    (void)reports::patientProgress(store, code);
    auto sessions = store.sessionsOf(id);
    if (!sessions) {
      continue;
    }
    for (std::size_t i = 0; i < sessions->size() && i < 3; ++i) {
      const std::int64_t session = (*sessions)[i].id;
      if (auto calibrations = store.calibrationsOf(session)) {
        for (const auto& c : *calibrations) {
          (void)bedside::calibrationFromJson(c.result);
          (void)reports::stimulationRanges(c.result);
        }
      }
      if (auto report = reports::loadSessionReport(store, session)) {
        (void)reports::sessionJson(*report);
        (void)reports::sessionReportSections(*report);
        (void)reports::sessionReportTitle(*report);
      }
      (void)reports::exportSession(store, session, out);
    }
  }
  return 0;
}
