// reachstim: the clinician's application, on the virtual patient (--backend sim, the default), or on
// real devices in its place.
//   reachstim [--backend sim] [--stimulator rehastim1:PORT|rehastim2:PORT|rehamove3:PORT] [--exoskeleton
//   exoboard:PORT[@BAUD]] [--tracker kinect1[:DIR]|replay:DIR] [--gaze mouse|pupil:tcp://HOST:PORT[/SURFACE]]
//   [--link udp:HOST:PORT [--link-key FILE]]
//             [--fast [--factor N]] [--subject S1..S5] [--seed N] [--language system|en|de|it] [--db FILE]
// Options given here override the stored preferences for this run only. A device spec that is wrong or
// a device that cannot be opened ends the program before any window opens (exit code 2, the reason on
// stderr and, on a display, in a message box): starting anyway on other devices than the therapist
// chose would be worse than not starting (app/gui/README.md "Real devices").
#include "app/backends/backend_factory.h"
#include "app/backends/gaze_spec.h"
#include "app/gui/main_window.h"
#include "app/i18n/language.h"
#include "app/link/link_listener.h"
#include "app/settings/app_settings.h"
#include "app/storage/database_file.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QLocale>
#include <QMessageBox>

#include <cstdio>

namespace {

// The command line's options, their descriptions in the language installed when they are made.
struct Options {
  QCommandLineOption fast{"fast",
                          QApplication::translate("main", "Run faster than real time (virtual clock).")};
  QCommandLineOption factor{"factor", QApplication::translate("main", "Speed of the fast mode."), "N"};
  QCommandLineOption subject{"subject", QApplication::translate("main", "Virtual patient S1..S5."), "name"};
  QCommandLineOption seed{"seed", QApplication::translate("main", "Virtual patient seed."), "N"};
  QCommandLineOption db{
      "db", QApplication::translate("main", "Record into this SQLite file (default: the stored preference)."),
      "file"};
  QCommandLineOption language{
      "language",
      QApplication::translate("main", "User-interface language: system (the system locale), en, de or it."),
      "language"};
  QCommandLineOption backend{
      "backend", QApplication::translate("main", "The devices: sim (the virtual patient, the default)."),
      "spec"};
  QCommandLineOption stimulator{"stimulator",
                                QApplication::translate("main",
                                                        "A real stimulator in place of the backend's own: "
                                                        "rehastim1:PORT, rehastim2:PORT or rehamove3:PORT."),
                                "spec"};
  QCommandLineOption exoskeleton{
      "exoskeleton",
      QApplication::translate("main",
                              "A real exoskeleton in place of the backend's own: exoboard:PORT[@BAUD]."),
      "spec"};
  QCommandLineOption gaze{
      "gaze",
      QApplication::translate("main",
                              "The gaze source: mouse (the default) or pupil:tcp://HOST:PORT[/SURFACE]."),
      "spec"};
  QCommandLineOption link{
      "link",
      QApplication::translate("main", "Listen for the MUNDUS central controller's datagrams: udp:HOST:PORT."),
      "spec"};
  QCommandLineOption linkKey{
      "link-key", QApplication::translate("main", "The link's HMAC-SHA256 key file (needed off loopback)."),
      "file"};
  QCommandLineOption tracker{
      "tracker",
      QApplication::translate(
          "main", "A camera in place of the backend's hand tracker: kinect1[:DIR] or replay:DIR."),
      "spec"};

  void addTo(QCommandLineParser& parser) const {
    parser.setApplicationDescription(QApplication::translate("main", "ReachStim on the virtual patient"));
    parser.addHelpOption();
    parser.addOptions({backend, stimulator, exoskeleton, tracker, gaze, link, linkKey, fast, factor, subject, seed,
                       db, language});
  }
};

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName("ReachStim");
  QApplication::setApplicationName("ReachStim");
  reachstim::settings::AppSettings settings;

