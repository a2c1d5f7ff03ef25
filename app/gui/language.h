#pragma once
// Which translation the clinician's application loads. English is the source language (no .qm); German
// and Italian are compiled from translations/reachstim_{de,it}.ts into the resources at :/i18n/. The
// choice comes from the `ui/language` setting or `--language`: "en", "de", "it", or "system" for the
// first of the system's user-interface languages that has a translation (English when none has).
//
// Threading: the free functions are pure (any thread); Translators is GUI-thread only.

#include <QString>
#include <QStringList>
#include <QTranslator>

namespace reachstim::gui {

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

// GUI thread. Owns the translators of one language and keeps them installed on the application for its
// lifetime (create it after QCoreApplication, destroy it before).
class Translators {
 public:
  Translators() = default;
  ~Translators();
  Translators(const Translators&) = delete;
  Translators& operator=(const Translators&) = delete;

  // Installs the translations of `language` ("en", "de", "it"), replacing earlier ones. English installs
  // none. Returns false (and installs nothing, so all texts stay English) when the application's
  // translation of a non-English language failed to load. Qt's own translation is optional.
  bool install(const QString& language);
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

}  // namespace reachstim::gui
