#pragma once
// "Release brakes for placement", for the wizard pages on a backend without simulated hands (a real
// exoskeleton): a toggle that asks for the brakes to be released or locked, and a line saying what the
// brakes do now and how long until they lock again by themselves. The toggle shows what the tick reports
// (setModel()), not what was clicked.
//
// Threading: GUI thread only, every method.

#include "widgets/wizard/setup_models.h"

#include <QWidget>

class QLabel;
class QPushButton;

namespace reachstim::wizard {

class PlacementControl : public QWidget {
  Q_OBJECT
 public:
  // GUI thread.
  explicit PlacementControl(QWidget* parent = nullptr);
  // GUI thread. `latched`: the safe state (nothing to release); `pending`: a click is on its way.
  void setModel(const PlacementModel& model, bool latched, bool pending);

 signals:
  void placementBrakesRequested(bool release);

 private:
  QPushButton* button_ = nullptr;
  QLabel* state_ = nullptr;
};

}  // namespace reachstim::wizard
