#include "devices/serial/serial_latency.h"

#include <linux/serial.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

namespace reachstim::serial {

namespace {

std::string ttyName(const std::string& path) {
  char resolved[PATH_MAX];
  const std::string real = ::realpath(path.c_str(), resolved) ? std::string(resolved) : path;
  const auto slash = real.find_last_of('/');
  return slash == std::string::npos ? real : real.substr(slash + 1);
}

}  // namespace

bool isPseudoTerminal(int fd) {
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISCHR(st.st_mode)) {
    return false;
  }
  const unsigned m = major(st.st_rdev);
  return m >= 136 && m <= 143;  // Unix98 pty slaves (Documentation/admin-guide/devices.txt)
}

std::string requestLowLatency(const std::string& path, int fd) {
  const std::string sysfs = "/sys/bus/usb-serial/devices/" + ttyName(path) + "/latency_timer";
  if (std::ifstream probe(sysfs); probe) {
    bool written = false;
    if (std::ofstream out(sysfs); out) {
      out << "1\n";
      out.flush();
      written = static_cast<bool>(out);
    }
    int value = -1;
    std::ifstream back(sysfs);
    back >> value;
    return "latency timer " + sysfs + (written ? " set to 1 ms" : " not writable (install the udev rule)") +
           ", reads " + std::to_string(value) + " ms";
  }
  serial_struct serial{};
  if (::ioctl(fd, TIOCGSERIAL, &serial) != 0) {
    return std::string("no latency timer: not a USB serial port (TIOCGSERIAL: ") + std::strerror(errno) + ")";
  }
  serial.flags |= ASYNC_LOW_LATENCY;
  const bool set = ::ioctl(fd, TIOCSSERIAL, &serial) == 0;
  const std::string why = set ? "" : std::string(" (") + std::strerror(errno) + ")";
  serial_struct back{};
  const bool low = ::ioctl(fd, TIOCGSERIAL, &back) == 0 && (back.flags & ASYNC_LOW_LATENCY) != 0;
  return std::string("ASYNC_LOW_LATENCY ") + (set ? "requested" : "refused") + why + ", reads " +
         (low ? "on" : "off");
}

}  // namespace reachstim::serial
