// German and Italian are complete and stay complete: every message of translations/reachstim_{de,it}.ts
// is translated with the source's placeholders; lupdate over today's sources adds no unfinished message
// (so a new tr() text fails here until it is translated: run scripts/update-translations.sh); the
// embedded .qm files load through app/gui/language.h and translate the real classes' texts; every
// context is one tr() looks up at run time; the task texts list in app/gui/task_texts.cpp covers every
// text of the shipped task files.
#include "app/gui/device_status.h"
#include "app/gui/language.h"
#include "app/gui/main_window.h"
#include "app/gui/task_texts.h"
#include "widgets/wizard/threshold_page.h"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLibraryInfo>
#include <QLocale>
#include <QProcess>
#include <QRegularExpression>
#include <QSet>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <QtTest>

using namespace reachstim::gui;

namespace {

const QString kSourceDir = QStringLiteral(REACHSTIM_SOURCE_DIR);
const QString kLupdate = QStringLiteral("/usr/lib/qt6/bin/lupdate");
const QStringList kLanguages = {"de", "it"};

QString tsPath(const QString& language) {
  return kSourceDir + "/translations/reachstim_" + language + ".ts";
}

struct Message {
  QString context;
  QString source;
  QString type;              // the <translation> type: "" when finished, "unfinished", "vanished", "obsolete"
  QStringList translations;  // one entry, or one per numerus form
  bool numerus = false;

  QString name() const { return "[" + context + "] \"" + source + "\""; }
};

struct TsFile {
  QString language;  // the <TS language> attribute
  QList<Message> messages;
  QString error;
};

TsFile readTs(const QString& path) {
  TsFile ts;
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) {
    ts.error = "cannot open " + path;
    return ts;
  }
  QXmlStreamReader xml(&file);
  QString context;
  Message m;
  while (!xml.atEnd()) {
    xml.readNext();
    if (!xml.isStartElement()) {
      if (xml.isEndElement() && xml.name() == u"message") {
        ts.messages << m;
      }
      continue;
    }
    const auto name = xml.name();
    if (name == u"TS") {
      ts.language = xml.attributes().value("language").toString();
    } else if (name == u"name") {
      context = xml.readElementText();
    } else if (name == u"message") {
      m = Message{context, {}, {}, {}, xml.attributes().value("numerus") == u"yes"};
    } else if (name == u"source") {
      m.source = xml.readElementText();
    } else if (name == u"translation") {
      m.type = xml.attributes().value("type").toString();
      if (!m.numerus) {
        m.translations << xml.readElementText();
      }
    } else if (name == u"numerusform") {
      m.translations << xml.readElementText();
    }
  }
  if (xml.hasError()) {
    ts.error = path + ": " + xml.errorString();
  }
  return ts;
}

// %1..%99 (also %L1), %n / %Ln, and QProgressBar's %v %p %m.
QSet<QString> placeholders(const QString& text) {
  static const QRegularExpression re("%(?:L?[1-9][0-9]?|L?n|[vpm])(?![A-Za-z])");
  QSet<QString> found;
  for (auto it = re.globalMatch(text); it.hasNext();) {
    found.insert(it.next().captured());
  }
  return found;
}

// Why `m` is not a usable translation; empty when it is.
QString problemOf(const Message& m) {
  if (!m.type.isEmpty()) {
    return m.type;
  }
  if (m.translations.isEmpty()) {
    return "no translation";
  }
  const QSet<QString> expected = placeholders(m.source);
  for (const QString& t : m.translations) {
    if (t.trimmed().isEmpty()) {
      return "empty translation";
    }
    if (placeholders(t) != expected) {
      return "placeholders differ: \"" + t + "\"";
    }
  }
  return {};
}

QStringList problems(const TsFile& ts) {
  QStringList list;
  if (!ts.error.isEmpty()) {
    list << ts.error;
  }
  for (const Message& m : ts.messages) {
    if (const QString p = problemOf(m); !p.isEmpty()) {
      list << m.name() + ": " + p;
    }
  }
  return list;
}

}  // namespace

class TstTranslations : public QObject {
  Q_OBJECT

 private slots:
  void everyMessageIsTranslated_data() {
    QTest::addColumn<QString>("language");
    for (const QString& l : kLanguages) {
      QTest::newRow(qPrintable(l)) << l;
    }
  }
  void everyMessageIsTranslated() {
    QFETCH(QString, language);
    const TsFile ts = readTs(tsPath(language));
    QVERIFY2(ts.language.startsWith(language), qPrintable(tsPath(language) + ": language " + ts.language));
    QVERIFY2(ts.messages.size() > 100, qPrintable(QString::number(ts.messages.size()) + " messages"));
    const QStringList p = problems(ts);
    QVERIFY2(p.isEmpty(), qPrintable(QString("%1 of %2 messages in %3 are not finished:\n  %4")
                                         .arg(p.size())
                                         .arg(ts.messages.size())
                                         .arg(tsPath(language), p.join("\n  "))));
  }

