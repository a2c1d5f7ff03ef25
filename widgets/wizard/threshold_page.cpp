#include "widgets/wizard/threshold_page.h"

#include "widgets/indicators/screen_number.h"

#include <QGridLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace reachstim::wizard {

namespace {

QString muscleName(Muscle m) {
  switch (m) {
    case Muscle::Biceps:
      return ThresholdPage::tr("Biceps");
    case Muscle::DeltoidAnterior:
      return ThresholdPage::tr("Deltoid, anterior");
    case Muscle::DeltoidPosterior:
      return ThresholdPage::tr("Deltoid, posterior");
    case Muscle::DeltoidMedial:
      return ThresholdPage::tr("Deltoid, medial");
  }
  return {};
}

QString movement(Muscle m) {
  switch (m) {
    case Muscle::Biceps:
      return ThresholdPage::tr("elbow flexion");
    case Muscle::DeltoidAnterior:
      return ThresholdPage::tr("rotation inwards");
    case Muscle::DeltoidPosterior:
      return ThresholdPage::tr("rotation outwards");
    case Muscle::DeltoidMedial:
      return ThresholdPage::tr("shoulder elevation");
  }
  return {};
}

QString charge(double uC) {
  return ThresholdPage::tr("%1 µC").arg(screenNumber(uC, 1));
}

}  // namespace

ThresholdPage::ThresholdPage(QWidget* parent) : SetupPage(parent) {
  setTitle(tr("Stimulation thresholds"));
  setSubTitle(
      tr("For each muscle: place the arm, start the slow ramp, press \"Motion visible\" at the first "
         "visible contraction and \"Maximum tolerated\" when the patient says it is enough."));
  auto* layout = new QVBoxLayout(this);
  table_ = new QTableWidget(static_cast<int>(kMuscleCount), 4, this);
  table_->setObjectName("thresholdTable");
  table_->setHorizontalHeaderLabels({tr("Muscle"), tr("Moves"), tr("Onset"), tr("Maximum")});
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->verticalHeader()->hide();
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  for (int row = 0; row < static_cast<int>(kMuscleCount); ++row) {
    const Muscle m = kThresholdOrder[static_cast<std::size_t>(row)];
    table_->setItem(row, 0, new QTableWidgetItem(muscleName(m)));
    table_->setItem(row, 1, new QTableWidgetItem(movement(m)));
    table_->setItem(row, 2, new QTableWidgetItem(tr("—")));
    table_->setItem(row, 3, new QTableWidgetItem(tr("—")));
  }
  connect(table_, &QTableWidget::currentCellChanged, this, [this](int row) {
    if (row >= 0 && row < static_cast<int>(kMuscleCount)) {
      selected_ = static_cast<int>(index(kThresholdOrder[static_cast<std::size_t>(row)]));
      refresh();
    }
  });
  layout->addWidget(table_);

  auto* live = new QGridLayout;
  charge_ = new QProgressBar(this);
  charge_->setObjectName("chargeBar");
  charge_->setRange(0, 400);
  charge_->setFormat(tr("%v / 400 (0.1 µC)"));
  moved_ = new QLabel(this);
  moved_->setObjectName("movedLabel");
  patient_ = new QLabel(this);
  patient_->setObjectName("patientLabel");
  hint_ = new QLabel(this);
  hint_->setObjectName("hintLabel");
  hint_->setWordWrap(true);
  live->addWidget(new QLabel(tr("Charge:"), this), 0, 0);
  live->addWidget(charge_, 0, 1);
  live->addWidget(moved_, 1, 1);
  live->addWidget(patient_, 2, 1);
  live->addWidget(hint_, 3, 0, 1, 2);
  layout->addLayout(live);

  auto* buttons = new QGridLayout;
  place_ = new QPushButton(tr("Move the arm into position (simulated hands)"), this);
  place_->setObjectName("placeButton");
  start_ = new QPushButton(tr("Start ramp"), this);
  start_->setObjectName("startButton");
  visible_ = new QPushButton(tr("Motion visible"), this);
  visible_->setObjectName("visibleButton");
  maximum_ = new QPushButton(tr("Maximum tolerated"), this);
  maximum_->setObjectName("maximumButton");
  stop_ = new QPushButton(tr("Stop"), this);
  stop_->setObjectName("stopButton");
  buttons->addWidget(place_, 0, 0, 1, 2);
  buttons->addWidget(start_, 1, 0);
  buttons->addWidget(stop_, 1, 1);
  buttons->addWidget(visible_, 2, 0);
  buttons->addWidget(maximum_, 2, 1);
  layout->addLayout(buttons);
  for (QPushButton* b : {place_, start_, visible_, maximum_, stop_}) {
    b->setAutoDefault(false);  // Return must not start a ramp
  }

  connect(place_, &QPushButton::clicked, this, [this] { emit placeArmRequested(selected_); });
  connect(start_, &QPushButton::clicked, this, [this] { emit startRequested(selected_); });
  connect(visible_, &QPushButton::clicked, this, &ThresholdPage::motionVisibleRequested);
  connect(maximum_, &QPushButton::clicked, this, &ThresholdPage::maximumToleratedRequested);
  connect(stop_, &QPushButton::clicked, this, &ThresholdPage::stopRequested);
  table_->setCurrentCell(0, 0);
  refresh();
}

