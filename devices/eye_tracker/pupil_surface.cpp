#include "devices/eye_tracker/pupil_surface.h"

#include <msgpack.hpp>

#include <algorithm>
#include <cmath>
#include <string_view>

namespace reachstim::pupil {

namespace {

// Far above a real message (a surface message of one world frame holds a few gaze samples), far below
// what would let a forged message make the decoder allocate much.
const msgpack::unpack_limit kLimits(/*array*/ 4096, /*map*/ 256, /*str*/ 4096, /*bin*/ 65536, /*ext*/ 0,
                                    /*depth*/ 16);

bool isNumber(const msgpack::object& o) {
  return o.type == msgpack::type::FLOAT32 || o.type == msgpack::type::FLOAT64 ||
         o.type == msgpack::type::POSITIVE_INTEGER || o.type == msgpack::type::NEGATIVE_INTEGER;
}

double number(const msgpack::object& o) {
  switch (o.type) {
    case msgpack::type::POSITIVE_INTEGER:
      return static_cast<double>(o.via.u64);
    case msgpack::type::NEGATIVE_INTEGER:
      return static_cast<double>(o.via.i64);
    default:
      return o.via.f64;  // FLOAT32 is widened into f64 by the unpacker
  }
}

const msgpack::object* field(const msgpack::object& map, std::string_view key) {
  for (std::uint32_t i = 0; i < map.via.map.size; ++i) {
    const msgpack::object_kv& kv = map.via.map.ptr[i];
    if (kv.key.type == msgpack::type::STR &&
        std::string_view(kv.key.via.str.ptr, kv.key.via.str.size) == key) {
      return &kv.val;
    }
  }
  return nullptr;
}

Result<SurfaceGaze> gazeOf(const msgpack::object& o) {
  if (o.type != msgpack::type::MAP) {
    return Error{"a gaze_on_surfaces entry is not a map"};
  }
  const msgpack::object* pos = field(o, "norm_pos");
  const msgpack::object* confidence = field(o, "confidence");
  const msgpack::object* onSurf = field(o, "on_surf");
  const msgpack::object* timestamp = field(o, "timestamp");
  if (!pos || pos->type != msgpack::type::ARRAY || pos->via.array.size != 2 ||
      !isNumber(pos->via.array.ptr[0]) || !isNumber(pos->via.array.ptr[1])) {
    return Error{"norm_pos is not two numbers"};
  }
  if (!confidence || !isNumber(*confidence) || !onSurf || onSurf->type != msgpack::type::BOOLEAN ||
      !timestamp || !isNumber(*timestamp)) {
    return Error{"confidence, on_surf or timestamp missing or of the wrong type"};
  }
  SurfaceGaze g;
  g.x = number(pos->via.array.ptr[0]);
  g.y = number(pos->via.array.ptr[1]);
  g.confidence = number(*confidence);
  g.on_surf = onSurf->via.boolean;
  g.timestamp_s = number(*timestamp);
  if (!std::isfinite(g.x) || !std::isfinite(g.y) || !std::isfinite(g.confidence) ||
      !std::isfinite(g.timestamp_s)) {
    return Error{"a gaze sample holds a number that is not finite"};
  }
  return g;
}

}  // namespace

Result<std::vector<SurfaceGaze>> decodeSurfaceGaze(const void* data, std::size_t size) {
  msgpack::object_handle handle;
  std::size_t offset = 0;
  try {
    handle = msgpack::unpack(static_cast<const char*>(data), size, offset, nullptr, nullptr, kLimits);
  } catch (const std::exception& e) {
    return Error{std::string("not msgpack: ") + e.what()};
  }
  if (offset != size) {
    return Error{"bytes after the msgpack map"};
  }
  const msgpack::object& root = handle.get();
  if (root.type != msgpack::type::MAP) {
    return Error{"the payload is not a msgpack map"};
  }
  const msgpack::object* list = field(root, "gaze_on_surfaces");
  if (!list || list->type != msgpack::type::ARRAY) {
    return Error{"no gaze_on_surfaces list"};
  }
  std::vector<SurfaceGaze> out;
  out.reserve(list->via.array.size);
  for (std::uint32_t i = 0; i < list->via.array.size; ++i) {
    auto g = gazeOf(list->via.array.ptr[i]);
    if (!g) {
      return Error{g.error()};
    }
    out.push_back(*g);
  }
  return out;
}

void toScreenPoints(const std::vector<SurfaceGaze>& gaze, double minConfidence, double offset_s,
                    std::vector<GazePoint>& out) {
  for (const SurfaceGaze& g : gaze) {
    if (!g.on_surf || g.confidence < minConfidence) {
      continue;
    }
    // on_surf already says 0..1; the clamp keeps a rounding error at the edge on the screen.
    out.push_back(
        {g.timestamp_s - offset_s, std::clamp(g.x, 0.0, 1.0), std::clamp(1.0 - g.y, 0.0, 1.0), true});
  }
}

}  // namespace reachstim::pupil
