#include "devices/camera/kinect1_source.h"

#include <libfreenect.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <mutex>
#include <thread>

namespace reachstim::camera {

struct Kinect1Device {
  freenect_context* context = nullptr;
  freenect_device* device = nullptr;
  int index = 0;
  std::thread events;
  std::atomic<bool> running{true};
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();

  std::mutex mutex;  // guards what follows: the callbacks (event thread) against next() (tracker thread)
  std::condition_variable arrived;
  cv::Mat rgb{480, 640, CV_8UC3};
  cv::Mat depth{480, 640, CV_16UC1};
  bool fresh_rgb = false;
  bool fresh_depth = false;
  std::int64_t frames = 0;
  std::string failure;

  ~Kinect1Device() {
    running = false;
    if (events.joinable()) {
      events.join();
    }
    if (device != nullptr) {
      freenect_stop_depth(device);
      freenect_stop_video(device);
      freenect_close_device(device);
    }
    if (context != nullptr) {
      freenect_shutdown(context);
    }
  }

  static Kinect1Device* of(freenect_device* dev) {
    return static_cast<Kinect1Device*>(freenect_get_user(dev));
  }

  // One image of a stream, copied while libfreenect's buffer is valid (the callback's duration).
  static void store(freenect_device* dev, const void* data, bool video) {
    Kinect1Device* self = of(dev);
    std::lock_guard lock(self->mutex);
    cv::Mat& image = video ? self->rgb : self->depth;
    std::memcpy(image.data, data, image.total() * image.elemSize());
    (video ? self->fresh_rgb : self->fresh_depth) = true;
    self->arrived.notify_one();
  }
  static void onVideo(freenect_device* dev, void* data, uint32_t /*timestamp*/) { store(dev, data, true); }
  static void onDepth(freenect_device* dev, void* data, uint32_t /*timestamp*/) { store(dev, data, false); }

  void runEvents() {
    constexpr int kNoDevice = -4;  // LIBUSB_ERROR_NO_DEVICE, which libfreenect passes on
    while (running) {
      timeval timeout{0, 100000};
      // Other negative codes are transfer hiccups (interrupted, timed out); libfreenect resubmits.
      if (freenect_process_events_timeout(context, &timeout) == kNoDevice) {
        std::lock_guard lock(mutex);
        failure = "kinect1: the Kinect " + std::to_string(index) + " was disconnected";
        arrived.notify_one();
        return;
      }
    }
  }
};

std::string kinectOpenError(int index, int code) {
  return "kinect1: the Kinect " + std::to_string(index) + " could not be opened (freenect_open_device " +
         std::to_string(code) + "); if it is plugged in, this is a permission failure: this user may not " +
         "use its USB device 045e:02ae (install resources/udev/" + kKinectUdevRule +
         " into /etc/udev/rules.d, join the plugdev group, replug the Kinect)";
}

Result<std::unique_ptr<Kinect1Source>> Kinect1Source::open(int index) {
  auto d = std::make_unique<Kinect1Device>();
  d->index = index;
  if (freenect_init(&d->context, nullptr) < 0) {
    d->context = nullptr;
    return Error{"kinect1: libfreenect could not start (no USB access: is /dev/bus/usb there?)"};
  }
  freenect_set_log_level(d->context, FREENECT_LOG_FATAL);  // its own messages would bypass ours
  freenect_select_subdevices(d->context, FREENECT_DEVICE_CAMERA);
  const int count = freenect_num_devices(d->context);
  if (count <= 0) {
    return Error{"kinect1: no Kinect v1 is connected (libfreenect found no device)"};
  }
  if (index >= count) {
    return Error{"kinect1: there is no Kinect " + std::to_string(index) + " (" + std::to_string(count) +
                 " connected)"};
  }
  if (const int code = freenect_open_device(d->context, &d->device, index); code < 0) {
    d->device = nullptr;
    return Error{kinectOpenError(index, code)};
  }
  freenect_set_user(d->device, d.get());
  freenect_set_video_callback(d->device, &Kinect1Device::onVideo);
  freenect_set_depth_callback(d->device, &Kinect1Device::onDepth);
  if (freenect_set_video_mode(d->device,
                              freenect_find_video_mode(FREENECT_RESOLUTION_MEDIUM, FREENECT_VIDEO_RGB)) < 0 ||
      freenect_set_depth_mode(
          d->device, freenect_find_depth_mode(FREENECT_RESOLUTION_MEDIUM, FREENECT_DEPTH_REGISTERED)) < 0) {
    return Error{"kinect1: the Kinect refused 640x480 RGB with registered depth"};
  }
  if (freenect_start_video(d->device) < 0 || freenect_start_depth(d->device) < 0) {
    return Error{"kinect1: the Kinect's streams did not start"};
  }
  d->events = std::thread([raw = d.get()] { raw->runEvents(); });
  return std::unique_ptr<Kinect1Source>(new Kinect1Source(std::move(d)));
}

Kinect1Source::Kinect1Source(std::unique_ptr<Kinect1Device> device) : device_(std::move(device)) {}
Kinect1Source::~Kinect1Source() = default;

Result<bool> Kinect1Source::next(CameraFrame* frame, int timeout_ms) {
  Kinect1Device& d = *device_;
  std::unique_lock lock(d.mutex);
  const bool pair = d.arrived.wait_for(lock, std::chrono::milliseconds(timeout_ms),
                                       [&] { return !d.failure.empty() || (d.fresh_rgb && d.fresh_depth); });
  if (!d.failure.empty()) {
    return Error{d.failure};
  }
  if (!pair) {
    return false;
  }
  d.rgb.copyTo(frame->rgb);
  d.depth.copyTo(frame->depth);
  d.fresh_rgb = d.fresh_depth = false;
  frame->index = d.frames++;
  frame->time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - d.start).count();
  return true;
}

std::string Kinect1Source::description() const {
  return "Kinect v1 " + std::to_string(device_->index);
}

}  // namespace reachstim::camera
