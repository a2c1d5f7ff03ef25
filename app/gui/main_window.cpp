#include "app/gui/main_window.h"

#include "app/bedside/activity.h"
#include "app/gui/camera_feed.h"
#include "app/gui/device_status.h"
#include "app/gui/fault_drill_dialog.h"
#include "app/gui/gaze_link.h"
#include "app/gui/gui_recording.h"
#include "app/gui/progress_tab.h"
#include "app/gui/recording_panel.h"
#include "app/gui/results_panel.h"
#include "app/gui/setup_controller.h"
#include "app/gui/setup_tab.h"
#include "app/gui/task_texts.h"
#include "app/gui/trial_controller.h"
#include "app/gui/trial_panel.h"
#include "app/link/link_listener.h"
#include "engine/kinematics/arm_geometry.h"
#include "widgets/arm_view/arm_view.h"
#include "widgets/gaze/gaze_screen.h"
#include "widgets/indicators/elided_label.h"
#include "widgets/indicators/emergency_stop_button.h"
#include "widgets/indicators/screen_number.h"
#include "widgets/plots/monitor_view.h"

#include <QCloseEvent>
#include <QDateTime>
#include <QHBoxLayout>
#include <QMenuBar>
#include <QLabel>
#include <QPushButton>
#include <QShortcut>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>
#include <QVBoxLayout>

