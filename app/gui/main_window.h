#pragma once
// The clinician's main window: patient and session on top with the backends' status and the big red
// emergency stop (always visible; Space and Esc anywhere in the application), the session's steps as tabs
// (set-up wizard, task trial, results), and the live monitoring and arm view beside them. It composes the
// parts and wires them; the work happens in the session objects, the engine and the devices.
//
// Threading: GUI thread only.

#include "app/bedside/device_report.h"
#include "app/gui/bedside_controller.h"
#include "app/settings/app_settings.h"

#include <QMainWindow>

#include <array>
#include <memory>

class QAction;
class QLabel;
class QPushButton;
class QTabWidget;

namespace reachstim {

class ArmView;
class ElidedLabel;
class EmergencyStopButton;
class GazeScreen;
class GazeSource;

namespace plots {
class MonitorView;
}

}  // namespace reachstim

namespace reachstim::link {
class LinkListener;
}

namespace reachstim::gui {

class DeviceStatusPanel;
class FaultDrillDialog;
class GuiRecording;
class RecordingPanel;
class SessionRecords;
class GazeLink;
class ProgressTab;
class ResultsPanel;
class SetupController;
class SetupTab;
class TrialPanel;
class TrialController;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  enum Tab { kSetupTab, kTrialTab, kResultsTab, kProgressTab };
  static constexpr int kDevicePollMs = 250;  // how often the header asks the devices how they are

  // GUI thread. `settings` must outlive the window; geometry is restored from it and saved on close.
  // `backends`: the devices (backends::makeBackends), taken over by the window's BedsideController.
  MainWindow(settings::AppSettings& settings, const gui::BedsideOptions& options, bedside::Backends backends,
             QWidget* parent = nullptr);
  ~MainWindow() override;

  // GUI thread. The parts, for tests and the screenshot tool.
  gui::BedsideController& controller() { return *controller_; }
  gui::SetupController& setupSession() { return *setup_; }
  gui::TrialController& trialSession() { return *trials_; }
  gui::GuiRecording& recording() { return *recording_; }
  gui::RecordingPanel* recordingPanel() const { return recordingPanel_; }
  gui::DeviceStatusPanel* devicePanel() const { return devices_; }
  gui::SetupTab* setupTab() const { return setupTab_; }
  gui::TrialPanel* trialPanel() const { return trialPanel_; }
  gui::ResultsPanel* resultsPanel() const { return results_; }
  gui::ProgressTab* progressTab() const { return progress_; }
  QTabWidget* tabs() const { return tabs_; }
  plots::MonitorView* monitor() const { return monitor_; }
  ArmView* armView() const { return armView_; }
  GazeScreen* gazeScreen() const { return gazeScreen_.get(); }
  // GUI thread. "Training > Fault drill...": enabled only when the backend can break on request.
  QAction* faultDrillAction() const { return faultDrillAction_; }
  // GUI thread. The drill's form once the action opened it (null before).
  gui::FaultDrillDialog* faultDrillDialog() const { return faultDrill_; }
  // GUI thread. Opens (or raises) the gaze screen window for the user's monitor.
  void showGazeScreen();
  // GUI thread, before the gaze screen first opens. The eye tracker (null: the mouse); it must outlive
  // the window.
  void setGazeSource(GazeSource* source) { gazeSource_ = source; }
  // GUI thread. The module link (docs/MODULE_LINK.md): its emergency_stop raises this window's stop,
  // its commands reach every trial from the next on. It must outlive the window.
  void setLink(link::LinkListener* link);
  // GUI thread. The ticks the current activity had started when the stop was last pressed.
  std::uint64_t lastStopTick() const { return lastStopTick_; }

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  QWidget* buildHeader();
  void buildMenus();
  void showFaultDrill();
  void onEmergencyStop(EStopSource source);
  void onTelemetry(int first, int count);
  void onEvents(int first, int count);
  void onStatus();
  void pollDevices();
  // The arm view's target: where the running movement takes the hand (none between movements).
  void showMovementTarget(const bedside::ActivityLog* log);
  void onActivityStarted();

  settings::AppSettings& settings_;
  std::unique_ptr<gui::BedsideController> controller_;
  gui::SetupController* setup_ = nullptr;
  gui::TrialController* trials_ = nullptr;
  gui::SessionRecords* records_ = nullptr;
  gui::GuiRecording* recording_ = nullptr;
  gui::RecordingPanel* recordingPanel_ = nullptr;
  gui::ProgressTab* progress_ = nullptr;
  EmergencyStopButton* emergencyStop_ = nullptr;
  QPushButton* reset_ = nullptr;
  gui::DeviceStatusPanel* devices_ = nullptr;
  ElidedLabel* session_ = nullptr;
  QLabel* fatigueBanner_ = nullptr;
  QTabWidget* tabs_ = nullptr;
  gui::SetupTab* setupTab_ = nullptr;
  gui::TrialPanel* trialPanel_ = nullptr;
  gui::ResultsPanel* results_ = nullptr;
  plots::MonitorView* monitor_ = nullptr;
  ArmView* armView_ = nullptr;
  std::unique_ptr<GazeScreen> gazeScreen_;
  gui::GazeLink* gazeLink_ = nullptr;
  GazeSource* gazeSource_ = nullptr;
  link::LinkListener* link_ = nullptr;
  QAction* faultDrillAction_ = nullptr;
  gui::FaultDrillDialog* faultDrill_ = nullptr;
  std::uint64_t lastStopTick_ = 0;
  std::array<bedside::DeviceReport, bedside::kDeviceRoles> reports_{};  // polled every kDevicePollMs
};

}  // namespace reachstim::gui
