#include "devices/camera/camera_files.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <set>

namespace reachstim::camera {

namespace {

Result<QJsonDocument> readJson(const std::string& path) {
  QFile file(QString::fromStdString(path));
  if (!file.open(QIODevice::ReadOnly)) {
    return Error{path + ": cannot be read (" + file.errorString().toStdString() + ")"};
  }
  QJsonParseError parseError;
  QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &parseError);
  if (parseError.error != QJsonParseError::NoError) {
    return Error{path + ": not JSON (" + parseError.errorString().toStdString() + " at byte " +
                 std::to_string(parseError.offset) + ")"};
  }
  return doc;
}

std::string joined(const std::vector<std::string>& problems) {
  std::string text;
  for (const auto& p : problems) {
    text += (text.empty() ? "" : "; ") + p;
  }
  return text;
}

Result<std::array<int, 3>> readHsv(const QJsonObject& object, const char* key) {
  const QJsonValue value = object.value(key);
  const QJsonArray list = value.toArray();
  if (!value.isArray() || list.size() != 3) {
    return Error{std::string("'") + key + "' must be a list [h, s, v]"};
  }
  std::array<int, 3> hsv{};
  for (int i = 0; i < 3; ++i) {
    const double x = list[i].toDouble(-1.0);
    if (!list[i].isDouble() || x != static_cast<int>(x)) {
      return Error{std::string("'") + key + "' must hold whole numbers"};
    }
    hsv[static_cast<std::size_t>(i)] = static_cast<int>(x);
  }
  return hsv;
}

}  // namespace

std::vector<MarkerSpec> defaultMarkers() {
  // Hue boxes 20-25 wide around each colour; red wraps through 0. S and V from 100 and 50 up, so the
  // grey of the table, the wall and skin in shade stay out.
  return {{kHandMarker, {170, 120, 50}, {10, 255, 255}, 0.025},
          {"cup", {50, 100, 50}, {80, 255, 255}, 0.03},
          {"item", {100, 120, 50}, {125, 255, 255}, 0.02}};
}

Result<CameraIntrinsics> readIntrinsicsFile(const std::string& path) {
  auto doc = readJson(path);
  if (!doc) {
    return Error{doc.error()};
  }
  if (!doc->isObject()) {
    return Error{path +
                 ": must be an object {\"width\", \"height\", \"fx\", \"fy\", \"cx\", \"cy\", "
                 "\"depth_scale_m\"}"};
  }
  const QJsonObject o = doc->object();
  for (const char* key : {"width", "height", "fx", "fy", "cx", "cy", "depth_scale_m"}) {
    if (!o.value(key).isDouble()) {
      return Error{path + ": '" + key + "' is missing or not a number"};
    }
  }
  CameraIntrinsics c;
  c.width = o.value("width").toInt(-1);
  c.height = o.value("height").toInt(-1);
  c.fx = o.value("fx").toDouble();
  c.fy = o.value("fy").toDouble();
  c.cx = o.value("cx").toDouble();
  c.cy = o.value("cy").toDouble();
  c.depth_scale_m = o.value("depth_scale_m").toDouble();
  if (const auto problems = validateIntrinsics(c); !problems.empty()) {
    return Error{path + ": " + joined(problems)};
  }
  return c;
}

Result<std::vector<MarkerSpec>> readMarkersFile(const std::string& path) {
  auto doc = readJson(path);
  if (!doc) {
    return Error{doc.error()};
  }
  if (!doc->isArray() || doc->array().isEmpty()) {
    return Error{path + ": must be a non-empty list of {\"name\", \"hsv_min\", \"hsv_max\", \"radius_m\"}"};
  }
  std::vector<MarkerSpec> markers;
  std::set<std::string> names;
  for (const QJsonValue& entry : doc->array()) {
    const QJsonObject o = entry.toObject();
    const std::string at = path + ": marker " + std::to_string(markers.size() + 1) + ": ";
    if (!entry.isObject() || !o.value("name").isString() || !o.value("radius_m").isDouble()) {
      return Error{at + "needs \"name\" (text) and \"radius_m\" (m)"};
    }
    MarkerSpec m;
    m.name = o.value("name").toString().toStdString();
    m.radius_m = o.value("radius_m").toDouble();
    auto lo = readHsv(o, "hsv_min");
    auto hi = readHsv(o, "hsv_max");
    if (!lo || !hi) {
      return Error{at + (!lo ? lo.error() : hi.error())};
    }
    m.hsv_min = *lo;
    m.hsv_max = *hi;
    if (const auto problems = validateMarker(m); !problems.empty()) {
      return Error{path + ": " + joined(problems)};
    }
    if (!names.insert(m.name).second) {
      return Error{path + ": the marker name '" + m.name + "' appears twice"};
    }
    markers.push_back(m);
  }
  return markers;
}

std::string intrinsicsJson(const CameraIntrinsics& c) {
  QJsonObject o{{"width", c.width},
                {"height", c.height},
                {"fx", c.fx},
                {"fy", c.fy},
                {"cx", c.cx},
                {"cy", c.cy},
                {"depth_scale_m", c.depth_scale_m}};
  return QJsonDocument(o).toJson().toStdString();
}

std::string markersJson(const std::vector<MarkerSpec>& markers) {
  QJsonArray list;
  for (const auto& m : markers) {
    list.append(QJsonObject{{"name", QString::fromStdString(m.name)},
                            {"hsv_min", QJsonArray{m.hsv_min[0], m.hsv_min[1], m.hsv_min[2]}},
                            {"hsv_max", QJsonArray{m.hsv_max[0], m.hsv_max[1], m.hsv_max[2]}},
                            {"radius_m", m.radius_m}});
  }
  return QJsonDocument(list).toJson().toStdString();
}

}  // namespace reachstim::camera
