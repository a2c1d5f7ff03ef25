// markers.json as a replay folder and `kinect1:DIR` read it (devices/camera/camera_files.h). Property: a
// file that reads is written back and reads again to the same markers, each one valid.
#include "devices/camera/camera_files.h"

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

std::string writeTemp(const void* data, std::size_t size) {
  char path[] = "/tmp/fuzz_camera_markers_XXXXXX";
  const int fd = mkstemp(path);
  if (fd < 0 || write(fd, data, size) != static_cast<ssize_t>(size)) {
    std::abort();
  }
  close(fd);
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace reachstim::camera;
  const std::string path = writeTemp(data, size);
  auto markers = readMarkersFile(path);
  std::remove(path.c_str());
  if (!markers) {
    return 0;
  }
  const std::string text = markersJson(*markers);
  const std::string again_path = writeTemp(text.data(), text.size());
  auto again = readMarkersFile(again_path);
  std::remove(again_path.c_str());
  if (!again || again->size() != markers->size()) {
    std::abort();  // what was read must be writable and readable again
  }
  for (std::size_t i = 0; i < markers->size(); ++i) {
    const MarkerSpec& a = (*markers)[i];
    const MarkerSpec& b = (*again)[i];
    if (a.name != b.name || a.hsv_min != b.hsv_min || a.hsv_max != b.hsv_max || a.radius_m != b.radius_m ||
        !validateMarker(a).empty()) {
      std::abort();
    }
  }
  return 0;
}
