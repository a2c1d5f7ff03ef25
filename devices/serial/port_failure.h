#pragma once
// Whether a serial port still works, in the words the backends report: a vanished USB adapter shows as
// QSerialPort's ResourceError, sometimes only as a read error (the end of file of a closed line), and
// both mean the device is gone (docs/SCIENCEMODE.md 5.6, 6.5). A timeout is no failure.
//
// Threads: the thread that owns the port.

#include <QSerialPort>

#include <string>

namespace reachstim::serial {

// "" while the port works (a timeout is cleared), else "the port vanished: device removed (<reason>)".
std::string portFailure(QSerialPort& port);

}  // namespace reachstim::serial
