#include "widgets/wizard/teach_in_page.h"

#include "widgets/indicators/screen_number.h"
#include "widgets/wizard/placement_control.h"

#include <QGridLayout>
#include <QLabel>
#include <QPushButton>

namespace reachstim::wizard {

TeachInPage::TeachInPage(QWidget* parent) : SetupPage(parent) {
  setTitle(tr("Teach-in"));
  setSubTitle(
      tr("Put the arm where the hand reaches the mouth, and where it rests on the table; each is "
         "recorded with the brakes holding the arm."));
  auto* layout = new QGridLayout(this);
  const QString names[2] = {tr("rest"), tr("mouth")};
  const char* ids[2] = {"rest", "mouth"};
  for (int pose : {kMouth, kRest}) {
    const int row = pose == kMouth ? 0 : 1;
    guide_[pose] =
        new QPushButton(tr("Move the arm to the %1 pose (simulated hands)").arg(names[pose]), this);
    guide_[pose]->setObjectName(QString("guide_%1").arg(ids[pose]));
    teach_[pose] = new QPushButton(tr("Teach %1 here").arg(names[pose]), this);
    teach_[pose]->setObjectName(QString("teach_%1").arg(ids[pose]));
    state_[pose] = new QLabel(this);
    state_[pose]->setObjectName(QString("state_%1").arg(ids[pose]));
    state_[pose]->setWordWrap(true);  // the holding check's message is a sentence
    for (QPushButton* b : {guide_[pose], teach_[pose]}) {
      b->setAutoDefault(false);
    }
    layout->addWidget(guide_[pose], row, 0);
    layout->addWidget(teach_[pose], row, 1);
    layout->addWidget(state_[pose], row, 2);
    connect(guide_[pose], &QPushButton::clicked, this, [this, pose] { emit guideRequested(pose); });
    connect(teach_[pose], &QPushButton::clicked, this, [this, pose] { emit teachRequested(pose); });
  }
  placement_ = new PlacementControl(this);
  layout->addWidget(placement_, 2, 0, 1, 3);
  connect(placement_, &PlacementControl::placementBrakesRequested, this,
          &TeachInPage::placementBrakesRequested);
  layout->setRowStretch(3, 1);
  simulatedHandsChanged();
  refresh();
}

void TeachInPage::setModel(const TeachInModel& model) {
  const bool wasComplete = stepComplete();
  model_ = model;
  refresh();
  if (wasComplete != stepComplete()) {
    emit completeChanged();
  }
}

void TeachInPage::simulatedHandsChanged() {
  for (QPushButton* b : guide_) {
    b->setVisible(simulatedHands());
  }
  placement_->setVisible(!simulatedHands());
}

void TeachInPage::refresh() {
  const bool handsBusy = model_.hands == Hands::Guiding || model_.hands == Hands::Locking;
  const bool idle = model_.teaching < 0 && !handsBusy && !model_.latched && !model_.pending;
  placement_->setModel(model_.placement, model_.latched, model_.pending);
  for (int pose : {kRest, kMouth}) {
    guide_[pose]->setEnabled(idle);
    teach_[pose]->setEnabled(idle);
    const auto& a = model_.angles_deg[static_cast<std::size_t>(pose)];
    const QString& cannotHold = model_.cannotHold[static_cast<std::size_t>(pose)];
    state_[pose]->setText(model_.teaching == pose ? tr("recording…")
                          : model_.taught[pose]   ? tr("θu %1°, φu %2°, θf %3°")
                                                      .arg(screenNumber(a[0], 1))
                                                      .arg(screenNumber(a[1], 1))
                                                      .arg(screenNumber(a[2], 1))
                          : !cannotHold.isEmpty() ? tr("Not taught: %1").arg(cannotHold)
                                                  : tr("not taught"));
  }
}

QString TeachInPage::summary() const {
  return stepComplete() ? tr("Rest and mouth poses taught") : tr("Teach-in: not complete");
}

}  // namespace reachstim::wizard
