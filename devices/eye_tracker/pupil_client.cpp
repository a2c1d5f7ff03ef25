#include "devices/eye_tracker/pupil_client.h"

#include "devices/eye_tracker/pupil_surface.h"

#include <zmq.hpp>

#include <chrono>
#include <cmath>
#include <optional>
#include <vector>

namespace reachstim::pupil {

namespace {

constexpr int kPollMs = 20;  // how soon the thread notices the destructor

std::string endpoint(const std::string& host, unsigned port) {
  return "tcp://" + host + ":" + std::to_string(port);
}

// One Pupil Remote request; nothing when it did not answer in time. A relaxed, correlating REQ socket
// may send again after a request that got no answer.
std::optional<std::string> request(zmq::socket_t& remote, const std::string& text) {
  remote.send(zmq::buffer(text), zmq::send_flags::none);
  zmq::message_t reply;
  if (!remote.recv(reply, zmq::recv_flags::none)) {
    return std::nullopt;
  }
  return reply.to_string();
}

// Pupil time minus local time at the request's midpoint.
std::optional<double> askClockOffset(zmq::socket_t& remote) {
  const double before = localSeconds();
  const auto reply = request(remote, "t");
  const double after = localSeconds();
  if (!reply) {
    return std::nullopt;
  }
  char* end = nullptr;
  const double pupil = std::strtod(reply->c_str(), &end);
  if (end == reply->c_str() || *end != '\0' || !std::isfinite(pupil)) {
    return std::nullopt;
  }
  return pupil - 0.5 * (before + after);
}

}  // namespace

double localSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct PupilClient::Sockets {
  zmq::context_t context{1};
  zmq::socket_t remote{context, zmq::socket_type::req};
  zmq::socket_t sub{context, zmq::socket_type::sub};
  std::string topic;
};

Result<std::unique_ptr<PupilClient>> PupilClient::create(const PupilOptions& options) {
  const std::string where = "pupil:" + endpoint(options.host, options.remote_port) + "/" + options.surface;
  try {
    auto sockets = std::make_unique<Sockets>();
    sockets->remote.set(zmq::sockopt::linger, 0);
    sockets->remote.set(zmq::sockopt::rcvtimeo, options.request_timeout_ms);
    sockets->remote.set(zmq::sockopt::req_relaxed, 1);
    sockets->remote.set(zmq::sockopt::req_correlate, 1);
    sockets->remote.connect(endpoint(options.host, options.remote_port));
    const auto port = request(sockets->remote, "SUB_PORT");
    if (!port) {
      return Error{where + ": Pupil Remote did not answer SUB_PORT within " +
                   std::to_string(options.request_timeout_ms) +
                   " ms (is Pupil Capture running with Pupil Remote?)"};
    }
    char* end = nullptr;
    const long subPort = std::strtol(port->c_str(), &end, 10);
    if (end == port->c_str() || *end != '\0' || subPort <= 0 || subPort > 65535) {
      return Error{where + ": Pupil Remote answered SUB_PORT with '" + port->substr(0, 32) + "'"};
    }
    const auto offset = askClockOffset(sockets->remote);
    if (!offset) {
      return Error{where + ": Pupil Remote did not tell its time ('t')"};
    }
    sockets->topic = "surfaces." + options.surface;
    sockets->sub.set(zmq::sockopt::linger, 0);
    sockets->sub.set(zmq::sockopt::subscribe, sockets->topic);
    sockets->sub.connect(endpoint(options.host, static_cast<unsigned>(subPort)));
    return std::unique_ptr<PupilClient>(new PupilClient(options, std::move(sockets), *offset));
  } catch (const zmq::error_t& e) {
    return Error{where + ": " + e.what()};
  }
}

PupilClient::PupilClient(const PupilOptions& options, std::unique_ptr<Sockets> sockets, double offset_s)
    : options_(options), sockets_(std::move(sockets)), offset_s_(offset_s) {
  thread_ = std::thread([this] { run(); });
}

PupilClient::~PupilClient() {
  stopping_.store(true, std::memory_order_release);
  thread_.join();
}

std::string PupilClient::describe() const {
  return "Pupil Core " + endpoint(options_.host, options_.remote_port) + " surface " + options_.surface;
}

void PupilClient::run() {
  std::vector<GazePoint> points;
  double lastMessage = localSeconds();
  double lastSync = lastMessage;
  zmq::socket_t& sub = sockets_->sub;
  try {
    while (!stopping_.load(std::memory_order_acquire)) {
      zmq::pollitem_t item{static_cast<void*>(sub), 0, ZMQ_POLLIN, 0};
      zmq::poll(&item, 1, std::chrono::milliseconds(kPollMs));
      const double now = localSeconds();
      if (now - lastSync >= kResyncPeriod_s) {
        lastSync = now;
        if (const auto offset = askClockOffset(sockets_->remote)) {
          offset_s_.store(*offset, std::memory_order_release);
        }
      }
      if ((item.revents & ZMQ_POLLIN) == 0) {
        if (now - lastMessage > options_.lost_after_s && state() != GazeSourceState::Connecting) {
          state_.store(GazeSourceState::Lost, std::memory_order_release);
        }
        continue;
      }
      std::vector<zmq::message_t> frames;
      do {
        frames.emplace_back();
        if (!sub.recv(frames.back(), zmq::recv_flags::dontwait)) {
          frames.pop_back();
          break;
        }
      } while (sub.get(zmq::sockopt::rcvmore));
      if (frames.empty() || frames[0].to_string_view() != sockets_->topic) {
        continue;  // a longer topic with our prefix: not our surface
      }
      lastMessage = now;
      messages_.fetch_add(1, std::memory_order_acq_rel);
      state_.store(GazeSourceState::Tracking, std::memory_order_release);
      auto gaze = frames.size() >= 2 ? decodeSurfaceGaze(frames[1].data(), frames[1].size())
                                     : Result<std::vector<SurfaceGaze>>(Error{"no payload frame"});
      if (!gaze) {
        malformed_.fetch_add(1, std::memory_order_acq_rel);
        continue;
      }
      points.clear();
      toScreenPoints(*gaze, options_.min_confidence, offset_s_.load(std::memory_order_acquire), points);
      for (const GazePoint& p : points) {
        queue_.tryPush(p);  // a full queue counts in dropped()
      }
    }
  } catch (const zmq::error_t&) {
    state_.store(GazeSourceState::Lost, std::memory_order_release);
  }
}

}  // namespace reachstim::pupil
