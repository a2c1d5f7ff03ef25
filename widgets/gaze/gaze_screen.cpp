#include "widgets/gaze/gaze_screen.h"

#include "engine/gaze/gaze_layout.h"

#include <QElapsedTimer>
#include <QMouseEvent>
#include <QTimer>

#include <memory>

namespace reachstim {

GazeScreen::GazeScreen(QWidget* parent) : QWidget(parent) {
  setObjectName("gazeScreen");
  setMouseTracking(true);  // pointer moves without a button held are the gaze
  setAttribute(Qt::WA_OpaquePaintEvent);
  auto started = std::make_shared<QElapsedTimer>();
  started->start();
  clock_ = [started] { return static_cast<double>(started->nsecsElapsed()) * 1e-9; };
  workspace_ = placeholderWorkspace();
  rebuildTargets();
  poll_ = new QTimer(this);
  poll_->setInterval(kPointerPollMs);
  connect(poll_, &QTimer::timeout, this, &GazeScreen::pollPointer);
  poll_->start();
}

QList<GazeScreen::Item> GazeScreen::placeholderWorkspace() {
  using gaze::TargetKind;
  return {
      {"cup", tr("Cup"), TargetKind::Object, QRectF(0.26, 0.44, 0.13, 0.17)},
      {"item", tr("Object to move"), TargetKind::Object, QRectF(0.45, 0.52, 0.13, 0.15)},
      {"alarm_button", tr("Alarm button"), TargetKind::Object, QRectF(0.64, 0.42, 0.13, 0.15)},
      {"body_spot", tr("Touch body spot"), TargetKind::BodySpot, QRectF(0.20, 0.22, 0.18, 0.12)},
      {"rest", tr("Rest"), TargetKind::Action, QRectF(0.78, 0.64, 0.16, 0.13)},
  };
}

void GazeScreen::setWorkspace(const QList<Item>& items) {
  workspace_ = items;
  rebuildTargets();
  update();
}

void GazeScreen::rebuildTargets() {
  std::vector<gaze::Target> targets = gaze::controlTargets();
  for (const Item& item : workspace_) {
    const QRectF& r = item.rect;
    targets.push_back({item.id.toStdString(), item.kind, gaze::Rect{r.x(), r.y(), r.width(), r.height()}});
  }
  selection_.setTargets(std::move(targets));  // always holds the emergency control
}

void GazeScreen::setSettings(const gaze::SelectionSettings& settings) {
  selection_.setSettings(settings);
  update();
}

void GazeScreen::setTableImage(const QImage& image) {
  table_image_ = image;
  update();
}

void GazeScreen::setClock(Clock clock) {
  if (clock) {
    clock_ = std::move(clock);
  }
}

void GazeScreen::setPointerAsGaze(bool enabled) {
  pointer_as_gaze_ = enabled;
  if (enabled) {
    poll_->start();
  } else {
    poll_->stop();
  }
}

QRect GazeScreen::targetRect(const QString& id) const {
  const std::string wanted = id.toStdString();
  for (const gaze::Target& t : selection_.targets()) {
    if (t.id == wanted) {
      return toPixels(t.rect).toRect();
    }
  }
  return {};
}

QRectF GazeScreen::toPixels(const gaze::Rect& r) const {
  return QRectF(r.x * width(), r.y * height(), r.w * width(), r.h * height());
}

void GazeScreen::showStandby() {
  selection_.showStandby();
  update();
}

void GazeScreen::showWorkspace() {
  selection_.showWorkspace();
  update();
}

void GazeScreen::showBusy(const QString& message) {
  busy_message_ = message;
  selection_.showBusy();
  update();
}

void GazeScreen::askGoStop(const QString& question) {
  question_ = question;
  selection_.askGoStop();
  update();
}

void GazeScreen::showEmergencyStopped() {
  selection_.enterEmergencyStopped();
  update();
}

void GazeScreen::feedGaze(double time_s, QPointF normalised, bool valid) {
  gaze_valid_ = valid;
  if (valid) {
    gaze_ = normalised;
  }
  const auto intent = selection_.addSample(gaze::GazeSample{time_s, normalised.x(), normalised.y(), valid});
  update();
  if (intent) {
    handle(*intent);  // last: a slot connected to the signal may change this screen
  }
}

void GazeScreen::trackerLost() {
  gaze_valid_ = false;
  const auto intent = selection_.trackerLost(clock_());
  update();
  if (intent) {
    handle(*intent);
  }
}

void GazeScreen::pollPointer() {
  if (!pointer_as_gaze_ || width() <= 0 || height() <= 0) {
    return;
  }
  feedGaze(clock_(), QPointF(pointer_.x() / width(), pointer_.y() / height()), pointer_inside_);
}

void GazeScreen::mouseMoveEvent(QMouseEvent* event) {
  pointer_ = event->position();
  pointer_inside_ = rect().contains(event->position().toPoint());
  pollPointer();
}

void GazeScreen::leaveEvent(QEvent*) {
  pointer_inside_ = false;  // gaze off the screen: invalid samples
}

void GazeScreen::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton &&
      targetRect(gaze::kEmergencyId).contains(event->position().toPoint())) {
    selection_.enterEmergencyStopped();
    update();
    emit emergencyStopRequested();
  }
}

void GazeScreen::handle(const gaze::Intent& intent) {
  const QString id = QString::fromStdString(intent.target_id);
  switch (intent.kind) {
    case gaze::IntentKind::Start:
      emit startRequested();
      break;
    case gaze::IntentKind::TargetChosen:
      emit targetChosen(id);
      break;
    case gaze::IntentKind::Answer:
      emit answered(intent.go);
      break;
    case gaze::IntentKind::Cancelled:
      emit selectionCancelled(id);
      break;
    case gaze::IntentKind::EmergencyStop:
      emit emergencyStopRequested();
      break;
  }
}

}  // namespace reachstim
