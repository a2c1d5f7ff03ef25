#include "devices/exo_board/exoboard_host.h"

#include "devices/serial/serial_settings.h"

#include <QLoggingCategory>

#include <QMetaObject>
#include <QObject>
#include <QSerialPort>
#include <QSocketNotifier>
#include <QThread>
#include <QTimer>

#include <sys/eventfd.h>
#include <unistd.h>
#include <chrono>
#include <thread>

namespace reachstim::exoboard {

namespace {

Q_LOGGING_CATEGORY(lcExoBoard, "reachstim.exoboard")

constexpr std::uint8_t kAllLocked = 0x07;
// Qt's output buffer is unbounded; past this the line is not draining and frames are dropped (counted).
constexpr qint64 kMaxQueuedBytes = 1024;
constexpr int kHelloRetryMs = 200;
constexpr double kBoardRestartStep_s = 0.01;  // one sample period

std::int64_t steadyNow_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

std::uint8_t toMask(const BrakeArray& lock) {
  return static_cast<std::uint8_t>((lock[0] ? 1 : 0) | (lock[1] ? 2 : 0) | (lock[2] ? 4 : 0));
}

BrakeArray fromMask(std::uint8_t mask) {
  return {(mask & 1) != 0, (mask & 2) != 0, (mask & 4) != 0};
}

}  // namespace

// Everything here runs on the I/O thread (created, used and deleted there).
class ExoBoardHost::Link {
 public:
  explicit Link(ExoBoardHost& host) : host_(host) {}

  // Returns "" or why the port could not be opened.
  QString open() {
    port_ = new QSerialPort(host_.context_);
    const serial::SerialSettings line{host_.options_.baud_rate, QSerialPort::Data8, QSerialPort::NoParity,
                                      QSerialPort::OneStop, QSerialPort::NoFlowControl};
    if (const std::string bad = serial::openConfigured(*port_, host_.options_.port, line, lcExoBoard());
        !bad.empty()) {
      return QString::fromStdString(bad);
    }
    port_->clear();  // bytes buffered before we opened are old
    QObject::connect(port_, &QSerialPort::readyRead, host_.context_, [this] { onReadable(); });
    QObject::connect(port_, &QSerialPort::errorOccurred, host_.context_,
                     [this](QSerialPort::SerialPortError e) {
                       if (e == QSerialPort::ResourceError || e == QSerialPort::PermissionError ||
                           e == QSerialPort::DeviceNotFoundError) {
                         disconnect(QStringLiteral("the port vanished (%1)").arg(port_->errorString()));
                       }
                     });
    heartbeat_ = new QTimer(host_.context_);
    heartbeat_->setTimerType(Qt::PreciseTimer);
    heartbeat_->setInterval(host_.options_.heartbeat_period_ms);
    QObject::connect(heartbeat_, &QTimer::timeout, host_.context_, [this] { onHeartbeat(); });
    heartbeat_->start();
    wake_ = new QSocketNotifier(host_.wakeFd_, QSocketNotifier::Read, host_.context_);
    QObject::connect(wake_, &QSocketNotifier::activated, host_.context_, [this] {
      eventfd_t ignored = 0;
      ::eventfd_read(host_.wakeFd_, &ignored);
      serviceBrakes();
    });
    sendHello();
    onHeartbeat();
    return {};
  }

  // Best effort "all locked" before closing (the board's watchdog locks them anyway 100 ms later).
  void close() {
    if (port_ && port_->isOpen()) {
      send(makeFrame(BrakeCommand{kAllLocked}, txSequence_++));
      port_->waitForBytesWritten(50);
      port_->close();
    }
    delete wake_;
    delete heartbeat_;
    delete port_;
    wake_ = nullptr;
    heartbeat_ = nullptr;
    port_ = nullptr;
  }

 private:
  void onReadable() {
    const QByteArray bytes = port_->readAll();
    const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.constData());
    decoder_.feedAll({data, static_cast<std::size_t>(bytes.size())},
                     [this](const Frame& frame) { handle(frame); });
    std::lock_guard lock(host_.mutex_);
    host_.counters_.decoder = decoder_.counters();
  }

