#include "widgets/wizard/placement_control.h"

#include "widgets/indicators/screen_number.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

namespace reachstim::wizard {

PlacementControl::PlacementControl(QWidget* parent) : QWidget(parent) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  button_ = new QPushButton(tr("Release brakes for placement"), this);
  button_->setObjectName("releaseBrakesButton");
  button_->setCheckable(true);
  button_->setAutoDefault(false);
  state_ = new QLabel(this);
  state_->setObjectName("placementLabel");
  state_->setWordWrap(true);
  layout->addWidget(button_);
  layout->addWidget(state_, 1);
  connect(button_, &QPushButton::clicked, this,
          [this](bool checked) { emit placementBrakesRequested(checked); });
  setModel({}, false, false);
}

void PlacementControl::setModel(const PlacementModel& model, bool latched, bool pending) {
  button_->setChecked(model.released);
  button_->setText(model.released ? tr("Lock brakes (arm placed)") : tr("Release brakes for placement"));
  // Locking is always allowed; releasing only when nothing else holds the arm.
  button_->setEnabled(model.released || (!latched && !pending));
  if (latched) {
    state_->setText(tr("Brakes locked (safety stop)."));
  } else if (model.released) {
    state_->setText(
        tr("<b>Brakes released:</b> move the arm by hand. They lock again in %1 s, or press Lock.")
            .arg(screenNumber(model.remaining_s, 0)));
  } else if (model.timedOut) {
    state_->setText(tr("Brakes locked again after the time-out: release them again to go on."));
  } else {
    state_->setText(tr("Brakes locked."));
  }
}

}  // namespace reachstim::wizard
