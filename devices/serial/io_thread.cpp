#include "devices/serial/io_thread.h"

#include "devices/serial/port_health.h"
#include "devices/serial/serial_latency.h"

#include <QLoggingCategory>
#include <QSerialPort>
#include <QThread>

namespace reachstim::serial {

int msUntil(IoClock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::microseconds>(deadline - IoClock::now()).count();
  return left <= 0 ? 0 : static_cast<int>((left + 999) / 1000);
}

IoThread::IoThread(std::string device, std::string path, const QLoggingCategory& log, Sleeps sleeps)
    : device_(std::move(device)), path_(std::move(path)), log_(log), sleeps_(sleeps) {}

IoThread::~IoThread() {
  stop();
}

std::string IoThread::start(const SerialSettings& line, Session session) {
  if (sleeps_ == Sleeps::OnPort && !waiter_.ok()) {
    return device_ + ": cannot create the I/O thread's wake-up descriptor";
  }
  std::promise<std::string> opened;
  std::future<std::string> result = opened.get_future();
  thread_.reset(QThread::create([this, line, session = std::move(session), &opened] {
    QSerialPort port;
    if (std::string bad = openConfigured(port, path_, line, log_); !bad.empty()) {
      opened.set_value(bad);
      return;
    }
    qCInfo(log_) << path_.c_str() << ":" << requestLowLatency(path_, static_cast<int>(port.handle())).c_str();
    session(port, opened);
  }));
  thread_->start();
  const std::string error = result.get();
  if (!error.empty()) {
    thread_->wait();
    thread_.reset();
    return device_ + ": " + error;
  }
  return "";
}

void IoThread::stop() {
  if (!thread_) {
    return;
  }
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
  }
  wake();
  thread_->wait();
  thread_.reset();
}

void IoThread::wake() {
  wake_.notify_all();
  if (sleeps_ == Sleeps::OnPort) {
    waiter_.wake();
  }
}

void IoThread::requestStop() {
  {
    std::lock_guard lock(mutex_);
    markStop();
  }
  wake();
}

std::string IoThread::describe() const {
  std::lock_guard lock(mutex_);
  std::string text = device_ + " on " + path_;
  if (!connected()) {
    text += ": disconnected";
  }
  if (!problem_.empty()) {
    text += " (" + problem_ + ")";
  }
  return text;
}

bool IoThread::portOk(QSerialPort& port) {
  if (std::string failure = portVanished(port); !failure.empty()) {
    setVanished(std::move(failure));
    return false;
  }
  return true;
}

void IoThread::setVanished(std::string why) {
  if (vanished_.empty()) {
    vanished_ = std::move(why);
  }
}

bool IoThread::writeBefore(QSerialPort& port, const void* data, std::size_t size,
                           IoClock::time_point deadline) {
  port.write(static_cast<const char*>(data), static_cast<qint64>(size));
  while (port.bytesToWrite() > 0 && msUntil(deadline) > 0) {
    if (!port.waitForBytesWritten(msUntil(deadline)) && !portOk(port)) {
      return false;
    }
  }
  return true;
}

void IoThread::giveUp(QSerialPort& port) {
  qCWarning(log_) << path_.c_str() << ":" << vanished_.c_str();
  port.close();
  setConnected(false);
}

}  // namespace reachstim::serial