  // What scripts/update-translations.sh would do, into a copy: no new text may come out unfinished.
  void theSourcesHaveNoUntranslatedText_data() { everyMessageIsTranslated_data(); }
  void theSourcesHaveNoUntranslatedText() {
    QFETCH(QString, language);
    if (!QFile::exists(kLupdate)) {
      QSKIP("lupdate is not installed (package qt6-l10n-tools)");
    }
    QTemporaryDir tmp;
    QVERIFY(tmp.isValid());
    const QString copy = tmp.filePath("reachstim_" + language + ".ts");
    QVERIFY(QFile::copy(tsPath(language), copy));
    QFile::setPermissions(copy, QFile::ReadOwner | QFile::WriteOwner);
    QProcess lupdate;
    lupdate.setWorkingDirectory(kSourceDir);
    lupdate.setProcessChannelMode(QProcess::MergedChannels);
    // The same options as scripts/update-translations.sh.
    lupdate.start(kLupdate, {"-silent", "-I", kSourceDir, "-no-obsolete", "-locations", "none",
                             "-source-language", "en", "app", "widgets", "-ts", copy});
    QVERIFY(lupdate.waitForFinished(90000));
    QVERIFY2(lupdate.exitCode() == 0, lupdate.readAll().constData());

    const TsFile updated = readTs(copy);
    const QStringList p = problems(updated);
    QVERIFY2(p.isEmpty(),
             qPrintable(QString("%1 text(s) in app/ or widgets/ have no finished %2 translation; "
                                "run scripts/update-translations.sh and translate them in %3:\n  %4")
                            .arg(p.size())
                            .arg(language, tsPath(language), p.join("\n  "))));
  }

  void systemLanguageIsChosenFromTheLocale() {
    QCOMPARE(resolveLanguage("system", QLocale(QLocale::German, QLocale::Germany).uiLanguages()),
             QString("de"));
    QCOMPARE(resolveLanguage("system", QLocale(QLocale::Italian, QLocale::Switzerland).uiLanguages()),
             QString("it"));
    QCOMPARE(resolveLanguage("system", {"de_AT"}), QString("de"));
    QCOMPARE(resolveLanguage("system", {"fr-FR", "it-IT", "de-DE"}), QString("it"));
    QCOMPARE(resolveLanguage("system", {"en-GB", "de-DE"}), QString("en"));  // English first wins
    QCOMPARE(resolveLanguage("system", {"fr-FR", "es"}), QString("en"));
    QCOMPARE(resolveLanguage("system", {}), QString("en"));
    QCOMPARE(resolveLanguage("de", {"it-IT"}), QString("de"));  // a forced language ignores the locale
    QCOMPARE(resolveLanguage("en", {"de-DE"}), QString("en"));
    QCOMPARE(resolveLanguage("fr", {"de-DE"}), QString("en"));
    QVERIFY(translationResource("en").isEmpty());
    QCOMPARE(translationResource("it"), QString(":/i18n/reachstim_it.qm"));
  }

  void embeddedGermanTranslatesTheScreens() {
    Translators translators;
    QVERIFY(translators.install(resolveLanguage("system", QLocale(QLocale::German).uiLanguages())));
    QCOMPARE(translators.language(), QString("de"));
    QVERIFY(translators.hasApplication());
    // Through the classes' own tr() (their meta-objects' names): this also proves lupdate gave the messages
    // the contexts tr() looks up at run time (namespaces included).
    QCOMPARE(reachstim::gui::MainWindow::tr("1  Set-up"), QString("1  Einrichtung"));
    QCOMPARE(reachstim::gui::MainWindow::tr("2  Task trial"), QString("2  Aufgabendurchgang"));
    QCOMPARE(reachstim::gui::MainWindow::tr("3  Results"), QString("3  Ergebnisse"));
    QCOMPARE(reachstim::wizard::ThresholdPage::tr("Stimulation thresholds"),
             QString("Stimulationsschwellen"));
    QCOMPARE(taskStateText(reachstim::tasks::TaskState::EmergencyStopped), QString("NOT-AUS"));
    QCOMPARE(taskTextKey("drinking.grasp_cup"), QString("Greifen Sie den Henkel der Tasse."));
    QCOMPARE(movementText("above_object"), QString("über dem Gegenstand"));
    QCOMPARE(taskTitleText("Drink from a cup"), QString("Aus einer Tasse trinken"));
    QCOMPARE(reachstim::gui::DeviceStatusPanel::tr("connected"), QString("verbunden"));
    // The device names: lupdate 6.4 once filed them under "DeviceStatusPanel" (a `constexpr std::size_t`
    // line before them lost the namespace); device_status.cpp keeps that constant below the helpers.
    QCOMPARE(reachstim::gui::DeviceStatusPanel::tr("Exoskeleton"), QString("Exoskelett"));

    translators.remove();
    QCOMPARE(reachstim::gui::MainWindow::tr("3  Results"), QString("3  Results"));
  }

