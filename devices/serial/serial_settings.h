#pragma once
// Opening a device's serial line with the settings its protocol document fixes, checking every one:
// a setting the driver refuses is an error naming it, because a stimulator spoken to at the wrong
// parity or without flow control answers garbage or nothing (docs/SCIENCEMODE.md 5.1).
//
// A pseudo-terminal (the tests' fake devices, the emulator) keeps 8N1 and has no modem lines, so on one
// a refused parity, stop-bit or flow-control setting is logged, not an error; the log line reads back
// what the terminal really has. Tests on pseudo-terminals therefore cannot cover parity or RTS/CTS.
//
// Threads: the thread that owns the port (QSerialPort is not thread-safe); blocking.

#include <QSerialPort>

#include <string>

class QLoggingCategory;

namespace reachstim::serial {

struct SerialSettings {
  qint32 baud = 115200;
  QSerialPort::DataBits data_bits = QSerialPort::Data8;
  QSerialPort::Parity parity = QSerialPort::NoParity;
  QSerialPort::StopBits stop_bits = QSerialPort::OneStop;
  QSerialPort::FlowControl flow = QSerialPort::NoFlowControl;
};

// Opens `path` (a device path) on `port` read-write and applies `settings`. Returns "" or what failed,
// naming the path: "/dev/ttyUSB0: cannot set 2 stop bits: <driver's reason>". Logs the settings read back
// into `log`.
std::string openConfigured(QSerialPort& port, const std::string& path, const SerialSettings& settings,
                           const QLoggingCategory& log);

}  // namespace reachstim::serial
