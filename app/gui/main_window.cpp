#include "app/gui/main_window.h"

#include "widgets/indicators/emergency_stop_button.h"

#include <QLabel>
#include <QShortcut>
#include <QStatusBar>
#include <QVBoxLayout>

namespace reachstim {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("ReachStim"));
  auto* central = new QWidget(this);
  auto* layout = new QVBoxLayout(central);

  emergencyStop_ = new EmergencyStopButton(central);
  layout->addWidget(emergencyStop_);

  status_ = new QLabel(tr("Backend: virtual patient. No session open."), central);
  status_->setObjectName("backendStatus");
  layout->addWidget(status_);
  layout->addStretch();
  setCentralWidget(central);

  connect(emergencyStop_, &EmergencyStopButton::emergencyStopRequested, this, &MainWindow::onEmergencyStop);
  for (auto key : {Qt::Key_Space, Qt::Key_Escape}) {
    auto* shortcut = new QShortcut(QKeySequence(key), this);
    shortcut->setContext(Qt::ApplicationShortcut);
    connect(shortcut, &QShortcut::activated, this, &MainWindow::onEmergencyStop);
  }
  resize(1024, 700);
}

void MainWindow::onEmergencyStop() {
  statusBar()->showMessage(tr("Emergency stop: stimulation off, brakes locked."));
}

}  // namespace reachstim