  void embeddedItalianTranslatesTheScreens() {
    Translators translators;
    QVERIFY(translators.install("it"));
    QCOMPARE(reachstim::gui::MainWindow::tr("1  Set-up"), QString("1  Configurazione"));
    QCOMPARE(reachstim::gui::MainWindow::tr("3  Results"), QString("3  Risultati"));
    QCOMPARE(taskStateText(reachstim::tasks::TaskState::EmergencyStopped), QString("ARRESTO DI EMERGENZA"));
    QCOMPARE(movementText("rest"), QString("riposo"));
    // Qt's own texts (dialog buttons) come from qtbase_it.qm when the system has it (Debian package
    // qt6-translations-l10n); without it the application's texts still load.
    if (!translators.hasQt()) {
      qInfo("no %s.qm in %s", qPrintable(qtTranslationName("it")),
            qPrintable(QLibraryInfo::path(QLibraryInfo::TranslationsPath)));
    }
  }

  // tr() looks a text up under its class's qualified name; a context lupdate made up (it cannot always
  // resolve a class or namespace) is never looked up, so its translations would silently not show.
  // Every namespaced context must name a class of app/ or widgets/, every other one must be spelled out
  // in the sources (translate("X", ...), QT_TRANSLATE_NOOP("X", ...), Q_DECLARE_TR_FUNCTIONS(X)).
  void everyContextIsOneThatTrLooksUp() {
    QString sources;
    for (const char* dir : {"app", "widgets"}) {
      QDirIterator it(kSourceDir + "/" + dir, {"*.h", "*.cpp"}, QDir::Files, QDirIterator::Subdirectories);
      while (it.hasNext()) {
        QFile f(it.next());
        QVERIFY(f.open(QIODevice::ReadOnly));
        sources += QString::fromUtf8(f.readAll());
      }
    }
    QSet<QString> contexts;
    for (const Message& m : readTs(tsPath("de")).messages) {
      contexts.insert(m.context);
    }
    QStringList unknown;
    for (const QString& c : contexts) {
      const QString e = QRegularExpression::escape(c);
      const QString pattern =
          c.contains("::")
              ? QString("\\b(class|struct)\\s+%1\\b").arg(QRegularExpression::escape(c.section("::", -1)))
              : QString("(translate|QT_TRANSLATE_NOOP3?)\\(\\s*\"%1\"|Q_DECLARE_TR_FUNCTIONS\\(%1\\)").arg(e);
      if (!sources.contains(QRegularExpression(pattern))) {
        unknown << c;
      }
    }
    // Known: lupdate 6.4 files device_status.cpp's deviceName() under "DeviceStatusPanel" (see above).
    const bool deviceStatusMisfiled = unknown.removeAll("DeviceStatusPanel") > 0;
    unknown.sort();
    QVERIFY2(unknown.isEmpty(),
             qPrintable("contexts tr() never looks up (lupdate could not resolve the class "
                        "or namespace; is the header included with its full path?): " +
                        unknown.join(", ")));
    QVERIFY(!deviceStatusMisfiled);
  }

  void englishInstallsNothing() {
    Translators translators;
    QVERIFY(translators.install("en"));
    QVERIFY(!translators.hasApplication());
    QCOMPARE(reachstim::gui::MainWindow::tr("3  Results"), QString("3  Results"));
    QCOMPARE(movementText("above_object"), QString("above the object"));
    QCOMPARE(movementText("not_in_the_list"), QString("not in the list"));
    QCOMPARE(taskTextKey("no.such.key"), QString("no.such.key"));
  }

  // lupdate cannot read JSON: app/gui/task_texts.cpp lists the task files' texts by hand.
  void theTaskTextListCoversEveryTaskFile() {
    const QDir dir(kSourceDir + "/resources/tasks");
    const QStringList files = dir.entryList({"*.json"}, QDir::Files);
    QVERIFY(files.size() >= 4);
    QStringList missing;
    for (const QString& name : files) {
      QFile file(dir.filePath(name));
      QVERIFY(file.open(QIODevice::ReadOnly));
      QJsonParseError error{};
      const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &error);
      QVERIFY2(doc.isObject(), qPrintable(name + ": " + error.errorString()));
      const auto check = [&](const QString& where, const QString& field, const QString& value) {
        const std::string v = value.toStdString();
        const bool known = field == "title"  ? isKnownTaskTitle(v)
                           : field == "text" ? isKnownTaskTextKey(v)
                                             : isKnownMovement(v);
        if (!known) {
          missing << name + " " + where + " " + field + " \"" + value + "\"";
        }
      };
      const QJsonObject root = doc.object();
      check("", "title", root.value("title").toString());
      const QJsonArray steps = root.value("steps").toArray();
      for (qsizetype i = 0; i < steps.size(); ++i) {
        const QJsonObject step = steps[i].toObject();
        const QString where = QString("steps[%1]").arg(i);
        for (const char* field : {"text", "movement", "stop_goes_to"}) {
          if (step.contains(field)) {
            check(where, field, step.value(field).toString());
          }
        }
        const QJsonObject target = step.value("target").toObject();
        if (target.contains("relative_to")) {
          check(where, "relative_to", target.value("relative_to").toString());
        }
      }
    }
    QVERIFY2(missing.isEmpty(), qPrintable("add these to app/gui/task_texts.cpp (and translate them):\n  " +
                                           missing.join("\n  ")));
  }
};

QTEST_GUILESS_MAIN(TstTranslations)
#include "tst_translations.moc"
