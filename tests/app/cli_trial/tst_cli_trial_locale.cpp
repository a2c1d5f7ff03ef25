// The files a headless trial writes keep '.' as the decimal separator under a German C locale (','):
// reachstim-cli runs with LC_ALL=de_DE.UTF-8 and writes the same bytes as under LC_ALL=C, and no number
// in them is written with a decimal comma (engine/common/c_format.h).
#include <QDir>
#include <QFile>
#include <QProcessEnvironment>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include "tests/support/cli_process.h"
#include "tests/support/german_locale.h"

namespace {

using reachstim::testing::runCli;

QProcessEnvironment localeEnvironment(const QString& locale) {
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  for (const char* name : {"LANG", "LANGUAGE", "LC_MESSAGES", "LC_NUMERIC"}) {
    env.remove(name);
  }
  env.insert("LC_ALL", locale);
  return env;
}

QByteArray contents(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// The cells of one CSV line (RFC 4180 quoting, as the report writers quote).
QStringList cells(const QString& line) {
  QStringList out;
  QString cell;
  bool quoted = false;
  for (qsizetype i = 0; i < line.size(); ++i) {
    const QChar c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out << cell;
      cell.clear();
    } else {
      cell += c;
    }
  }
  out << cell;
  return out;
}

// Where `path` has a number written with a decimal comma, or a row whose cells do not match the header
// (a comma-decimal number in an unquoted cell splits it in two).
QStringList commaDecimals(const QString& path) {
  static const QRegularExpression commaNumber("\\d,\\d");
  const QStringList lines = QString::fromUtf8(contents(path)).split('\n', Qt::SkipEmptyParts);
  QStringList found;
  if (lines.size() < 2) {
    return {path + ": no rows"};
  }
  const qsizetype columns = cells(lines[0]).size();
  for (qsizetype i = 1; i < lines.size(); ++i) {
    const QStringList row = cells(lines[i]);
    if (row.size() != columns) {
      found << QString("%1 line %2: %3 cells, header %4: %5")
                   .arg(path)
                   .arg(i + 1)
                   .arg(row.size())
                   .arg(columns)
                   .arg(lines[i]);
      continue;
    }
    for (const QString& cell : row) {
      if (cell.contains(commaNumber)) {
        found << QString("%1 line %2: \"%3\"").arg(path).arg(i + 1).arg(cell);
      }
    }
  }
  return found;
}

}  // namespace

class TstCliTrialLocale : public QObject {
  Q_OBJECT

 private slots:
  void germanLocaleWritesTheSameFiles() {
    const QString missing = reachstim::testing::ensureGermanLocale();
    QVERIFY2(missing.isEmpty(), qPrintable(missing));
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QStringList args = {"trial", "--subject", "S1", "--task", "drinking", "--out"};
    const auto german =
        runCli(args + QStringList{dir.filePath("de")}, 120000, localeEnvironment("de_DE.UTF-8"));
    QVERIFY2(german.exitCode == 0, german.err.constData());
    const auto c = runCli(args + QStringList{dir.filePath("c")}, 120000, localeEnvironment("C"));
    QVERIFY2(c.exitCode == 0, c.err.constData());

    // A movement's start event holds its target: "movement above_object started: hand to 0.423 ...".
    QVERIFY(contents(dir.filePath("de/events.csv")).contains("started: hand to 0."));
    QStringList problems;
    for (const char* file :
         {"events.csv", "timeseries.csv", "movements.csv", "poses.csv", "step_response.csv"}) {
      problems << commaDecimals(dir.filePath(QString("de/") + file));
      if (contents(dir.filePath(QString("de/") + file)) != contents(dir.filePath(QString("c/") + file))) {
        problems << QString("%1 differs between LC_ALL=de_DE.UTF-8 and LC_ALL=C").arg(file);
      }
    }
    QVERIFY2(problems.isEmpty(), qPrintable(problems.join("\n  ")));
  }
};

QTEST_GUILESS_MAIN(TstCliTrialLocale)
#include "tst_cli_trial_locale.moc"
