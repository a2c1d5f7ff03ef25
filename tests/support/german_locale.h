#pragma once
// The German C locale (de_DE.UTF-8: ',' decimal separator) that the locale tests run ReachStim under.
// Debian ships its source in the `locales` package; scripts/install-deps.sh generates it. When it is
// missing a test generates it as root (localedef) and otherwise fails: it must not pass by skipping.
// For tests only.

#include <QProcess>
#include <QString>

#include <locale.h>

#include <unistd.h>

namespace reachstim::testing {

inline constexpr const char* kGermanLocale = "de_DE.UTF-8";

inline bool germanLocaleInstalled() {
  const locale_t german = newlocale(LC_ALL_MASK, kGermanLocale, static_cast<locale_t>(nullptr));
  if (german == static_cast<locale_t>(nullptr)) {
    return false;
  }
  freelocale(german);
  return true;
}

// Empty when de_DE.UTF-8 is (now) installed; otherwise why not.
inline QString ensureGermanLocale() {
  if (germanLocaleInstalled()) {
    return {};
  }
  if (geteuid() != 0) {
    return QString(
               "the C locale %1 is not installed and only root can generate it: run "
               "scripts/install-deps.sh, or as root: localedef -i de_DE -f UTF-8 de_DE.UTF-8")
        .arg(kGermanLocale);
  }
  QProcess localedef;
  localedef.setProcessChannelMode(QProcess::MergedChannels);
  localedef.start("localedef", {"-i", "de_DE", "-f", "UTF-8", kGermanLocale});
  // localedef may exit non-zero for mere warnings: whether the locale loads now decides.
  if (!localedef.waitForFinished(120000) || !germanLocaleInstalled()) {
    return QString("localedef -i de_DE -f UTF-8 %1 failed (is the Debian package `locales` installed?): %2")
        .arg(kGermanLocale, QString::fromLocal8Bit(localedef.readAll()));
  }
  return {};
}

}  // namespace reachstim::testing
