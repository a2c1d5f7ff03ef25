#pragma once
// Asks the serial driver for the shortest receive latency. An FTDI adapter (the RehaStim's USB link)
// holds received bytes for its latency timer, 16 ms by default, which would eat most of a 40 ms tick;
// 1 ms is its minimum (docs/SCIENCEMODE.md 5.6). Tries, in order: the usb-serial sysfs attribute
// /sys/bus/usb-serial/devices/<tty>/latency_timer, then ASYNC_LOW_LATENCY through TIOCSSERIAL on the
// open descriptor. On a pseudo-terminal neither exists and nothing is changed.
//
// Threads: any thread that is not the tick; blocking file I/O.

#include <string>

namespace reachstim::serial {

// `path` the device path as opened (symlinks such as /dev/serial/by-id/... are resolved), `fd` its
// descriptor. Returns one line for the log saying what was tried and the value read back.
std::string requestLowLatency(const std::string& path, int fd);

// Whether `fd` is the slave side of a pseudo-terminal (the tests' fake device): no modem lines there.
bool isPseudoTerminal(int fd);

}  // namespace reachstim::serial
