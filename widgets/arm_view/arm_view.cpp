#include "widgets/arm_view/arm_view.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace reachstim {

namespace {

// One panel: a projection of the global frame onto a screen rectangle.
struct Panel {
  QRectF rect;
  double scale = 1.0;  // px per m
  bool top = true;     // top view: forward up, left left; side view: forward right, up up

  QPointF map(const Eigen::Vector3d& p) const {
    const QPointF c = rect.center();
    return top ? QPointF(c.x() - p.y() * scale, c.y() - p.x() * scale)
               : QPointF(c.x() + p.x() * scale, c.y() - p.z() * scale);
  }
};

bool finite(const Eigen::Vector3d& v) {
  return v.allFinite();
}

// Beyond this the geometry is nonsense; drawing it would only feed the rasteriser absurd coordinates.
constexpr double kSaneReach_m = 100.0;

// Keeps a far target on the panel's edge so it still shows its direction.
QPointF clampTo(const QRectF& r, QPointF p) {
  return {std::clamp(p.x(), r.left() + 6.0, r.right() - 6.0),
          std::clamp(p.y(), r.top() + 6.0, r.bottom() - 6.0)};
}

}  // namespace

ArmView::ArmView(QWidget* parent) : QWidget(parent) {
  setObjectName("armView");
  setAttribute(Qt::WA_OpaquePaintEvent);
}

void ArmView::setArmGeometry(const ArmGeometry& geometry) {
  geometry_ = geometry;
  update();
}

void ArmView::setAngles(const JointArray& angles_rad) {
  angles_ = angles_rad;
  update();
}

void ArmView::setTarget(const Eigen::Vector3d& target_g) {
  if (target_ && target_->isApprox(target_g, 1e-9)) {
    return;  // set on every status update; repaint only when it moves
  }
  target_ = target_g;
  update();
}

void ArmView::clearTarget() {
  if (!target_) {
    return;
  }
  target_.reset();
  update();
}

void ArmView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().color(QPalette::Base));
  if (width() < 20 || height() < 20) {
    return;
  }
  painter.setRenderHint(QPainter::Antialiasing);

  double reach = geometry_.l_u + geometry_.l_f;
  if (!std::isfinite(reach) || reach <= 1e-3 || reach > kSaneReach_m) {
    reach = 0.65;  // an uncalibrated geometry still gets a sensible scale
  }
  const Eigen::Vector3d q(angles_[0], angles_[1], angles_[2]);
  ArmGeometry upper_only = geometry_;
  upper_only.l_f = 0.0;
  const Eigen::Vector3d elbow = forwardKinematics(upper_only, q);
  const Eigen::Vector3d hand = forwardKinematics(geometry_, q);
  const bool pose_ok =
      finite(elbow) && finite(hand) && elbow.norm() < kSaneReach_m && hand.norm() < kSaneReach_m;

  const bool side_by_side = width() >= height();
  const QRectF all = QRectF(rect()).adjusted(4, 4, -4, -4);
  const QRectF first = side_by_side ? QRectF(all.left(), all.top(), all.width() / 2 - 2, all.height())
                                    : QRectF(all.left(), all.top(), all.width(), all.height() / 2 - 2);
  const QRectF second =
      side_by_side ? first.translated(all.width() / 2 + 2, 0) : first.translated(0, all.height() / 2 + 2);
  const QString titles[] = {tr("Top view (forward up)"), tr("Side view (forward right)")};
  int i = 0;
  for (const QRectF& r : {first, second}) {
    const QRectF inner = r.adjusted(4, 18, -4, -4);
    Panel panel{inner, std::min(inner.width(), inner.height()) / (2.2 * reach), i == 0};
    painter.setPen(palette().color(QPalette::Mid));
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(r);
    painter.setPen(palette().color(QPalette::Text));
    painter.drawText(r.adjusted(6, 2, -6, 0), Qt::AlignTop | Qt::AlignLeft, titles[i]);
    painter.save();
    painter.setClipRect(r);

    const QPointF shoulder = panel.map(Eigen::Vector3d::Zero());
    painter.setPen(QPen(palette().color(QPalette::Midlight), 1, Qt::DotLine));
    painter.drawEllipse(shoulder, reach * panel.scale, reach * panel.scale);  // what the hand can reach

    if (pose_ok) {
      const QPointF e = panel.map(elbow);
      const QPointF h = panel.map(hand);
      painter.setPen(QPen(QColor(70, 90, 120), 7, Qt::SolidLine, Qt::RoundCap));
      painter.drawLine(shoulder, e);
      painter.setPen(QPen(QColor(100, 130, 170), 6, Qt::SolidLine, Qt::RoundCap));
      painter.drawLine(e, h);
      painter.setPen(Qt::NoPen);
      painter.setBrush(QColor(40, 40, 40));
      painter.drawEllipse(shoulder, 5, 5);
      painter.drawEllipse(e, 4, 4);
      painter.setBrush(QColor(230, 160, 60));
      painter.drawEllipse(h, 7, 7);
      if (target_ && finite(*target_)) {
        painter.setPen(QPen(QColor(200, 60, 30), 1, Qt::DashLine));
        painter.drawLine(h, clampTo(r, panel.map(*target_)));
      }
    } else {
      painter.setPen(palette().color(QPalette::Text));
      painter.drawText(r, Qt::AlignCenter, tr("no pose"));
    }
    if (target_ && finite(*target_)) {
      const QPointF t = clampTo(r, panel.map(*target_));
      painter.setPen(QPen(QColor(200, 60, 30), 2));
      painter.setBrush(Qt::NoBrush);
      painter.drawEllipse(t, 8, 8);
      painter.drawLine(t - QPointF(12, 0), t + QPointF(12, 0));
      painter.drawLine(t - QPointF(0, 12), t + QPointF(0, 12));
    }
    painter.restore();
    ++i;
  }
}

}  // namespace reachstim