void ThresholdPage::selectMuscle(int muscle) {
  for (int row = 0; row < static_cast<int>(kMuscleCount); ++row) {
    if (static_cast<int>(index(kThresholdOrder[static_cast<std::size_t>(row)])) == muscle) {
      table_->setCurrentCell(row, 0);
    }
  }
}

void ThresholdPage::setModel(const ThresholdModel& model) {
  const bool wasRamping = model_.rampingMuscle >= 0;
  const bool wasComplete = stepComplete();
  model_ = model;
  if (wasRamping && model_.rampingMuscle < 0 && model_.maximumFound[static_cast<std::size_t>(selected_)]) {
    for (Muscle m : kThresholdOrder) {  // done with this one: on to the next unfinished muscle
      if (!model_.maximumFound[index(m)]) {
        selectMuscle(static_cast<int>(index(m)));
        break;
      }
    }
  }
  refresh();
  if (wasComplete != stepComplete()) {
    emit completeChanged();
  }
}

void ThresholdPage::simulatedHandsChanged() {
  place_->setVisible(simulatedHands());
}

void ThresholdPage::refresh() {
  for (int row = 0; row < static_cast<int>(kMuscleCount); ++row) {
    const std::size_t m = index(kThresholdOrder[static_cast<std::size_t>(row)]);
    table_->item(row, 2)->setText(model_.onsetFound[m] ? charge(model_.values[m].threshold_uC) : tr("—"));
    // A maximum set where the muscle slipped its locked brake is marked: the muscle is stronger than
    // the brake at that charge, so the controllers never ask for more (docs/SAFETY.md).
    const QString maximum = model_.maximumFound[m] ? charge(model_.values[m].max_uC) : tr("—");
    table_->item(row, 3)->setText(
        model_.maximumFound[m] && model_.brakeLimited[m] ? tr("%1 (brake)").arg(maximum) : maximum);
  }
  const bool ramping = model_.rampingMuscle >= 0;
  const bool handsBusy = model_.hands == Hands::Guiding || model_.hands == Hands::Locking;
  const bool idle = !ramping && !handsBusy && !model_.latched && !model_.pending;
  charge_->setRange(0, static_cast<int>(model_.searchLimit_uC * 10));
  charge_->setValue(ramping ? static_cast<int>(model_.charge_uC * 10) : 0);
  charge_->setFormat(ramping ? charge(model_.charge_uC) : tr("no stimulation"));
  const QString moved =
      tr("Joint moved %1° in the muscle's direction").arg(screenNumber(model_.moved_deg, 1));
  moved_->setText(!ramping                    ? QString()
                  : model_.contractionVisible ? tr("%1; the muscle visibly contracts.").arg(moved)
                                              : moved);
  patient_->setText(model_.patientSaysMax ? tr("The patient says: \"That is enough.\"") : QString());
  patient_->setStyleSheet(model_.patientSaysMax ? "color: #b00000; font-weight: bold;" : QString());
  if (model_.latched) {
    hint_->setText(
        tr("Safety stop: stimulation is off and every brake is locked. Reset in the main window."));
  } else if (handsBusy) {
    hint_->setText(tr("The therapist is moving the arm…"));
  } else if (model_.holding && ramping) {
    hint_->setText(
        tr("The contraction is seen: the brake holds the joint while the ramp goes on to the "
           "maximum tolerated charge."));
  } else if (model_.atSearchLimit && ramping) {
    hint_->setText(tr("The search limit is reached: press \"Maximum tolerated\" or Stop."));
  } else if (model_.complete) {
    hint_->setText(tr("All muscles done. Redo one by selecting it, or go on."));
  } else if (model_.maximumFound[static_cast<std::size_t>(selected_)] &&
             model_.brakeLimited[static_cast<std::size_t>(selected_)]) {
    hint_->setText(
        tr("The ramp ended where the muscle began to push the joint through its locked brake: "
           "that charge is its maximum (marked \"brake\")."));
  } else {
    hint_->setText(tr("Selected: %1.").arg(muscleName(kAllMuscles[static_cast<std::size_t>(selected_)])));
  }
  place_->setEnabled(idle);
  start_->setEnabled(idle);
  visible_->setEnabled(ramping && !model_.pending &&
                       !model_.onsetFound[static_cast<std::size_t>(model_.rampingMuscle)]);
  maximum_->setEnabled(ramping && !model_.pending);
  stop_->setEnabled(ramping);
}

QString ThresholdPage::summary() const {
  if (!model_.complete) {
    return tr("Thresholds: not complete");
  }
  QStringList parts;
  for (Muscle m : kThresholdOrder) {
    parts << tr("%1 %2–%3 µC")
                 .arg(muscleName(m))
                 .arg(screenNumber(model_.values[index(m)].threshold_uC, 1))
                 .arg(screenNumber(model_.values[index(m)].max_uC, 1));
  }
  return tr("Thresholds: %1").arg(parts.join(", "));
}

}  // namespace reachstim::wizard
