#pragma once
// Which translation ReachStim's two programs load. English is the source language (no .qm); German and
// Italian are compiled from translations/reachstim_{de,it}.ts into the resources at :/i18n/.
// The clinician's application (reachstim) takes the `ui/language` setting or `--language`: "en", "de",
// "it", or "system" for the first of the system's user-interface languages that has a translation
// (English when none has). reachstim-cli has no option for it: like other command-line tools it follows
// the locale (LANGUAGE, LC_ALL, LC_MESSAGES, LANG, as QLocale::system() reads them), and translates only
// its --help texts; its JSON keys, CSV headers and error lines are contracts and stay English.
//
// Threading: the free functions are pure (any thread); Translators is GUI (main) thread only.

#include <QLocale>
#include <QString>
#include <QStringList>
#include <QTranslator>

namespace reachstim::i18n {

// Any thread. The choices the setting and --language accept: "system", "en", "de", "it".
QStringList languageChoices();

// Any thread. The language to show ("en", "de" or "it") for `choice`. For "system", the first entry of
// `uiLanguages` (as QLocale::uiLanguages() lists them: "de-DE", "en-US", "it" ...) whose language is
// English or translated wins, so a German-first system gets German and an English-first one English
// even when German comes second. Unknown choices and systems with no match give "en".
QString resolveLanguage(const QString& choice, const QStringList& uiLanguages);

// Any thread. The embedded .qm of the application's texts for `language`; empty for English.
QString translationResource(const QString& language);

// Any thread. The file name (without folder) of Qt's own translation for `language`, e.g. "qtbase_de";
// it lives in QLibraryInfo::path(QLibraryInfo::TranslationsPath) (Debian: package qt6-translations-l10n).
QString qtTranslationName(const QString& language);

// Any thread. The locale the screens write numbers in for `language` ("0,42" in German): the system's
// when it speaks that language (de_CH keeps its own conventions), else the language's own ("de" -> de_DE).
QLocale screenLocale(const QString& language, const QLocale& system);

// GUI thread. Owns the translators of one language and keeps them installed on the application for its
// lifetime (create it after QCoreApplication, destroy it before).
class Translators {
 public:
  Translators() = default;
  ~Translators();
  Translators(const Translators&) = delete;
  Translators& operator=(const Translators&) = delete;

  // Qt's own texts too (dialog buttons, QCommandLineParser's --help), or only ReachStim's (the CLI, whose
  // error lines, some of them Qt's, stay English).
  enum class QtTexts { Translated, English };

  // Installs the translations of `language` ("en", "de", "it"), replacing earlier ones. English installs
  // none. Returns false (and installs nothing, so all texts stay English) when the application's
  // translation of a non-English language failed to load. Qt's own translation is optional.
  // The screens' number format follows (QLocale::setDefault, see screenLocale()).
  bool install(const QString& language, QtTexts qt = QtTexts::Translated);
  // Removes every installed translator (the source texts show again).
  void remove();

  QString language() const { return language_; }   // "en" until a translation is installed
  bool hasApplication() const { return hasApp_; }  // reachstim_<lang>.qm installed
  bool hasQt() const { return hasQt_; }            // qtbase_<lang>.qm installed (dialog buttons ...)

 private:
  QTranslator app_;
  QTranslator qt_;
  QString language_ = "en";
  bool hasApp_ = false;
  bool hasQt_ = false;
};

}  // namespace reachstim::i18n
