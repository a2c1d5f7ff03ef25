#include "devices/serial/port_failure.h"

namespace reachstim::serial {

std::string portFailure(QSerialPort& port) {
  const QSerialPort::SerialPortError e = port.error();
  if (e == QSerialPort::NoError || e == QSerialPort::TimeoutError) {
    port.clearError();
    return "";
  }
  const char* kind = e == QSerialPort::ResourceError ? "device removed"
                     : e == QSerialPort::ReadError   ? "read failed or end of file"
                     : e == QSerialPort::WriteError  ? "write failed"
                                                     : "port error";
  return std::string("the port vanished: ") + kind + " (" + port.errorString().toStdString() + ")";
}

}  // namespace reachstim::serial
