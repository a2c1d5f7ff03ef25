#include "widgets/wizard/shoulder_page.h"

#include "widgets/indicators/screen_number.h"

#include <qcustomplot.h>

#include <QGridLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

namespace reachstim::wizard {

ShoulderPage::ShoulderPage(QWidget* parent) : SetupPage(parent) {
  setTitle(tr("Shoulder identification"));
  setSubTitle(
      tr("The medial deltoid steps from 20 % to 80 % of its range with the elevation brake released. "
         "The identified model's response is drawn over the recording; the controller is designed "
         "from it."));
  auto* layout = new QVBoxLayout(this);
  plot_ = new QCustomPlot(this);
  plot_->setObjectName("stepPlot");
  plot_->setMinimumHeight(220);
  plot_->setNotAntialiasedElements(QCP::aeAll);
  plot_->addGraph();
  plot_->graph(0)->setName(tr("measured θu"));
  plot_->graph(0)->setPen(QPen(QColor(30, 90, 200)));
  plot_->addGraph();
  plot_->graph(1)->setName(tr("identified model"));
  plot_->graph(1)->setPen(QPen(QColor(220, 100, 0), 1, Qt::DashLine));
  plot_->xAxis->setLabel(tr("time (s)"));
  plot_->yAxis->setLabel(tr("shoulder elevation (°)"));
  plot_->legend->setVisible(true);
  layout->addWidget(plot_, 1);

  progress_ = new QProgressBar(this);
  progress_->setObjectName("stepProgress");
  progress_->setRange(0, 100);
  fit_ = new QLabel(this);
  fit_->setObjectName("fitLabel");
  fit_->setWordWrap(true);
  poles_ = new QLabel(this);
  poles_->setObjectName("polesLabel");
  poles_->setWordWrap(true);
  layout->addWidget(progress_);
  layout->addWidget(fit_);
  layout->addWidget(poles_);

  auto* buttons = new QGridLayout;
  place_ = new QPushButton(tr("Move the arm to the rest pose (simulated hands)"), this);
  place_->setObjectName("placeButton");
  record_ = new QPushButton(tr("Record step response"), this);
  record_->setObjectName("recordButton");
  stop_ = new QPushButton(tr("Stop"), this);
  stop_->setObjectName("stopButton");
  accept_ = new QPushButton(tr("Accept model and controller"), this);
  accept_->setObjectName("acceptButton");
  buttons->addWidget(place_, 0, 0, 1, 2);
  buttons->addWidget(record_, 1, 0);
  buttons->addWidget(stop_, 1, 1);
  buttons->addWidget(accept_, 2, 0, 1, 2);
  layout->addLayout(buttons);
  for (QPushButton* b : {place_, record_, stop_, accept_}) {
    b->setAutoDefault(false);
  }
  connect(place_, &QPushButton::clicked, this, &ShoulderPage::placeArmRequested);
  connect(record_, &QPushButton::clicked, this, &ShoulderPage::recordRequested);
  connect(stop_, &QPushButton::clicked, this, &ShoulderPage::stopRequested);
  connect(accept_, &QPushButton::clicked, this, &ShoulderPage::acceptRequestedByTherapist);
  refresh();
}

void ShoulderPage::setModel(const ShoulderModel& model) {
  const bool wasComplete = stepComplete();
  const bool newCurves = model.time_s.size() != model_.time_s.size() || model.identified != model_.identified;
  model_ = model;
  if (newCurves) {
    plot_->graph(0)->setData(model_.time_s, model_.measured_deg, true);
    plot_->graph(1)->setData(model_.identified ? model_.time_s : QVector<double>(),
                             model_.identified ? model_.simulated_deg : QVector<double>(), true);
    plot_->rescaleAxes();
    plot_->replot(QCustomPlot::rpQueuedReplot);
  }
  refresh();
  if (wasComplete != stepComplete()) {
    emit completeChanged();
  }
}

void ShoulderPage::simulatedHandsChanged() {
  place_->setVisible(simulatedHands());
}

void ShoulderPage::refresh() {
  const bool handsBusy = model_.hands == Hands::Guiding || model_.hands == Hands::Locking;
  const bool idle = !model_.running && !handsBusy && !model_.latched && !model_.pending;
  progress_->setValue(static_cast<int>(model_.progress * 100));
  place_->setEnabled(idle);
  record_->setEnabled(idle);
  record_->setText(model_.recorded ? tr("Record again") : tr("Record step response"));
  stop_->setEnabled(model_.running);
  accept_->setEnabled(idle && model_.identified && !model_.accepted);
  if (model_.latched) {
    fit_->setText(tr("Safety stop: stimulation is off and every brake is locked. Reset in the main window."));
  } else if (model_.running) {
    fit_->setText(tr("Recording: charge %1 → %2 µC…")
                      .arg(screenNumber(model_.low_uC, 1))
                      .arg(screenNumber(model_.high_uC, 1)));
  } else if (!model_.error.isEmpty()) {
    fit_->setText(tr("Identification failed: %1. Record again.").arg(model_.error));
  } else if (model_.identified) {
    fit_->setText(tr("Fit %1 %, delay %2 samples (%3 ms); b0 = %4 rad/µC, a1 = %5, a2 = %6.%7")
                      .arg(screenNumber(model_.fit_percent, 1))
                      .arg(model_.delay)
                      .arg(model_.delay * 40)
                      .arg(screenNumber(model_.b0, 4, 'g'))
                      .arg(screenNumber(model_.a1, 4))
                      .arg(screenNumber(model_.a2, 4))
                      .arg(model_.accepted ? tr(" Accepted.") : QString()));
  } else {
    fit_->setText(tr("Place the arm at rest, then record the step response."));
  }
  QStringList poles;
  for (const auto& p : model_.poles) {
    if (std::abs(p) > 1e-9) {  // the poles at the origin are the delay's, not design choices
      poles << (std::abs(p.imag()) < 1e-9 ? screenNumber(p.real(), 3)
                                          : tr("%1 %2 %3i")
                                                .arg(screenNumber(p.real(), 3))
                                                .arg(p.imag() < 0 ? "−" : "+")
                                                .arg(screenNumber(std::abs(p.imag()), 3)));
    }
  }
  poles_->setText(model_.identified ? tr("Closed-loop poles (z): %1, and %2 at the origin")
                                          .arg(poles.join(", "))
                                          .arg(model_.poles.size() - poles.size())
                                    : QString());
}

QString ShoulderPage::summary() const {
  return model_.accepted ? tr("Shoulder model: fit %1 %, delay %2 samples")
                               .arg(screenNumber(model_.fit_percent, 1))
                               .arg(model_.delay)
                         : tr("Shoulder model: not accepted");
}

}  // namespace reachstim::wizard
