#include "widgets/indicators/screen_number.h"

#include <QLocale>

namespace reachstim {

QString screenNumber(double value, int precision, char format) {
  QLocale locale;
  locale.setNumberOptions(locale.numberOptions() | QLocale::OmitGroupSeparator);
  return locale.toString(value, format, precision);
}

}  // namespace reachstim
