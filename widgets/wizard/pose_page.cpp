#include "widgets/wizard/pose_page.h"

#include "widgets/indicators/screen_number.h"
#include "widgets/wizard/placement_control.h"
#include "widgets/wizard/pose_coverage_view.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace reachstim::wizard {

namespace {

QString stateText(const PoseRow& row) {
  if (row.handHeld && row.state == PoseRow::State::Failed) {
    return PosePage::tr("brakes cannot hold it: hold it and redo");
  }
  switch (row.state) {
    case PoseRow::State::Pending:
      return PosePage::tr("to do");
    case PoseRow::State::Recording:
      return PosePage::tr("recording…");
    case PoseRow::State::Recorded:
      return PosePage::tr("recorded");
    case PoseRow::State::Failed:
      return PosePage::tr("failed: redo");
  }
  return {};
}

}  // namespace

PosePage::PosePage(QWidget* parent) : SetupPage(parent) {
  setTitle(tr("Kinematic calibration"));
  setSubTitle(
      tr("Place the unlocked arm at each suggested pose, then let go: the brakes hold it while it records, "
         "with the arm's weight resting in the shells as in use. Twelve poses fit the arm lengths and the "
         "camera's position (nine parameters)."));
  auto* layout = new QVBoxLayout(this);
  auto* top = new QHBoxLayout;
  table_ = new QTableWidget(0, 4, this);
  table_->setObjectName("poseTable");
  table_->setHorizontalHeaderLabels({tr("θu"), tr("φu"), tr("θf"), tr("State")});
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  connect(table_, &QTableWidget::currentCellChanged, this, [this](int row) {
    if (row >= 0) {
      selected_ = row;
      refresh();
    }
  });
  top->addWidget(table_, 3);
  coverage_ = new PoseCoverageView(this);
  top->addWidget(coverage_, 4);
  layout->addLayout(top);

  next_ = new QLabel(this);
  next_->setObjectName("nextLabel");
  next_->setWordWrap(true);
  fit_ = new QLabel(this);
  fit_->setObjectName("fitLabel");
  fit_->setWordWrap(true);
  layout->addWidget(next_);
  layout->addWidget(fit_);

  auto* buttons = new QHBoxLayout;
  guide_ = new QPushButton(tr("Move the arm there (simulated hands)"), this);
  guide_->setObjectName("guideButton");
  record_ = new QPushButton(tr("Record pose"), this);
  record_->setObjectName("recordButton");
  for (QPushButton* b : {guide_, record_}) {
    b->setAutoDefault(false);
    buttons->addWidget(b);
  }
  layout->addLayout(buttons);
  placement_ = new PlacementControl(this);
  layout->addWidget(placement_);
  connect(guide_, &QPushButton::clicked, this, [this] { emit guideRequested(selected_); });
  connect(placement_, &PlacementControl::placementBrakesRequested, this, &PosePage::placementBrakesRequested);
  connect(record_, &QPushButton::clicked, this, [this] { emit recordRequested(selected_); });
  simulatedHandsChanged();
  refresh();
}

void PosePage::selectPose(int pose) {
  if (pose >= 0 && pose < table_->rowCount()) {
    table_->setCurrentCell(pose, 0);
  }
}

void PosePage::setModel(const PoseModel& model) {
  const bool wasComplete = stepComplete();
  const bool rowsChanged = model.poses.size() != model_.poses.size();
  const bool selectedWasRecording = model_.recording >= 0 && model_.recording == selected_;
  model_ = model;
  if (rowsChanged) {
    table_->setRowCount(static_cast<int>(model_.poses.size()));
    for (int row = 0; row < model_.poses.size(); ++row) {
      for (int col = 0; col < 4; ++col) {
        const auto& s = model_.poses[row].suggested_deg;
        table_->setItem(
            row, col,
            new QTableWidgetItem(col < 3 ? tr("%1°").arg(screenNumber(s[static_cast<std::size_t>(col)], 0))
                                         : QString()));
      }
    }
    table_->setCurrentCell(std::max(model_.next, 0), 0);
  } else if (selectedWasRecording && model_.recording < 0 && model_.next >= 0 &&
             model_.poses[selected_].state == PoseRow::State::Recorded) {
    selectPose(model_.next);  // recorded: on to the next pose to do
  }
  refresh();
  if (wasComplete != stepComplete()) {
    emit completeChanged();
  }
}