  void handle(const Frame& frame) {
    const bool gap = haveRxSequence_ && frame.sequence != static_cast<std::uint16_t>(rxSequence_ + 1);
    const std::uint16_t lost = static_cast<std::uint16_t>(frame.sequence - rxSequence_ - 1);
    haveRxSequence_ = true;
    rxSequence_ = frame.sequence;
    std::unique_lock lock(host_.mutex_);
    if (gap) {
      host_.counters_.lost_frames += lost;
    }
    if (auto hello = parseHello(frame); hello && hello->role == kRoleBoard) {
      ++host_.counters_.board_hellos;
      host_.boardHello_ = *hello;
      host_.helloReceived_ = true;
      host_.compatible_ = hello->protocol_major == kProtocolMajor && hello->joint_count == kBoardJoints;
      host_.incompatible_ = !host_.compatible_;
      if (!host_.compatible_) {
        host_.status_ =
            QStringLiteral("the board speaks protocol %1.%2 with %3 joints; this host needs %4.x with %5")
                .arg(hello->protocol_major)
                .arg(hello->protocol_minor)
                .arg(hello->joint_count)
                .arg(kProtocolMajor)
                .arg(kBoardJoints)
                .toStdString();
      }
      lock.unlock();
      if (hello->protocol_major == kProtocolMajor && hello->joint_count == kBoardJoints) {
        // A (re)started board: state the request explicitly, so "all locked" at open() is acknowledged and
        // a board that restarted under us gets the current request at once.
        sendBrakeCommand(host_.wantedLock_.load(std::memory_order_acquire), false);
      }
      return;
    }
    if (!host_.compatible_) {
      ++host_.counters_.unknown_frames;  // nothing counts before a compatible Hello
      return;
    }
    if (auto sample = parseSample(frame)) {
      ++host_.counters_.samples;
      host_.counters_.board_flags = sample->flags;
      lock.unlock();
      const double boardTime_s = static_cast<double>(sample->time_us) * 1e-6;
      if (published_.arrival_ns != 0 && boardTime_s < lastBoardTime_s_) {
        // The board restarted (its clock began again at 0): continue after the last time, so the
        // supervisor sees time advance again instead of stale data until the old uptime is reached.
        timeOffset_s_ = published_.sample_time_s + kBoardRestartStep_s - boardTime_s;
        std::lock_guard relock(host_.mutex_);
        ++host_.counters_.board_restarts;
      }
      lastBoardTime_s_ = boardTime_s;
      published_.arrival_ns = steadyNow_ns();
      published_.sample_time_s = boardTime_s + timeOffset_s_;
      for (std::size_t j = 0; j < kBoardJoints; ++j) {
        published_.angles_rad[j] = static_cast<double>(sample->angle_urad[j]) * 1e-6;
      }
      published_.flags = sample->flags;
      boardBrakes_ = sample->brakes_locked & kAllLocked;
      published_.brakes_locked = fromMask(boardBrakes_);
      host_.latest_.publish(published_);
      serviceBrakes();
      return;
    }
    if (auto ack = parseBrakeAck(frame)) {
      ++host_.counters_.brake_acks;
      host_.counters_.last_acked_sequence = ack->command_sequence;
      lock.unlock();
      boardBrakes_ = ack->applied & kAllLocked;
      if (outstanding_ && ack->command_sequence == outstandingSequence_) {
        outstanding_ = false;
        if (boardBrakes_ == kAllLocked) {
          host_.lockAcked_ = true;
        }
      }
      if (published_.arrival_ns != 0) {  // the reported state follows the ack at once
        published_.brakes_locked = fromMask(boardBrakes_);
        host_.latest_.publish(published_);
      }
      serviceBrakes();
      return;
    }
    ++host_.counters_.unknown_frames;
  }

  void onHeartbeat() {
    send(makeHeartbeat(txSequence_++));
    {
      std::lock_guard lock(host_.mutex_);
      ++host_.counters_.heartbeats_sent;
    }
    if (!helloAnswered() && steadyNow_ns() - lastHello_ns_ > kHelloRetryMs * 1'000'000LL) {
      sendHello();
    }
    serviceBrakes();
  }

