#pragma once
// Numbers as the screens show them: in the default locale, which app/i18n/language.h sets to the one of
// the language shown ("0,42" in German, "0.42" in English), without group separators ("1234,5 µC").
// Files never use this: they keep '.' (QString::number, engine/common/c_format.h).
// GUI thread (QLocale's default).

#include <QString>

namespace reachstim {

// format: 'f' (`precision` decimals) or 'g' (`precision` significant digits), as QString::number.
QString screenNumber(double value, int precision, char format = 'f');

}  // namespace reachstim
