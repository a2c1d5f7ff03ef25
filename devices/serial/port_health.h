#pragma once
// Whether an open serial port still works, for the I/O threads of the serial backends. A vanished USB
// adapter shows as QSerialPort's ResourceError, the end of file of a closed line (a pseudo-terminal whose
// master went away, some adapters when unplugged) as a ReadError: both mean the device is gone
// (docs/SCIENCEMODE.md 5.6). A timeout is not an error.
//
// Threads: the thread that owns the port.

#include <QSerialPort>

#include <string>

namespace reachstim::serial {

// "" while the port works (a timeout error is cleared); else why it is gone: "the port vanished: device
// removed (<driver's text>)".
std::string portVanished(QSerialPort& port);

}  // namespace reachstim::serial
