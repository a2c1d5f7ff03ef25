// GazeScreen's drawing: what each state shows. Large, high-contrast shapes: the user reads this screen
// from a wheelchair at arm's length, with the eyes only.
#include "engine/gaze/gaze_layout.h"
#include "widgets/gaze/gaze_screen.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>

namespace reachstim {

namespace {

using gaze::SelectionState;
using gaze::TargetKind;

const QColor kBackground(32, 36, 40);
const QColor kText(235, 235, 235);

QColor fillOf(TargetKind kind) {
  switch (kind) {
    case TargetKind::Emergency:
      return QColor(210, 20, 20);
    case TargetKind::Start:
      return QColor(30, 110, 200);
    case TargetKind::Confirm:
    case TargetKind::Go:
      return QColor(30, 150, 70);
    case TargetKind::Stop:
      return QColor(230, 150, 20);  // amber: an answer, not the emergency red
    case TargetKind::Cancel:
      return QColor(110, 110, 120);
    case TargetKind::Object:
    case TargetKind::BodySpot:
    case TargetKind::Action:
      break;
  }
  return QColor(245, 245, 240);
}

bool workspaceShown(SelectionState s) {
  return s == SelectionState::Workspace || s == SelectionState::ConfirmingTarget || s == SelectionState::Busy;
}

bool shown(SelectionState s, TargetKind kind) {
  switch (kind) {
    case TargetKind::Emergency:
      return true;
    case TargetKind::Start:
      return s == SelectionState::Standby || s == SelectionState::ConfirmingStart;
    case TargetKind::Confirm:
      return s == SelectionState::ConfirmingStart || s == SelectionState::ConfirmingTarget;
    case TargetKind::Cancel:
      return s == SelectionState::ConfirmingStart || s == SelectionState::ConfirmingTarget ||
             s == SelectionState::Workspace;
    case TargetKind::Go:
    case TargetKind::Stop:
      return s == SelectionState::Question;
    case TargetKind::Object:
    case TargetKind::BodySpot:
    case TargetKind::Action:
      return workspaceShown(s);
  }
  return false;
}

}  // namespace

QString GazeScreen::labelOf(const gaze::Target& target) const {
  switch (target.kind) {
    case TargetKind::Emergency:
      return tr("EMERGENCY\nSTOP");
    case TargetKind::Start:
      return tr("START");
    case TargetKind::Confirm:
      return tr("CONFIRM");
    case TargetKind::Cancel:
      return state() == SelectionState::Workspace ? tr("BACK") : tr("CANCEL");
    case TargetKind::Go:
      return tr("GO");
    case TargetKind::Stop:
      return tr("STOP");
    case TargetKind::Object:
    case TargetKind::BodySpot:
    case TargetKind::Action:
      break;
  }
  const QString id = QString::fromStdString(target.id);
  for (const Item& item : workspace_) {
    if (item.id == id) {
      return item.label;
    }
  }
  return id;
}

QString GazeScreen::promptText() const {
  switch (state()) {
    case SelectionState::Standby:
      return tr("Look at START to begin.");
    case SelectionState::ConfirmingStart:
      return tr("Start? Look at CONFIRM or CANCEL.");
    case SelectionState::Workspace:
      return tr("Look at what you want to reach.");
    case SelectionState::ConfirmingTarget: {
      const gaze::Target* pending = selection_.pendingTarget();
      return tr("%1? Look at CONFIRM or CANCEL.").arg(pending ? labelOf(*pending) : QString());
    }
    case SelectionState::Busy:
      return busy_message_.isEmpty() ? tr("Moving. Look at EMERGENCY STOP to stop everything.")
                                     : busy_message_;
    case SelectionState::Question:
      return question_.isEmpty() ? tr("Continue?") : question_;
    case SelectionState::EmergencyStopped:
      return tr("Emergency stop: stimulation off, brakes locked.\nThe therapist restarts the system.");
  }
  return {};
}

void GazeScreen::paintTable(QPainter& p) const {
  const QRectF area = toPixels(gaze::kWorkspaceArea);
  if (!table_image_.isNull()) {
    p.drawImage(area, table_image_);
    return;
  }
  // Placeholder: a table top seen from the user's seat, wider at the near edge.
  QPainterPath top;
  top.moveTo(area.left() + area.width() * 0.12, area.top() + area.height() * 0.30);
  top.lineTo(area.right() - area.width() * 0.12, area.top() + area.height() * 0.30);
  top.lineTo(area.right(), area.bottom());
  top.lineTo(area.left(), area.bottom());
  top.closeSubpath();
  p.setPen(QPen(QColor(120, 85, 50), 2));
  p.setBrush(QColor(160, 120, 80));
  p.drawPath(top);
  p.setPen(QColor(200, 180, 150));
  QFont small = font();
  small.setPointSizeF(font().pointSizeF() * 0.9);
  p.setFont(small);
  p.drawText(area.adjusted(6, 0, -6, -4), Qt::AlignBottom | Qt::AlignRight,
             tr("no camera image: placeholder table"));
}

void GazeScreen::paintTarget(QPainter& p, const gaze::Target& target) const {
  const QRectF r = toPixels(target.rect).adjusted(3, 3, -3, -3);
  const bool pending = selection_.pendingTarget() == &target;
  const bool active = selection_.selectable(target) || pending;
  QColor fill = fillOf(target.kind);
  if (!active) {
    fill.setAlpha(90);  // shown for orientation, not selectable now
  }
  p.setPen(pending ? QPen(QColor(255, 220, 0), 6) : QPen(fill.darker(140), 2));
  p.setBrush(fill);
  const double radius = std::min(r.width(), r.height()) * 0.15;
  p.drawRoundedRect(r, radius, radius);
  paintDwell(p, target);  // under the label, which stays readable

  const bool dark_text = gaze::isWorkspaceKind(target.kind);
  p.setPen(dark_text ? QColor(30, 30, 30) : QColor(255, 255, 255));
  QFont f = font();
  f.setBold(true);
  f.setPixelSize(std::max(10, static_cast<int>(std::min(r.height() * 0.22, r.width() * 0.12))));
  p.setFont(f);
  p.drawText(r, Qt::AlignCenter | Qt::TextWordWrap, labelOf(target));
}

void GazeScreen::paintDwell(QPainter& p, const gaze::Target& target) const {
  const gaze::DwellFeedback dwell = selection_.dwell();
  if (dwell.target != &target || dwell.fraction <= 0.0) {
    return;
  }
  // A ring that closes as the dwell runs: the user sees the selection coming and can look away.
  const QRectF r = toPixels(dwell.target->rect);
  const double d = std::min(r.width(), r.height()) * 0.8;
  const QRectF ring(r.center().x() - d / 2, r.center().y() - d / 2, d, d);
  p.setBrush(Qt::NoBrush);
  p.setPen(QPen(QColor(255, 255, 255, 90), 8));
  p.drawEllipse(ring);
  p.setPen(QPen(QColor(255, 220, 0), 8, Qt::SolidLine, Qt::FlatCap));
  p.drawArc(ring, 90 * 16, -static_cast<int>(dwell.fraction * 360.0 * 16.0));
}

void GazeScreen::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), kBackground);
  const SelectionState s = state();
  if (workspaceShown(s)) {
    paintTable(p);
  }
  for (const gaze::Target& target : selection_.targets()) {
    if (target.kind != TargetKind::Emergency && shown(s, target.kind)) {
      paintTarget(p, target);
    }
  }
  for (const gaze::Target& target : selection_.targets()) {
    if (target.kind == TargetKind::Emergency) {
      paintTarget(p, target);  // last, so nothing ever covers it
    }
  }

  // The prompt fills the top row right of the emergency icon (the whole middle when stopped).
  const QRectF prompt = s == SelectionState::EmergencyStopped
                            ? QRectF(0, height() * 0.25, width(), height() * 0.5)
                            : QRectF(width() * 0.16, 0, width() * 0.82, height() * 0.19);
  QFont f = font();
  f.setPixelSize(std::max(12, height() / 22));
  p.setFont(f);
  p.setPen(s == SelectionState::EmergencyStopped ? QColor(255, 90, 90) : kText);
  p.drawText(prompt, Qt::AlignCenter | Qt::TextWordWrap, promptText());

  if (gaze_valid_) {
    p.setPen(QPen(QColor(255, 255, 255, 160), 2));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(QPointF(gaze_.x() * width(), gaze_.y() * height()), 9, 9);
  }
}

}  // namespace reachstim