namespace reachstim::gui {

MainWindow::MainWindow(settings::AppSettings& settings, const gui::BedsideOptions& options,
                       bedside::Backends backends, QWidget* parent)
    : QMainWindow(parent),
      settings_(settings),
      controller_(std::make_unique<gui::BedsideController>(std::move(backends), options)) {
  setWindowTitle(tr("ReachStim"));
  setup_ = new gui::SetupController(*controller_, this);
  trials_ = new gui::TrialController(*controller_, this);
  records_ = new gui::SessionRecords(options.database, this);
  recording_ = new gui::GuiRecording(*records_, *controller_, *trials_, *setup_, this);

  auto* central = new QWidget(this);
  auto* layout = new QVBoxLayout(central);
  layout->addWidget(buildHeader());

  auto* splitter = new QSplitter(Qt::Horizontal, central);
  tabs_ = new QTabWidget(splitter);
  tabs_->setObjectName("sessionSteps");
  setupTab_ = new gui::SetupTab(*setup_, *trials_, settings_.exportDirectory(), tabs_);
  trialPanel_ = new gui::TrialPanel(*trials_, options.seed, tabs_);
  results_ = new gui::ResultsPanel(*trials_, settings_, tabs_);
  tabs_->addTab(setupTab_, tr("1  Set-up"));
  tabs_->addTab(trialPanel_, tr("2  Task trial"));
  tabs_->addTab(results_, tr("3  Results"));
  progress_ = new gui::ProgressTab(*records_, tabs_);
  tabs_->addTab(progress_, tr("4  Progress"));
  connect(tabs_, &QTabWidget::currentChanged, this, [this](int index) {
    if (index == kProgressTab) {
      progress_->refresh();  // the trials recorded since it was last shown
    }
  });
  auto* live = new QSplitter(Qt::Vertical, splitter);
  monitor_ = new plots::MonitorView(live);
  monitor_->setWindowSeconds(settings_.monitorWindowSeconds());
  armView_ = new ArmView(live);
  live->setStretchFactor(0, 3);
  live->setStretchFactor(1, 1);
  splitter->setStretchFactor(0, 1);
  splitter->setStretchFactor(1, 1);
  layout->addWidget(splitter, 1);
  setCentralWidget(central);
  buildMenus();

  connect(emergencyStop_, &EmergencyStopButton::emergencyStopRequested, this,
          [this] { onEmergencyStop(EStopSource::Button); });
  for (auto key : {Qt::Key_Space, Qt::Key_Escape}) {
    auto* shortcut = new QShortcut(QKeySequence(key), this);
    shortcut->setContext(Qt::ApplicationShortcut);  // also while the wizard or a table has the focus
    connect(shortcut, &QShortcut::activated, this, [this] { onEmergencyStop(EStopSource::Keyboard); });
  }
  connect(reset_, &QPushButton::clicked, this, [this] {
    controller_->therapistReset();
    statusBar()->showMessage(tr("Safe state reset by the therapist."), 5000);
  });
  const auto show = [this](const QString& text) { statusBar()->showMessage(text); };
  connect(setupTab_, &gui::SetupTab::message, this, show);
  connect(trialPanel_, &gui::TrialPanel::message, this, show);
  connect(results_, &gui::ResultsPanel::message, this, show);
  connect(progress_, &gui::ProgressTab::message, this, show);
  connect(recording_, &gui::GuiRecording::message, this, show);
  connect(recording_, &gui::GuiRecording::viewChanged, this,
          [this] { setupTab_->setLastGoodAvailable(recording_->view().lastGoodAvailable); });
  connect(setupTab_, &gui::SetupTab::lastGoodCalibrationRequested, this, [this, show] {
    auto setup = records_->loadLastGoodCalibration();
    if (!setup) {
      show(tr("No calibration loaded: %1").arg(QString::fromStdString(setup.error())));
      return;
    }
    setupTab_->useSetup(*setup, tr("Set-up from the patient's last good calibration (database)."));
  });
  connect(setupTab_, &gui::SetupTab::setupReady, this, [this] {
    armView_->setArmGeometry(trials_->setup().kinematics.params.arm);
    trialPanel_->refresh();
    tabs_->setCurrentIndex(kTrialTab);
  });
  connect(trials_, &gui::TrialController::trialFinished, this, [this](const trials::TrialRecord& record) {
    statusBar()->showMessage(tr("Trial %1 %2: %3 movements.")
                                 .arg(record.trial)
                                 .arg(gui::trialOutcomeText(record.outcome))
                                 .arg(record.movements.size()));
  });
  connect(trialPanel_, &gui::TrialPanel::gazeScreenRequested, this, &MainWindow::showGazeScreen);
  connect(controller_.get(), &gui::BedsideController::telemetryAppended, this, &MainWindow::onTelemetry);
  connect(controller_.get(), &gui::BedsideController::eventsAppended, this, &MainWindow::onEvents);
  connect(controller_.get(), &gui::BedsideController::statusChanged, this, &MainWindow::onStatus);
  connect(controller_.get(), &gui::BedsideController::activityStarted, this, &MainWindow::onActivityStarted);
  connect(controller_.get(), &gui::BedsideController::drained, monitor_, &plots::MonitorView::refresh);
  // The devices' own reports, a few times a second (each takes the device's lock for a string copy).
  auto* devicePoll = new QTimer(this);
  devicePoll->setInterval(kDevicePollMs);
  connect(devicePoll, &QTimer::timeout, this, &MainWindow::pollDevices);
  devicePoll->start();
  reports_ = gui::pollReports(controller_->backends().reporters);

  resize(1400, 900);
  if (const QByteArray geometry = settings_.windowGeometry(); !geometry.isEmpty()) {
    restoreGeometry(geometry);
  }
  if (const QByteArray state = settings_.windowState(); !state.isEmpty()) {
    restoreState(state);
  }
  onStatus();
}

MainWindow::~MainWindow() {
  if (link_) {
    link_->setStandingStop(nullptr);  // the controller's stop goes with this window; the trial lets go below
  }
  // Explicit order: the views and sessions go before the controller, which stops the tick and only then
  // lets the patient and the activities go (members are destroyed before Qt deletes the children).
  gazeScreen_.reset();
  delete centralWidget();
  delete recording_;  // an open trial is closed as interrupted while its activity still exists
  delete trials_;
  delete setup_;
}

QWidget* MainWindow::buildHeader() {
  auto* header = new QWidget(this);
  auto* row = new QHBoxLayout(header);
  row->setContentsMargins(0, 0, 0, 0);
  auto* info = new QVBoxLayout;
  session_ = new ElidedLabel(Qt::ElideRight, header);  // the patient's entry can be long
  session_->setObjectName("sessionLabel");
  const auto& options = controller_->options();
  const QString mode = controller_->realTime()
                           ? tr("real time, 25 Hz")
                           : tr("fast mode, %1× real time").arg(screenNumber(options.fast_factor, 0));
  session_->setText(tr("<b>Patient:</b> %1 (virtual patient, seed %2) &nbsp; <b>Session:</b> %3 &nbsp; "
                       "<b>Loop:</b> %4")
                        .arg(options.subject)
                        .arg(options.seed)
                        .arg(QDateTime::currentDateTime().toString("yyyy-MM-dd hh:mm"))
                        .arg(mode));
  devices_ = new gui::DeviceStatusPanel(header);
  info->addWidget(session_);
  info->addWidget(devices_);
  recordingPanel_ = new gui::RecordingPanel(*recording_, header);
  info->addWidget(recordingPanel_);
  // The fatigue watch's warning (engine/motion/fatigue_watch.h), until the shoulder is identified again.
  fatigueBanner_ = new QLabel(header);
  fatigueBanner_->setObjectName("fatigueBanner");
  fatigueBanner_->setWordWrap(true);
  fatigueBanner_->setStyleSheet("QLabel { background: #fff0c0; border: 1px solid #e0a000; padding: 4px; }");
  fatigueBanner_->hide();
  info->addWidget(fatigueBanner_);
  row->addLayout(info, 1);
  auto* stopColumn = new QVBoxLayout;
  emergencyStop_ = new EmergencyStopButton(header);
  emergencyStop_->setAutoDefault(false);
  reset_ = new QPushButton(tr("Reset safe state (therapist)"), header);
  reset_->setObjectName("resetButton");
  reset_->setAutoDefault(false);
  stopColumn->addWidget(emergencyStop_);
  stopColumn->addWidget(reset_);
  row->addLayout(stopColumn);
  return header;
}

void MainWindow::setLink(link::LinkListener* link) {
  link_ = link;
  trials_->setCommander(link);
  if (link) {
    link->setStandingStop(&controller_->emergencyStopFlag());
  }
}

void MainWindow::buildMenus() {
  QMenu* training = menuBar()->addMenu(tr("&Training"));
  faultDrillAction_ = training->addAction(tr("&Fault drill…"), this, &MainWindow::showFaultDrill);
  faultDrillAction_->setObjectName("faultDrillAction");
  faultDrillAction_->setEnabled(controller_->faultDrillAvailable());
  faultDrillAction_->setStatusTip(controller_->faultDrillAvailable()
                                      ? tr("Break the virtual patient on purpose, to rehearse the safe stop.")
                                      : tr("Fault drills need the virtual patient; real devices cannot break "
                                           "on request."));
}

void MainWindow::showFaultDrill() {
  if (!controller_->faultDrillAvailable()) {
    return;
  }
  if (!faultDrill_) {
    faultDrill_ = new gui::FaultDrillDialog(*controller_, this);
    connect(faultDrill_, &gui::FaultDrillDialog::message, this,
            [this](const QString& text) { statusBar()->showMessage(text); });
  }
  faultDrill_->show();
  faultDrill_->raise();
}

void MainWindow::showGazeScreen() {
  if (!gazeScreen_) {
    gazeScreen_ = std::make_unique<GazeScreen>();
    gazeScreen_->setWindowTitle(tr("ReachStim — gaze screen"));
    gazeLink_ =
        new gui::GazeLink(*gazeScreen_, *trials_, *controller_, settings_, gazeSource_, gazeScreen_.get());
    connect(gazeLink_, &gui::GazeLink::taskRequested, trialPanel_, &gui::TrialPanel::runFromGaze);
    connect(gazeLink_, &gui::GazeLink::message, this,
            [this](const QString& text) { statusBar()->showMessage(text); });
    connect(gazeScreen_.get(), &GazeScreen::emergencyStopRequested, this,
            [this] { onEmergencyStop(EStopSource::GazeIcon); });
    if (const CameraView* camera = controller_->backends().camera) {
      new gui::CameraFeed(*camera, *gazeScreen_, gazeScreen_.get());  // the workspace as the camera sees it
    }
  }
  gazeScreen_->show();
  gazeScreen_->raise();
  onStatus();
}

void MainWindow::onEmergencyStop(EStopSource source) {
  lastStopTick_ = controller_->emergencyStop(source);
  statusBar()->showMessage(
      tr("Emergency stop (%1): stimulation off, brakes locked. Reset needs the therapist.")
          .arg(emergencyStopSourceText(source)));
  if (gazeLink_) {
    gazeLink_->sync();
  }
}

void MainWindow::onTelemetry(int first, int count) {
  const auto& log = controller_->current()->log();
  monitor_->appendBatch(log.telemetry.data() + first, static_cast<std::size_t>(count));
  armView_->setAngles(log.telemetry.back().angles);
}

void MainWindow::onEvents(int first, int count) {
  const auto& log = controller_->current()->log();
  monitor_->appendEvents(log.events.data() + first, static_cast<std::size_t>(count));
  for (int i = first; i < first + count; ++i) {
    const Event& e = log.events[static_cast<std::size_t>(i)];
    if (e.kind == EventKind::FatigueWarning) {
      fatigueBanner_->setText(tr("<b>Fatigue:</b> %1. Let the patient rest, or identify the shoulder again "
                                 "between trials (Set-up: shoulder step response).")
                                  .arg(QString::fromUtf8(e.detail.data())));
      fatigueBanner_->show();
    }
  }
}

void MainWindow::onActivityStarted() {
  monitor_->clear();  // every activity has its own clock, starting at 0
  if (controller_->current() && controller_->current()->kind() == bedside::ActivityKind::StepResponse) {
    fatigueBanner_->hide();  // the shoulder is being identified again
  }
  StimulationCalibration ranges{};
  if (trials_->hasSetup()) {
    ranges = trials_->setup().stimulation;
  } else {
    for (auto& m : ranges) {
      m = {0.0, gui::SetupController::kSearchLimit_uC};
    }
  }
  monitor_->setCalibration(ranges);
}

void MainWindow::pollDevices() {
  reports_ = gui::pollReports(controller_->backends().reporters);
  onStatus();
}

void MainWindow::onStatus() {
  const auto& current = controller_->current();
  gui::DeviceInputs inputs;
  inputs.backendOk = controller_->ok();
  inputs.simulated = controller_->backends().clock != nullptr;
  inputs.reports = reports_;
  inputs.log = current ? &current->log() : nullptr;
  inputs.gazeScreenOpen = gazeScreen_ && gazeScreen_->isVisible();
  const gui::DeviceHealth health = gui::deriveHealth(inputs);
  for (int d = 0; d < gui::DeviceHealth::kCount; ++d) {
    const auto i = static_cast<std::size_t>(d);
    if (health.state[i] == gui::Health::Lost && devices_->health().state[i] != gui::Health::Lost) {
      // Once, when it happens; the header keeps saying it.
      statusBar()->showMessage(tr("%1 lost (%2): stimulation off, brakes locked. Reconnect it and restart "
                                  "ReachStim.")
                                   .arg(gui::DeviceStatusPanel::deviceName(d), health.why[i]));
    }
  }
  devices_->show(health);
  reset_->setEnabled(controller_->emergencyStopRaised() || devices_->health().latched);
  showMovementTarget(current ? &current->log() : nullptr);
}

void MainWindow::showMovementTarget(const bedside::ActivityLog* log) {
  const bool moving = log && log->hasStatus && log->status.kind == bedside::ActivityKind::Trial &&
                      log->status.trial.moving && trials_->hasSetup();
  if (!moving) {
    armView_->clearTarget();
    return;
  }
  const JointArray& target = log->status.trial.target_angles;
  armView_->setTarget(forwardKinematics(trials_->setup().kinematics.params.arm,
                                        Eigen::Vector3d(target[0], target[1], target[2])));
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (trials_->running()) {
    trials_->abort();  // never leave a stimulating trial behind
  }
  setup_->hold();
  settings_.setWindowGeometry(saveGeometry());
  settings_.setWindowState(saveState());
  settings_.sync();
  if (gazeScreen_) {
    gazeScreen_->close();
  }
  event->accept();
}

}  // namespace reachstim::gui
