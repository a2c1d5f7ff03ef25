#pragma once
// printf-style formatting that always writes numbers with '.', whatever the process's C locale. Every text
// ReachStim writes to a file (events.csv's detail, error texts in JSON) is formatted here: QApplication and
// QCoreApplication call setlocale(LC_ALL, "") on Unix, after which plain snprintf writes "0,424" under a
// German locale. The C locale is switched for the calling thread only (POSIX uselocale), so other threads
// and the Qt side (QLocale, which reads the environment itself) are untouched.
//
// Any thread; real-time safe: no allocation (glibc's newlocale(..., "C", ...) returns its static "C"
// locale object) and no lock.

#include <locale.h>

#include <cstdarg>
#include <cstdio>
#include <string>

namespace reachstim {

inline locale_t cNumericLocale() noexcept {
  static const locale_t c = newlocale(LC_ALL_MASK, "C", static_cast<locale_t>(nullptr));
  return c;
}

// vsnprintf in the "C" locale.
inline int vformatC(char* buffer, std::size_t size, const char* format, va_list args) noexcept {
  // uselocale(0) only queries, so a failed newlocale leaves the thread's locale as it was.
  const locale_t previous = uselocale(cNumericLocale());
  const int n = std::vsnprintf(buffer, size, format, args);
  uselocale(previous);
  return n;
}

// snprintf in the "C" locale.
inline int formatC(char* buffer, std::size_t size, const char* format, ...) noexcept
    __attribute__((format(printf, 3, 4)));
inline int formatC(char* buffer, std::size_t size, const char* format, ...) noexcept {
  va_list args;
  va_start(args, format);
  const int n = vformatC(buffer, size, format, args);
  va_end(args);
  return n;
}

// Not real-time safe (allocates): the whole text, however long.
inline std::string formatC(const char* format, ...) __attribute__((format(printf, 1, 2)));
inline std::string formatC(const char* format, ...) {
  va_list args;
  va_start(args, format);
  va_list again;
  va_copy(again, args);
  const int n = vformatC(nullptr, 0, format, args);
  va_end(args);
  std::string text(n > 0 ? static_cast<std::size_t>(n) : 0, '\0');
  if (n > 0) {
    vformatC(text.data(), text.size() + 1, format, again);
  }
  va_end(again);
  return text;
}

}  // namespace reachstim