  bool helloAnswered() {
    std::lock_guard lock(host_.mutex_);
    return host_.helloReceived_;
  }

  void sendHello() {
    Hello hello;
    hello.role = kRoleHost;
    send(makeFrame(hello, txSequence_++));
    lastHello_ns_ = steadyNow_ns();
  }

  // Sends the tick's request when the board drives something else, once per retry period at most.
  void serviceBrakes() {
    if (!port_ || !port_->isOpen() || !helloAnswered()) {
      return;
    }
    const std::uint8_t wanted = host_.wantedLock_.load(std::memory_order_acquire);
    const std::int64_t now = steadyNow_ns();
    const bool retryDue = now - outstandingSince_ns_ > host_.options_.brake_retry_ms * 1'000'000LL;
    if (outstanding_ && outstandingMask_ == wanted && !retryDue) {
      return;  // on its way
    }
    if (!outstanding_ && wanted == boardBrakes_ && haveBoardBrakes()) {
      return;  // already there
    }
    sendBrakeCommand(wanted, outstanding_ && outstandingMask_ == wanted);
  }

  void sendBrakeCommand(std::uint8_t wanted, bool retry) {
    const std::int64_t now = steadyNow_ns();
    outstandingSequence_ = txSequence_++;
    outstandingMask_ = wanted;
    outstandingSince_ns_ = now;
    outstanding_ = true;
    send(makeFrame(BrakeCommand{wanted}, outstandingSequence_));
    std::lock_guard lock(host_.mutex_);
    ++host_.counters_.brake_commands_sent;
    if (retry) {
      ++host_.counters_.brake_retries;
    }
  }

  bool haveBoardBrakes() const { return published_.arrival_ns != 0 || host_.lockAcked_; }

  void send(const Frame& frame) {
    if (!port_ || !port_->isOpen()) {
      return;
    }
    if (port_->bytesToWrite() > kMaxQueuedBytes) {
      std::lock_guard lock(host_.mutex_);
      ++host_.counters_.tx_dropped_frames;
      return;
    }
    const EncodedFrame encoded = encodeFrame(frame);
    port_->write(reinterpret_cast<const char*>(encoded.bytes.data()), static_cast<qint64>(encoded.size));
  }

  void disconnect(const QString& why) {
    if (host_.disconnected_.exchange(true)) {
      return;
    }
    {
      std::lock_guard lock(host_.mutex_);
      host_.status_ = "disconnected: " + why.toStdString();
    }
    heartbeat_->stop();
    // Closing from inside the error signal is allowed; deferring it keeps Qt's own handler out of trouble.
    QTimer::singleShot(0, host_.context_, [this] {
      if (port_) {
        port_->close();
      }
    });
  }

  ExoBoardHost& host_;
  QSerialPort* port_ = nullptr;
  QTimer* heartbeat_ = nullptr;
  QSocketNotifier* wake_ = nullptr;
  StreamDecoder decoder_;
  Published published_{};
  std::uint16_t txSequence_ = 0;
  std::uint16_t rxSequence_ = 0;
  bool haveRxSequence_ = false;
  std::uint8_t boardBrakes_ = kAllLocked;
  bool outstanding_ = false;
  std::uint16_t outstandingSequence_ = 0;
  std::uint8_t outstandingMask_ = kAllLocked;
  std::int64_t outstandingSince_ns_ = 0;
  std::int64_t lastHello_ns_ = 0;
  double lastBoardTime_s_ = 0.0;
  double timeOffset_s_ = 0.0;  // added to the board's time after it restarted
};

ExoBoardHost::ExoBoardHost(const HostOptions& options) : options_(options) {}

