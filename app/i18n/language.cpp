#include "app/i18n/language.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QRegularExpression>

namespace reachstim::i18n {

namespace {
const QStringList kTranslated = {"de", "it"};
}  // namespace

QStringList languageChoices() {
  return {"system", "en", "de", "it"};
}

QString resolveLanguage(const QString& choice, const QStringList& uiLanguages) {
  if (choice == "en" || kTranslated.contains(choice)) {
    return choice;
  }
  if (choice != "system") {
    return "en";
  }
  for (const QString& tag : uiLanguages) {
    // "de-DE", "de_CH", "it": the language is the part before the first separator.
    const QString language = tag.section(QRegularExpression("[-_]"), 0, 0).toLower();
    if (language == "en" || kTranslated.contains(language)) {
      return language;
    }
  }
  return "en";
}

QString translationResource(const QString& language) {
  return kTranslated.contains(language) ? QString(":/i18n/reachstim_%1.qm").arg(language) : QString();
}

QString qtTranslationName(const QString& language) {
  return "qtbase_" + language;
}

QLocale screenLocale(const QString& language, const QLocale& system) {
  const QLocale own(language);
  return system.language() == own.language() ? system : own;
}

Translators::~Translators() {
  remove();
}

bool Translators::install(const QString& language, QtTexts qt) {
  remove();
  const QString resource = translationResource(language);
  if (resource.isEmpty()) {
    if (language == "en") {
      QLocale::setDefault(screenLocale(language, QLocale::system()));
    }
    return language == "en";
  }
  hasApp_ = app_.load(resource) && QCoreApplication::installTranslator(&app_);
  if (!hasApp_) {
    return false;  // English throughout rather than Qt's dialogs in one language and ours in another
  }
  language_ = language;
  QLocale::setDefault(screenLocale(language, QLocale::system()));
  hasQt_ = qt == QtTexts::Translated &&
           qt_.load(qtTranslationName(language), QLibraryInfo::path(QLibraryInfo::TranslationsPath)) &&
           QCoreApplication::installTranslator(&qt_);
  return true;
}

void Translators::remove() {
  if (hasApp_) {
    QCoreApplication::removeTranslator(&app_);
  }
  if (hasQt_) {
    QCoreApplication::removeTranslator(&qt_);
  }
  hasApp_ = hasQt_ = false;
  language_ = "en";
  QLocale::setDefault(QLocale::system());
}

}  // namespace reachstim::i18n
