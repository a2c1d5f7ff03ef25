#pragma once
// The device side of ScienceMode 1: what a RehaStim 1 does with the bytes a host sends (docs/SCIENCEMODE.md
// section 5.8). decodeCommand() reads one whole command back into its fields; Sm1Device cuts the byte
// stream into commands, keeps the channel list state and says which acknowledgement the device answers
// with. The emulator (`reachstim-cli emulate`) and the test fake of the backend both run it, so there is
// one SM1 parser in the tree besides the encoder. Pure C++, no Qt, no I/O.
//
// Threads: decodeCommand() is pure, any thread. An Sm1Device belongs to one thread.

#include "devices/sciencemode1/sm1_protocol.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>

namespace reachstim::sciencemode1 {

// The protocol's field ranges (SM1 doc Table 6), wider than the encoder's device ranges: the device takes
// a pulse width of 0 or 10..500 us and a current of 0..127 mA.
inline constexpr int kFieldPulseWidthMin_us = 10;
inline constexpr int kFieldCurrentMax_mA = 127;

struct DecodedCommand {
  Command command = Command::Stop;
  bool valid = false;        // checksum right and every field within the protocol's ranges
  const char* problem = "";  // why not valid ("" when valid); static text
  ChannelListInit init;      // Init
  std::array<ChannelPulse, kDeviceChannels> pulses{};  // Update: one per list channel; SinglePulse: [0]
  std::size_t pulse_count = 0;
  int channel = 0;  // SinglePulse: 1..8
};

// The length of the command whose first byte is `first` (bit 7 set), for an initialised list of
// `listChannels` channels: init 6, stop 1, single pulse 4, update 1 + 3 x listChannels (at least one).
std::size_t commandSize(std::uint8_t first, int listChannels);
// Reads a whole command (commandSize() bytes, first byte with bit 7 set) into its fields; an update is
// read as `listChannels` channel entries. Checks framing, checksum and ranges (not the device state).
DecodedCommand decodeCommand(std::span<const std::uint8_t> bytes, int listChannels);

struct DeviceCounters {
  long long commands = 0;     // whole commands received
  long long refused = 0;      // answered with a negative acknowledgement
  long long truncated = 0;    // cut short by the next start byte (refused as well)
  long long stray_bytes = 0;  // continuation bytes outside any command (answered with nothing)
  long long updates_while_stopped = 0;
};

class Sm1Device {
 public:
  // One whole (or cut-short) command: its bytes, its fields and the acknowledgement the device answers.
  struct Received {
    std::span<const std::uint8_t> bytes;
    DecodedCommand decoded;
    bool truncated = false;
    bool accepted = false;
    std::uint8_t ack = 0;
  };
  using Handler = std::function<void(const Received&)>;

  // Bytes from the host, in order; `onCommand` is called once per command, in order, with the
  // acknowledgement to send (the caller writes it, or, in a test, what its script says instead).
  void receive(std::span<const std::uint8_t> bytes, const Handler& onCommand);

  // The channel list mode runs (initialised, not stopped since).
  bool running() const { return listChannels_ > 0; }
  int listChannels() const { return listChannels_; }
  // What each device channel (index 0 = channel 1) delivers every period now: the last accepted update
  // repeats until Stop (there is no watchdog); all zero while stopped.
  const std::array<ChannelPulse, kDeviceChannels>& output() const { return output_; }
  // The period of the running list (t1, s); 0 while stopped.
  double period_s() const;
  const DeviceCounters& counters() const { return counters_; }

 private:
  void complete(bool truncated, const Handler& onCommand);
  bool apply(const DecodedCommand& decoded);

  std::array<std::uint8_t, 1 + 3 * kDeviceChannels> pending_{};
  std::size_t pendingSize_ = 0;
  int listChannels_ = 0;
  int lastListChannels_ = 1;  // an update's length while stopped: that of the last list
  ChannelListInit list_{};
  std::array<ChannelPulse, kDeviceChannels> output_{};
  DeviceCounters counters_;
};

// The charge (uC) one pulse of `pulse` delivers per phase: pulse width x current, the inverse of the
// paper 2.3 split (engine/stimulation/charge_mapping.h). A doublet or triplet delivers it two or three
// times per period.
double chargeOf(const ChannelPulse& pulse);

}  // namespace reachstim::sciencemode1
