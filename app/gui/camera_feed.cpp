#include "app/gui/camera_feed.h"

#include "engine/gaze/gaze_layout.h"

#include <QImage>
#include <QTimer>

#include <cmath>

namespace reachstim::gui {

namespace {
// A target moves only when its marker moved more than this (normalised screen units): a new workspace
// rebuilds the selection's targets, which must not happen for every pixel of camera noise.
constexpr double kMoveThreshold = 0.02;
}  // namespace

QList<GazeScreen::Item> placeOnCameraImage(QList<GazeScreen::Item> items,
                                           const std::vector<MarkerSpot>& spots, int width, int height) {
  if (width <= 0 || height <= 0) {
    return items;
  }
  const gaze::Rect& area = gaze::kWorkspaceArea;
  for (GazeScreen::Item& item : items) {
    for (const MarkerSpot& spot : spots) {
      if (item.id.toStdString() == spot.name) {
        const QPointF centre(area.x + area.w * spot.u_px / width, area.y + area.h * spot.v_px / height);
        item.rect.moveCenter(centre);
      }
    }
  }
  return items;
}

CameraFeed::CameraFeed(const CameraView& camera, GazeScreen& screen, QObject* parent)
    : QObject(parent), camera_(camera), screen_(screen), placed_(GazeScreen::placeholderWorkspace()) {
  auto* timer = new QTimer(this);
  timer->setInterval(kPollMs);
  connect(timer, &QTimer::timeout, this, &CameraFeed::poll);
  timer->start();
}

void CameraFeed::poll() {
  if (!camera_.latestImage(&image_)) {
    return;
  }
  const QImage view(image_.rgb.data(), image_.width, image_.height, 3 * image_.width, QImage::Format_RGB888);
  screen_.setTableImage(view.copy());  // the screen keeps its own pixels
  const QList<GazeScreen::Item> placed =
      placeOnCameraImage(GazeScreen::placeholderWorkspace(), image_.spots, image_.width, image_.height);
  bool moved = false;
  for (qsizetype i = 0; i < placed.size(); ++i) {
    const QPointF shift = placed[i].rect.center() - placed_[i].rect.center();
    moved = moved || std::hypot(shift.x(), shift.y()) > kMoveThreshold;
  }
  if (moved) {
    placed_ = placed;
    screen_.setWorkspace(placed_);
  }
}

}  // namespace reachstim::gui
