#pragma once
// Wizard step 2, the 12-pose kinematic calibration (paper 2.4.1): the page says where the arm goes next
// (the suggested pose), shows the workspace coverage, records the held pose, lets any pose be redone,
// and shows the fit's RMS with a warning above the threshold. The arm is placed by the simulated hands
// (virtual patient) or, without them, by the therapist after "Release brakes for placement" (a toggle
// with its state and the seconds until the brakes lock again by themselves).
//
// Threading: GUI thread only, every method.

#include "widgets/wizard/setup_models.h"
#include "widgets/wizard/setup_page.h"

class QLabel;
class QPushButton;
class QTableWidget;

namespace reachstim::wizard {

class PlacementControl;
class PoseCoverageView;

class PosePage : public SetupPage {
  Q_OBJECT
 public:
  // GUI thread.
  explicit PosePage(QWidget* parent = nullptr);

  // GUI thread.
  void setModel(const PoseModel& model);
  const PoseModel& model() const { return model_; }
  // GUI thread. The pose the buttons act on; follows the next pending pose after each recording.
  int selectedPose() const { return selected_; }
  void selectPose(int pose);
  QString summary() const override;

 signals:
  void guideRequested(int pose);   // the simulated hands move the arm to the suggested pose and hold it
  void recordRequested(int pose);  // the arm is held still at the pose: record (again)
  // Without simulated hands: release the brakes so the therapist places the arm by hand (true), or lock
  // them again (false).
  void placementBrakesRequested(bool release);

 protected:
  bool stepComplete() const override { return model_.hasFit && model_.recording < 0; }
  void simulatedHandsChanged() override;

 private:
  void refresh();

  PoseModel model_;
  int selected_ = 0;
  QTableWidget* table_ = nullptr;
  PoseCoverageView* coverage_ = nullptr;
  QLabel* next_ = nullptr;
  QLabel* fit_ = nullptr;
  QPushButton* guide_ = nullptr;
  QPushButton* record_ = nullptr;
  PlacementControl* placement_ = nullptr;  // without simulated hands
};

}  // namespace reachstim::wizard
