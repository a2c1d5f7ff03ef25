#pragma once
// Workspace coverage of the 12-pose calibration: where the hand is at each suggested pose, seen from
// above (x forward, y left) and from the side (x forward, z up), open circles for poses still to do,
// filled for recorded ones, crosses for failed ones, a ring around the selected one.
//
// Threading: GUI thread only, every method.

#include "widgets/wizard/setup_models.h"

#include <QWidget>

namespace reachstim::wizard {

class PoseCoverageView : public QWidget {
  Q_OBJECT
 public:
  // GUI thread.
  explicit PoseCoverageView(QWidget* parent = nullptr);
  // GUI thread.
  void setPoses(const QVector<PoseRow>& poses, int selected);
  QSize sizeHint() const override { return {420, 210}; }
  QSize minimumSizeHint() const override { return {200, 100}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QVector<PoseRow> poses_;
  int selected_ = -1;
};

}  // namespace reachstim::wizard
