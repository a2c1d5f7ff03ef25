#include "widgets/wizard/pose_coverage_view.h"

#include <QPainter>
#include <QPainterPath>

namespace reachstim::wizard {

namespace {
constexpr double kReach_m = 0.75;  // the drawn square spans the shoulder +- this
}  // namespace

PoseCoverageView::PoseCoverageView(QWidget* parent) : QWidget(parent) {
  setObjectName("poseCoverage");
}

void PoseCoverageView::setPoses(const QVector<PoseRow>& poses, int selected) {
  poses_ = poses;
  selected_ = selected;
  update();
}

void PoseCoverageView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().base());
  const double side = std::min(width() / 2.0, static_cast<double>(height())) - 8.0;
  const QString titles[2] = {tr("from above"), tr("from the side")};
  for (int view = 0; view < 2; ++view) {
    const QRectF box(4.0 + view * (width() / 2.0), 4.0, side, side);
    p.setPen(palette().mid().color());
    p.drawRect(box);
    p.setPen(palette().text().color());
    p.drawText(box.adjusted(4, 2, 0, 0), Qt::AlignLeft | Qt::AlignTop, titles[view]);
    // Shoulder at the box centre; x forward to the right; y (left) or z (up) upwards on screen.
    const auto toScreen = [&](double x, double v) {
      return QPointF(box.center().x() + x / kReach_m * side / 2.0,
                     box.center().y() - v / kReach_m * side / 2.0);
    };
    p.setBrush(palette().text());
    p.drawEllipse(toScreen(0, 0), 3, 3);
    for (int i = 0; i < poses_.size(); ++i) {
      const PoseRow& row = poses_[i];
      const QPointF at = toScreen(row.hand_g[0], view == 0 ? row.hand_g[1] : row.hand_g[2]);
      const QColor done(40, 150, 60);
      switch (row.state) {
        case PoseRow::State::Recorded:
          p.setPen(done);
          p.setBrush(done);
          p.drawEllipse(at, 5, 5);
          break;
        case PoseRow::State::Failed:
          p.setPen(QPen(QColor(200, 0, 0), 2));
          p.drawLine(at + QPointF(-5, -5), at + QPointF(5, 5));
          p.drawLine(at + QPointF(-5, 5), at + QPointF(5, -5));
          break;
        case PoseRow::State::Recording:
        case PoseRow::State::Pending:
          p.setPen(QPen(
              row.state == PoseRow::State::Recording ? QColor(230, 140, 0) : palette().text().color(), 1.5));
          p.setBrush(Qt::NoBrush);
          p.drawEllipse(at, 5, 5);
          break;
      }
      if (i == selected_) {
        p.setPen(QPen(QColor(30, 90, 200), 2));
        p.setBrush(Qt::NoBrush);
        p.drawEllipse(at, 9, 9);
      }
    }
  }
}

}  // namespace reachstim::wizard
