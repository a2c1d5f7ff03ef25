#pragma once
// The camera's image on the gaze screen (paper 2.4: the user looks at the objects the camera sees): a
// 10 Hz poll of the backend's CameraView puts the newest image in place of the placeholder table, and
// moves each object's target over where its marker shows. Only made when the backend has a camera.
//
// Threading: GUI thread only.

#include "devices/interfaces/camera_view.h"
#include "widgets/gaze/gaze_screen.h"

#include <QObject>

class QTimer;

namespace reachstim::gui {

// `items` with every target whose id names a spot centred on that spot: the image fills
// gaze::kWorkspaceArea, so pixel (u, v) of a width x height image is at x = area.x + area.w u / width.
// Targets without a spot keep their place. Pure; any thread.
QList<GazeScreen::Item> placeOnCameraImage(QList<GazeScreen::Item> items,
                                           const std::vector<MarkerSpot>& spots, int width, int height);

class CameraFeed : public QObject {
  Q_OBJECT
 public:
  static constexpr int kPollMs = 100;
  // GUI thread. Both must outlive the feed (parent it to the screen).
  CameraFeed(const CameraView& camera, GazeScreen& screen, QObject* parent = nullptr);

  // GUI thread. Takes the newest image if there is one (the timer calls it).
  void poll();

 private:
  const CameraView& camera_;
  GazeScreen& screen_;
  CameraImage image_;
  QList<GazeScreen::Item> placed_;  // the workspace last given to the screen
};

}  // namespace reachstim::gui