void PosePage::simulatedHandsChanged() {
  guide_->setVisible(simulatedHands());
  placement_->setVisible(!simulatedHands());
}

void PosePage::refresh() {
  for (int row = 0; row < model_.poses.size() && row < table_->rowCount(); ++row) {
    table_->item(row, 3)->setText(stateText(model_.poses[row]));
  }
  coverage_->setPoses(model_.poses, selected_);
  const bool valid = selected_ >= 0 && selected_ < model_.poses.size();
  const bool handsBusy = model_.hands == Hands::Guiding || model_.hands == Hands::Locking;
  const bool idle = model_.recording < 0 && !handsBusy && !model_.latched && !model_.pending;
  const bool redo = valid && model_.poses[selected_].state == PoseRow::State::Recorded;
  guide_->setEnabled(valid && idle);
  record_->setEnabled(valid && idle);
  record_->setText(redo ? tr("Redo pose %1").arg(selected_ + 1) : tr("Record pose %1").arg(selected_ + 1));
  placement_->setModel(model_.placement, model_.latched, model_.pending);
  if (model_.latched) {
    next_->setText(tr("Safety stop: every brake is locked. Reset in the main window."));
  } else if (model_.recording >= 0) {
    next_->setText(
        model_.poses[model_.recording].handHeld
            ? tr("Recording pose %1: hold the arm still…").arg(model_.recording + 1)
            : tr("Recording pose %1: hands off, the brakes hold the arm…").arg(model_.recording + 1));
  } else if (valid) {
    const auto& s = model_.poses[selected_].suggested_deg;
    next_->setText(tr("Next: pose %1 of %2 — shoulder elevation %3°, rotation %4°, elbow %5°.")
                       .arg(selected_ + 1)
                       .arg(model_.poses.size())
                       .arg(screenNumber(s[0], 0))
                       .arg(screenNumber(s[1], 0))
                       .arg(screenNumber(s[2], 0)));
  }
  if (!model_.fitError.isEmpty()) {
    fit_->setText(tr("Fit refused: %1").arg(model_.fitError));
    fit_->setStyleSheet("color: #b00000;");
  } else if (model_.hasFit) {
    const bool high = model_.rms_m > model_.rmsWarning_m;
    fit_->setText(tr("Fit: RMS %1 cm%2 — upper arm %3 cm, forearm %4 cm, humeral rotation %5°.")
                      .arg(screenNumber(model_.rms_m * 100, 2))
                      .arg(high ? tr(" (above %1 cm: check the tracker and redo the worst poses)")
                                      .arg(screenNumber(model_.rmsWarning_m * 100, 1))
                                : QString())
                      .arg(screenNumber(model_.upperArm_m * 100, 1))
                      .arg(screenNumber(model_.forearm_m * 100, 1))
                      .arg(screenNumber(model_.humeralRotation_deg, 0)));
    fit_->setStyleSheet(high ? "color: #b06000; font-weight: bold;" : QString());
  } else {
    fit_->setText(tr("The fit runs once every pose is recorded."));
    fit_->setStyleSheet(QString());
  }
}

QString PosePage::summary() const {
  return model_.hasFit ? tr("Kinematic calibration: RMS %1 cm over %2 poses")
                             .arg(screenNumber(model_.rms_m * 100, 2))
                             .arg(model_.poses.size())
                       : tr("Kinematic calibration: not complete");
}

}  // namespace reachstim::wizard