Result<std::unique_ptr<ExoBoardHost>> ExoBoardHost::open(const HostOptions& options) {
  if (options.port.empty()) {
    return Error{"exoskeleton board: no serial port given"};
  }
  std::unique_ptr<ExoBoardHost> host(new ExoBoardHost(options));
  host->wakeFd_ = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  if (host->wakeFd_ < 0) {
    return Error{"exoskeleton board: no eventfd for the I/O thread"};
  }
  host->thread_ = new QThread;
  host->thread_->setObjectName("exoboard-io");
  host->context_ = new QObject;
  host->context_->moveToThread(host->thread_);
  host->thread_->start();
  host->link_ = std::make_unique<Link>(*host);
  QString failure;
  QMetaObject::invokeMethod(
      host->context_, [&] { failure = host->link_->open(); }, Qt::BlockingQueuedConnection);
  const std::string where = "exoskeleton board on " + options.port;
  if (!failure.isEmpty()) {
    return Error{where + ": " + failure.toStdString()};
  }
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::milliseconds(options.connect_timeout_ms);
  while (!host->lockAcked_ && !host->incompatible_ && !host->disconnected_ &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  if (!host->lockAcked_ || host->incompatible_ || host->disconnected_) {
    std::lock_guard lock(host->mutex_);
    if (!host->status_.empty()) {
      return Error{where + ": " + host->status_};
    }
    return Error{where +
                 (host->helloReceived_ ? ": the board did not acknowledge locking the brakes within "
                                       : ": no Hello from the board within ") +
                 std::to_string(options.connect_timeout_ms) + " ms"};
  }
  return host;
}

ExoBoardHost::~ExoBoardHost() {
  if (thread_) {
    if (link_) {
      QMetaObject::invokeMethod(
          context_, [this] { link_->close(); }, Qt::BlockingQueuedConnection);
    }
    thread_->quit();
    thread_->wait();
    delete context_;
    delete thread_;
  }
  if (wakeFd_ >= 0) {
    ::close(wakeFd_);
  }
}

ExoskeletonReading ExoBoardHost::read() {
  Published fresh;
  if (latest_.take(&fresh)) {
    last_ = fresh;
    haveSample_ = true;
  }
  ExoskeletonReading reading;
  reading.angles = last_.angles_rad;
  reading.brakes_locked = haveSample_ ? last_.brakes_locked : BrakeArray{true, true, true};
  reading.sample_time_s = last_.sample_time_s;
  const std::int64_t age_ns = steadyNow_ns() - last_.arrival_ns;
  reading.valid = haveSample_ && !disconnected_.load(std::memory_order_acquire) &&
                  !incompatible_.load(std::memory_order_acquire) &&
                  age_ns <= options_.stale_after_ms * 1'000'000LL &&
                  (last_.flags & kFlagEncoderFaultMask) == 0;
  return reading;
}

void ExoBoardHost::setBrakes(const BrakeArray& lock) {
  // Compared with the request itself, not a copy of the tick's own: lockAllBrakes() may have changed it.
  const std::uint8_t mask = toMask(lock);
  if (wantedLock_.exchange(mask, std::memory_order_acq_rel) != mask) {
    ::eventfd_write(wakeFd_, 1);  // non-blocking (EFD_NONBLOCK); the I/O thread drains it
  }
}

void ExoBoardHost::lockAllBrakes() {
  if (wantedLock_.exchange(kAllLocked, std::memory_order_acq_rel) != kAllLocked) {
    ::eventfd_write(wakeFd_, 1);
  }
}

std::string ExoBoardHost::description() const {
  std::lock_guard lock(mutex_);
  std::string text = "exoskeleton board on " + options_.port;
  if (helloReceived_) {
    text += " (protocol " + std::to_string(boardHello_.protocol_major) + "." +
            std::to_string(boardHello_.protocol_minor) + ", firmware " +
            std::to_string(boardHello_.firmware_version >> 8) + "." +
            std::to_string(boardHello_.firmware_version & 0xFF) + ")";
  }
  if (!status_.empty()) {
    text += ": " + status_;
  } else if (counters_.board_flags & kFlagEncoderFaultMask) {
    text += ": encoder fault";
  }
  return text;
}

HostCounters ExoBoardHost::counters() const {
  std::lock_guard lock(mutex_);
  return counters_;
}

}  // namespace reachstim::exoboard