  // The language comes first, so that --help and every text after it are translated: a first parse
  // (errors are reported by the second) finds --language, then the options are made again in it.
  QString choice = settings.language();
  {
    QCommandLineParser first;
    const Options untranslated;
    untranslated.addTo(first);
    first.parse(QApplication::arguments());
    if (first.isSet(untranslated.language)) {
      choice = first.value(untranslated.language);
    }
  }
  // English is the source language; German and Italian are embedded (app/i18n/language.h).
  if (!reachstim::i18n::languageChoices().contains(choice)) {
    std::fprintf(stderr, "%s\n",
                 qPrintable(QApplication::translate("main", "Unknown language '%1': use %2.")
                                .arg(choice, reachstim::i18n::languageChoices().join(", "))));
    return 2;
  }
  reachstim::i18n::Translators translators;
  translators.install(reachstim::i18n::resolveLanguage(choice, QLocale::system().uiLanguages()));

  QCommandLineParser parser;
  const Options o;
  o.addTo(parser);
  parser.process(app);
  const auto& [fast, factor, subject, seed, db, language, backend, stimulator, exoskeleton, gaze, link, linkKey,
               tracker] = o;

  reachstim::gui::BedsideOptions options;
  options.subject = parser.isSet(subject) ? parser.value(subject) : settings.subject();
  options.seed =
      parser.isSet(seed) ? parser.value(seed).toULongLong() : static_cast<std::uint64_t>(settings.seed());
  options.mode = parser.isSet(fast) ? reachstim::settings::RunMode::Fast : settings.runMode();
  options.fast_factor = parser.isSet(factor) ? parser.value(factor).toDouble() : settings.fastSpeedFactor();
  // The recording database: --db, else the preference, else reachstim.sqlite in the user's data folder.
  options.database = parser.isSet(db) ? parser.value(db) : settings.databasePath();
  if (options.database.isEmpty()) {
    options.database = reachstim::storage::defaultDatabasePath();
  }

  reachstim::backends::BackendOptions devices;
  devices.backend = (parser.isSet(backend) ? parser.value(backend) : settings.backend()).toStdString();
  devices.stimulator =
      (parser.isSet(stimulator) ? parser.value(stimulator) : settings.stimulator()).toStdString();
  devices.exoskeleton =
      (parser.isSet(exoskeleton) ? parser.value(exoskeleton) : settings.exoskeleton()).toStdString();
  devices.tracker = (parser.isSet(tracker) ? parser.value(tracker) : settings.tracker()).toStdString();
  devices.subject = options.subject.toStdString();
  devices.seed = options.seed;
  auto backends = reachstim::backends::makeBackends(devices);
  // The eye tracker and the module link: a wrong spec, or one that cannot be opened, ends the program as
  // a device does (the therapist chose them).
  std::string error = backends ? std::string() : backends.error();
  std::unique_ptr<reachstim::GazeSource> gazeSource;
  if (error.empty()) {
    auto made = reachstim::backends::makeGazeSource(
        (parser.isSet(gaze) ? parser.value(gaze) : settings.gaze()).toStdString());
    if (made) {
      gazeSource = std::move(made.value());
    } else {
      error = made.error();
    }
  }
  std::unique_ptr<reachstim::link::LinkListener> listener;
  if (error.empty() && parser.isSet(linkKey) && !parser.isSet(link)) {
    error = "--link-key needs --link udp:HOST:PORT";
  } else if (error.empty() && parser.isSet(link)) {
    auto spec = reachstim::link::linkSpecFromOptions(parser.value(link), parser.value(linkKey));
    auto opened = spec ? reachstim::link::LinkListener::open(*spec)
                       : reachstim::Result<std::unique_ptr<reachstim::link::LinkListener>>(
                             reachstim::Error{spec.error()});
    if (opened) {
      listener = std::move(opened.value());
    } else {
      error = opened.error();
    }
  }
  if (!error.empty()) {
    const QString message = QApplication::translate("main", "The devices could not be opened: %1")
                                .arg(QString::fromStdString(error));
    std::fprintf(stderr, "%s\n", qPrintable(message));
    // Started from a desktop launcher nobody reads stderr; headless (tests, CI) nobody could click.
    const QString platform = QGuiApplication::platformName();
    if (platform != "offscreen" && platform != "minimal") {
      QMessageBox::critical(nullptr, QApplication::applicationName(), message);
    }
    return 2;
  }

  // The gaze source and the link outlive the window (declared before it).
  reachstim::gui::MainWindow window(settings, options, std::move(backends.value()));
  window.setGazeSource(gazeSource.get());
  window.setLink(listener.get());
  window.show();
  return QApplication::exec();
}
