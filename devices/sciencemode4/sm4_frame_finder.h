#pragma once
// Finds ScienceMode 4 frames in a byte stream fed a piece at a time, as they come off the serial line
// (docs/SCIENCEMODE.md 7.2). Survives garbage between frames, a frame cut short (a new start byte before
// the stop byte restarts the search there), bit flips (the length and CRC check drop the frame) and
// frames longer than the 1200-byte maximum.
//
// The header (bytes 1..8) carries length and CRC as 0x81 followed by value ^ 0x55, which can be 0xF0 or
// 0x0F; so start and stop bytes are only looked for where they can be: a start byte anywhere outside the
// header's value bytes, the stop byte from index 9 on (data bytes are stuffed there).
//
// A frame that fails is not simply dropped: its bytes after its start byte are searched again, so a
// frame whose start byte was taken for a header value of a cut one is still found.
//
// Threads: one owner; not thread-safe. Allocates (the I/O thread's, never the tick's).

#include "devices/sciencemode4/sm4_protocol.h"

#include <cstdint>
#include <deque>
#include <optional>
#include <span>
#include <string>

namespace reachstim::sciencemode4 {

class FrameFinder {
 public:
  FrameFinder() { buffer_.reserve(kMaxFrameSize); }
  // Feeds bytes as they arrived; the frames they complete wait for take(), oldest first.
  void feed(std::span<const std::uint8_t> bytes);
  std::optional<Frame> take();

  std::uint64_t skipped() const { return skipped_; }    // bytes outside any frame
  std::uint64_t rejected() const { return rejected_; }  // started frames dropped (cut, length, CRC, size)
  const std::string& lastProblem() const { return lastProblem_; }

 private:
  void step(std::uint8_t byte);
  void reject(std::string why);

  Bytes input_;  // bytes still to look at (fed, or given back by a rejected frame)
  std::size_t inputAt_ = 0;
  std::deque<Frame> found_;
  Bytes buffer_;  // the frame being received, from its start byte; empty between frames
  std::uint64_t skipped_ = 0;
  std::uint64_t rejected_ = 0;
  std::string lastProblem_;
};

}  // namespace reachstim::sciencemode4
