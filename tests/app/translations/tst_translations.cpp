// German and Italian are complete and stay complete: every message of translations/reachstim_{de,it}.ts
// is translated with the source's placeholders; lupdate over today's sources adds no unfinished message
// (so a new tr() text fails here until it is translated: run scripts/update-translations.sh); the
// embedded .qm files load through app/i18n/language.h and translate the real classes' texts; every
// context is one tr() looks up at run time; the task texts list in app/gui/task_texts.cpp covers every
// text of the shipped task files. What the translations cannot see is checked on the programs: the task
// list's titles, who raised an emergency stop, the --help of both executables and the screens' number
// format in German.
#include "app/gui/device_status.h"
#include "app/gui/main_window.h"
#include "app/gui/task_texts.h"
#include "app/gui/trial_controller.h"
#include "app/i18n/language.h"
#include "tests/support/cli_process.h"
#include "widgets/indicators/screen_number.h"
#include "widgets/wizard/shoulder_page.h"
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
using namespace reachstim::i18n;
using reachstim::screenNumber;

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

// The environment of a program run in `locale` ("de_DE.UTF-8"): QLocale::system() reads these variables
// itself, so the C locale need not be installed for the language to follow.
QProcessEnvironment localeEnvironment(const QString& locale) {
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  for (const char* name : {"LANGUAGE", "LANG", "LC_MESSAGES"}) {
    env.remove(name);
  }
  env.insert("LC_ALL", locale);
  env.insert("QT_QPA_PLATFORM", "offscreen");
  return env;
}

