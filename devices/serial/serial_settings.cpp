#include "devices/serial/serial_settings.h"

#include "devices/serial/serial_latency.h"

#include <QLoggingCategory>

#include <termios.h>

namespace reachstim::serial {

namespace {

std::string parityName(QSerialPort::Parity parity) {
  switch (parity) {
    case QSerialPort::NoParity:
      return "no parity";
    case QSerialPort::EvenParity:
      return "even parity";
    case QSerialPort::OddParity:
      return "odd parity";
    default:
      return "the parity";
  }
}

}  // namespace

std::string openConfigured(QSerialPort& port, const std::string& path, const SerialSettings& settings,
                           const QLoggingCategory& log) {
  port.setPortName(QString::fromStdString(path));
  if (!port.open(QIODevice::ReadWrite)) {
    return "cannot open " + path + ": " + port.errorString().toStdString();
  }
  const bool pty = isPseudoTerminal(static_cast<int>(port.handle()));
  // Returns "" when the setting took, or on a pseudo-terminal for what it cannot have (`lenient`).
  const auto check = [&](bool ok, const std::string& what, bool lenient) -> std::string {
    if (ok) {
      return "";
    }
    const std::string reason = port.errorString().toStdString();
    port.clearError();
    if (pty && lenient) {
      qCWarning(log, "%s: pseudo-terminal refused %s (%s)", path.c_str(), what.c_str(), reason.c_str());
      return "";
    }
    return "cannot set " + what + ": " + reason;
  };
  const bool twoStop = settings.stop_bits == QSerialPort::TwoStop;
  const bool rtsCts = settings.flow == QSerialPort::HardwareControl;
  for (const std::string& failed :
       {check(port.setBaudRate(settings.baud), std::to_string(settings.baud) + " baud", false),
        check(port.setDataBits(settings.data_bits), std::to_string(int(settings.data_bits)) + " data bits",
              false),
        check(port.setParity(settings.parity), parityName(settings.parity), true),
        check(port.setStopBits(settings.stop_bits), twoStop ? "2 stop bits" : "1 stop bit", true),
        check(port.setFlowControl(settings.flow), rtsCts ? "RTS/CTS flow control" : "no flow control",
              true)}) {
    if (!failed.empty()) {
      port.close();
      return path + ": " + failed;
    }
  }
  termios tio{};
  if (::tcgetattr(static_cast<int>(port.handle()), &tio) == 0) {
    qCInfo(log, "%s: %d baud, parity %s, %s, RTS/CTS %s%s", path.c_str(), settings.baud,
           (tio.c_cflag & PARENB) ? ((tio.c_cflag & PARODD) ? "odd" : "even") : "none",
           (tio.c_cflag & CSTOPB) ? "2 stop bits" : "1 stop bit", (tio.c_cflag & CRTSCTS) ? "on" : "off",
           pty ? " (pseudo-terminal)" : "");
  }
  return "";
}

}  // namespace reachstim::serial
