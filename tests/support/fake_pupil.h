#pragma once
// A stand-in for Pupil Capture's network API on loopback (docs/REALTIME_GAZE_TRACKING.md 2.3): Pupil Remote
// (REP: `SUB_PORT`, `t`) on a thread of its own, and the IPC backbone's PUB socket, published to from the
// test's thread. Its clock runs `offset_s` ahead of the local one, so a client that skipped the clock
// synchronisation shows it. For tests only.

#include "devices/eye_tracker/pupil_client.h"
#include "devices/eye_tracker/pupil_surface.h"

#include <msgpack.hpp>
#include <zmq.hpp>

#include <atomic>
#include <string>
#include <thread>
#include <vector>

namespace reachstim::testing {

class FakePupil {
 public:
  explicit FakePupil(double offset_s = 1000.0) : offset_s_(offset_s) {
    for (zmq::socket_t* s : {&remote_, &pub_}) {
      s->set(zmq::sockopt::linger, 0);
      s->bind("tcp://127.0.0.1:*");
    }
    remote_port_ = portOf(remote_);
    pub_port_ = portOf(pub_);
    thread_ = std::thread([this] { serve(); });
  }
  ~FakePupil() {
    stopping_ = true;
    thread_.join();
  }

  std::uint16_t remotePort() const { return remote_port_; }
  double pupilTime() const { return pupil::localSeconds() + offset_s_; }
  // Requests Pupil Remote answered.
  int requests() const { return requests_.load(); }

  // Test thread. One multipart message: topic, payload.
  void publish(const std::string& topic, const std::string& payload) {
    pub_.send(zmq::buffer(topic), zmq::send_flags::sndmore);
    pub_.send(zmq::buffer(payload), zmq::send_flags::none);
  }
  // Test thread. The Surface Tracker's message for `gaze` (msgpack map as Pupil Capture sends it).
  static std::string surfacePayload(const std::string& surface, const std::vector<pupil::SurfaceGaze>& gaze) {
    msgpack::sbuffer buffer;
    msgpack::packer<msgpack::sbuffer> pk(buffer);
    pk.pack_map(4);
    pk.pack("topic");
    pk.pack("surfaces." + surface);
    pk.pack("name");
    pk.pack(surface);
    pk.pack("gaze_on_surfaces");
    pk.pack_array(static_cast<std::uint32_t>(gaze.size()));
    for (const auto& g : gaze) {
      pk.pack_map(5);
      pk.pack("topic");
      pk.pack("gaze.3d.01._on_surface");
      pk.pack("norm_pos");
      pk.pack_array(2);
      pk.pack(g.x);
      pk.pack(g.y);
      pk.pack("confidence");
      pk.pack(g.confidence);
      pk.pack("on_surf");
      pk.pack(g.on_surf);
      pk.pack("timestamp");
      pk.pack(g.timestamp_s);
    }
    pk.pack("fixations_on_surfaces");
    pk.pack_array(0);
    return std::string(buffer.data(), buffer.size());
  }

 private:
  static std::uint16_t portOf(zmq::socket_t& s) {
    const std::string endpoint = s.get(zmq::sockopt::last_endpoint);
    return static_cast<std::uint16_t>(std::stoi(endpoint.substr(endpoint.rfind(':') + 1)));
  }
  void serve() {
    while (!stopping_) {
      zmq::pollitem_t item{static_cast<void*>(remote_), 0, ZMQ_POLLIN, 0};
      zmq::poll(&item, 1, std::chrono::milliseconds(20));
      zmq::message_t request;
      if (!(item.revents & ZMQ_POLLIN) || !remote_.recv(request, zmq::recv_flags::dontwait)) {
        continue;
      }
      const std::string text = request.to_string();
      const std::string reply = text == "SUB_PORT" ? std::to_string(pub_port_)
                                : text == "t"      ? std::to_string(pupilTime())
                                                   : std::string("Unknown command.");
      remote_.send(zmq::buffer(reply), zmq::send_flags::none);
      ++requests_;
    }
  }

  const double offset_s_;
  zmq::context_t context_{1};
  zmq::socket_t remote_{context_, zmq::socket_type::rep};
  zmq::socket_t pub_{context_, zmq::socket_type::pub};
  std::uint16_t remote_port_ = 0, pub_port_ = 0;
  std::atomic<bool> stopping_{false};
  std::atomic<int> requests_{0};
  std::thread thread_;
};

}  // namespace reachstim::testing
