// reachstim: the clinician's application, on the virtual patient.
//   reachstim [--fast [--factor N]] [--subject S1..S5] [--seed N]
// Options given here override the stored preferences for this run only.
#include "app/gui/main_window.h"
#include "app/settings/app_settings.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName("ReachStim");
  QApplication::setApplicationName("ReachStim");
  reachstim::settings::AppSettings settings;

  QCommandLineParser parser;
  parser.setApplicationDescription(QApplication::translate("main", "ReachStim on the virtual patient"));
  parser.addHelpOption();
  const QCommandLineOption fast(
      "fast", QApplication::translate("main", "Run faster than real time (virtual clock)."));
  const QCommandLineOption factor("factor", QApplication::translate("main", "Speed of the fast mode."), "N");
  const QCommandLineOption subject("subject", QApplication::translate("main", "Virtual patient S1..S5."),
                                   "name");
  const QCommandLineOption seed("seed", QApplication::translate("main", "Virtual patient seed."), "N");
  parser.addOptions({fast, factor, subject, seed});
  parser.process(app);

  QTranslator translator;  // English is the source language; others when their .qm files are installed
  if (settings.language() != "en" &&
      translator.load(QLocale(settings.language()), "reachstim", "_", QApplication::applicationDirPath())) {
    QApplication::installTranslator(&translator);
  }

  reachstim::gui::SessionOptions options;
  options.subject = parser.isSet(subject) ? parser.value(subject) : settings.subject();
  options.seed =
      parser.isSet(seed) ? parser.value(seed).toULongLong() : static_cast<std::uint64_t>(settings.seed());
  options.mode = parser.isSet(fast) ? reachstim::settings::RunMode::Fast : settings.runMode();
  options.fast_factor = parser.isSet(factor) ? parser.value(factor).toDouble() : settings.fastSpeedFactor();

  reachstim::MainWindow window(settings, options);
  window.show();
  return QApplication::exec();
}