// The lines of `translated` that equal a line of `english` (blank lines aside): text --help left English.
QStringList untranslatedLines(const QByteArray& english, const QByteArray& translated) {
  const QStringList source = QString::fromUtf8(english).split('\n');
  QStringList same;
  for (const QString& line : QString::fromUtf8(translated).split('\n')) {
    if (!line.trimmed().isEmpty() && source.contains(line)) {
      same << line;
    }
  }
  return same;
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
      QFAIL("lupdate is not installed: scripts/install-deps.sh installs qt6-l10n-tools");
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

  // The task list shows each task's title, translated (not its file name).
  void theTaskListIsTranslated_data() { everyMessageIsTranslated_data(); }
  void theTaskListIsTranslated() {
    QFETCH(QString, language);
    const QStringList names = TrialController::taskNames();
    QVERIFY(names.size() >= 4);
    QStringList english;
    for (const QString& name : names) {
      english << TrialController::taskTitle(name);
    }
    Translators translators;
    QVERIFY(translators.install(language));
    QStringList untranslated;
    for (qsizetype i = 0; i < names.size(); ++i) {
      const QString shown = TrialController::taskTitle(names[i]);
      if (shown == names[i] || shown == english[i]) {
        untranslated << names[i] + ": \"" + shown + "\"";
      }
    }
    QVERIFY2(untranslated.isEmpty(),
             qPrintable("task list entries not in " + language + ": " + untranslated.join(", ")));
  }

  // "Emergency stop (%1): ...": every source of a stop has its word in German (Italian keeps "software").
  void everyEmergencyStopSourceIsTranslated() {
    QStringList english;
    for (std::uint8_t i = 0; i < reachstim::kEStopSourceCount; ++i) {
      english << emergencyStopSourceText(static_cast<reachstim::EStopSource>(i));
    }
    QCOMPARE(english.value(2), QString("keyboard"));
    Translators translators;
    QVERIFY(translators.install("de"));
    for (std::uint8_t i = 0; i < reachstim::kEStopSourceCount; ++i) {
      const QString german = emergencyStopSourceText(static_cast<reachstim::EStopSource>(i));
      QVERIFY2(!german.isEmpty() && german != english[i], qPrintable(english[i] + " -> " + german));
    }
    QCOMPARE(emergencyStopSourceText(reachstim::EStopSource::Keyboard), QString("Tastatur"));
    QVERIFY(translators.install("it"));
    QCOMPARE(emergencyStopSourceText(reachstim::EStopSource::Keyboard), QString("tastiera"));
  }

  // reachstim-cli's "help" and every "COMMAND --help" in the locale's language: no line stays English
  // (the synopses and option names are not part of any line alone), and the usage line keeps the command.
  void cliHelpFollowsTheLocale_data() {
    QTest::addColumn<QString>("locale");
    QTest::addColumn<QString>("usage");
    QTest::newRow("de") << "de_DE.UTF-8"
                        << "Aufruf: reachstim-cli";
    QTest::newRow("it") << "it_IT.UTF-8"
                        << "uso: reachstim-cli";
  }
  void cliHelpFollowsTheLocale() {
    QFETCH(QString, locale);
    QFETCH(QString, usage);
    using reachstim::testing::runCli;
    const auto englishList = runCli({"help"}, 60000, localeEnvironment("C"));
    const auto list = runCli({"help"}, 60000, localeEnvironment(locale));
    QCOMPARE(list.exitCode, 0);
    QVERIFY2(list.out.startsWith(usage.toUtf8()), list.out.constData());
    QStringList same = untranslatedLines(englishList.out, list.out);
    QStringList commands;
    for (const QString& line : QString::fromUtf8(englishList.out).split('\n')) {
      if (line.startsWith("  ") && line.trimmed() != "help") {
        commands << line.trimmed().section(' ', 0, 0);
      }
    }
    commands.removeAll("help");
    QVERIFY(commands.size() >= 10);
    for (const QString& command : commands) {
      const auto english = runCli({command, "--help"}, 60000, localeEnvironment("C"));
      const auto translated = runCli({command, "--help"}, 60000, localeEnvironment(locale));
      QVERIFY2(translated.exitCode == 0, translated.err.constData());
      QVERIFY2(translated.out.startsWith((usage + " " + command).toUtf8()), translated.out.constData());
      QVERIFY2(english.out.startsWith(("usage: reachstim-cli " + command).toUtf8()), english.out.constData());
      same << untranslatedLines(english.out, translated.out);
    }
    QVERIFY2(same.isEmpty(),
             qPrintable("--help lines left English under " + locale + ":\n  " + same.join("\n  ")));
    // What other programs read stays English: the error line.
    const auto error = runCli({"fk", "--bogus"}, 60000, localeEnvironment(locale));
    QCOMPARE(error.exitCode, 2);
    QVERIFY2(error.err.startsWith("reachstim-cli fk: unknown option --bogus"), error.err.constData());
  }

  // reachstim --help in the language of --language (the options are made after the translation loads).
  void guiHelpIsTranslated() {
    const QString gui = REACHSTIM_BINARY_DIR "/reachstim";
    const auto english =
        reachstim::testing::runProgram(gui, {"--language", "en", "--help"}, 60000, localeEnvironment("C"));
    QVERIFY2(english.exitCode == 0, english.err.constData());
    QVERIFY2(english.out.contains("Run faster than real time"), english.out.constData());
    const auto german =
        reachstim::testing::runProgram(gui, {"--language", "de", "--help"}, 60000, localeEnvironment("C"));
    QVERIFY2(german.exitCode == 0, german.err.constData());
    QStringList missing;
    for (const char* text :
         {"ReachStim am virtuellen Patienten", "Schneller als Echtzeit laufen (virtuelle Uhr).",
          "Virtueller Patient S1..S5."}) {
      if (!german.out.contains(text)) {
        missing << text;
      }
    }
    QVERIFY2(missing.isEmpty(),
             qPrintable("not in reachstim --language de --help: " + missing.join(", ") + "\n" + german.out));
    // "system" follows the locale.
    const auto system = reachstim::testing::runProgram(gui, {"--language", "system", "--help"}, 60000,
                                                       localeEnvironment("it_IT.UTF-8"));
    QVERIFY2(system.out.contains("Paziente virtuale S1..S5."), system.out.constData());
  }

  // The screens write numbers in the language's locale ("0,42" in German), the files do not
  // (QString::number).
  void screensWriteNumbersInTheLanguagesLocale() {
    QCOMPARE(screenLocale("de", QLocale::c()).decimalPoint(), QString(","));
    QCOMPARE(screenLocale("de", QLocale(QLocale::German, QLocale::Switzerland)).territory(),
             QLocale::Switzerland);
    QCOMPARE(screenLocale("en", QLocale(QLocale::German, QLocale::Germany)).decimalPoint(), QString("."));
    Translators translators;
    QVERIFY(translators.install("de"));
    QCOMPARE(screenNumber(0.42, 2), QString("0,42"));
    QCOMPARE(screenNumber(1234.5, 1), QString("1234,5"));  // no group separator on the screens
    QCOMPARE(QString::number(0.42, 'f', 2), QString("0.42"));
    // A real screen: the wizard's shoulder page.
    reachstim::wizard::ShoulderPage page;
    reachstim::wizard::ShoulderModel model;
    model.identified = model.accepted = true;
    model.fit_percent = 97.5;
    model.delay = 6;
    page.setModel(model);
    QCOMPARE(page.summary(), QString("Schultermodell: Anpassung 97,5 %, Totzeit 6 Abtastwerte"));
    QVERIFY(translators.install("it"));
    QCOMPARE(screenNumber(0.42, 2), QString("0,42"));
    QVERIFY(translators.install("en"));
    QCOMPARE(page.summary(), QString("Shoulder model: fit 97.5 %, delay 6 samples"));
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

QTEST_MAIN(TstTranslations)  // a QApplication: the number check shows a wizard page
#include "tst_translations.moc"
