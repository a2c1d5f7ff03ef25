#include "app/gui/setup_tab.h"

#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QStackedWidget>
#include <QVBoxLayout>

namespace reachstim::gui {

SetupTab::SetupTab(SetupController& setup, TrialController& trials, const QString& exportDir, QWidget* parent)
    : QWidget(parent), setup_(setup), trials_(trials) {
  auto* layout = new QVBoxLayout(this);
  auto* bar = new QHBoxLayout;
  auto* load = new QPushButton(tr("Load an earlier set-up (calibration.json)…"), this);
  load->setObjectName("loadCalibration");
  load->setAutoDefault(false);
  lastGood_ = new QPushButton(tr("Use last good calibration"), this);
  lastGood_->setObjectName("lastGoodCalibration");
  lastGood_->setAutoDefault(false);
  lastGood_->setEnabled(false);
  lastGood_->setToolTip(
      tr("Skip the wizard: the patient's newest calibration accepted in an earlier session"));
  bar->addStretch();
  bar->addWidget(lastGood_);
  bar->addWidget(load);
  layout->addLayout(bar);

  stack_ = new QStackedWidget(this);
  wizard_ = new SetupWizard(setup_, exportDir, stack_);
  wizard_->setWindowFlags(Qt::Widget);  // a page of the main window, not a dialog of its own
  stack_->addWidget(wizard_);
  auto* donePage = new QWidget(stack_);
  auto* doneLayout = new QVBoxLayout(donePage);
  done_ = new QLabel(donePage);
  done_->setObjectName("setupDone");
  done_->setWordWrap(true);
  auto* again = new QPushButton(tr("Run the set-up again"), donePage);
  again->setObjectName("setupAgain");
  doneLayout->addWidget(done_);
  doneLayout->addWidget(again, 0, Qt::AlignLeft);
  doneLayout->addStretch();
  stack_->addWidget(donePage);
  layout->addWidget(stack_, 1);

  connect(&setup_, &SetupController::finished, this, [this](const bedside::SetupResult& result) {
    trials_.setSetup(result);
    showDone(setup_.summary().lines.join("<br>") + "<br><br>" +
             tr("Stored as %1").arg(wizard_->storedPath().toHtmlEscaped()));
    emit setupReady();
  });
  connect(wizard_, &QWizard::rejected, this,
          [this] { showDone(tr("The set-up was cancelled; the arm is held by the brakes.")); });
  connect(again, &QPushButton::clicked, this, [this] {
    wizard_->restartSetup();
    stack_->setCurrentWidget(wizard_);
    wizard_->show();
  });
  connect(lastGood_, &QPushButton::clicked, this, &SetupTab::lastGoodCalibrationRequested);
  connect(load, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Load calibration.json"), QString(),
                                                      tr("Calibration (calibration.json *.json)"));
    if (!path.isEmpty()) {
      auto loaded = loadCalibration(path);
      emit message(loaded ? tr("Loaded %1").arg(path)
                          : tr("Could not load %1: %2").arg(path, QString::fromStdString(loaded.error())));
    }
  });
}

Result<bool> SetupTab::loadCalibration(const QString& path) {
  auto loaded = trials_.loadCalibration(path);
  if (loaded) {
    showDone(tr("Set-up loaded from %1.").arg(path.toHtmlEscaped()));
    emit setupReady();
  }
  return loaded;
}

void SetupTab::useSetup(const bedside::SetupResult& setup, const QString& description) {
  trials_.setSetup(setup);
  showDone(description.toHtmlEscaped());
  emit setupReady();
}

void SetupTab::setLastGoodAvailable(bool available) {
  lastGood_->setEnabled(available);
}

void SetupTab::showDone(const QString& text) {
  done_->setText(text);
  stack_->setCurrentIndex(1);
}

}  // namespace reachstim::gui
