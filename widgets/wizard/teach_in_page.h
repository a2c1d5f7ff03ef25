#pragma once
// Wizard step 4, teach-in: the therapist puts the arm at the user's mouth and at rest (hand on the table);
// each pose is averaged over one second of encoder readings with the brakes locked. Without simulated
// hands the therapist places the arm after "Release brakes for placement" (PlacementControl).
//
// Threading: GUI thread only, every method.

#include "widgets/wizard/setup_models.h"
#include "widgets/wizard/setup_page.h"

#include <array>

class QLabel;
class QPushButton;

namespace reachstim::wizard {

class PlacementControl;

class TeachInPage : public SetupPage {
  Q_OBJECT
 public:
  static constexpr int kRest = 0;
  static constexpr int kMouth = 1;

  // GUI thread.
  explicit TeachInPage(QWidget* parent = nullptr);
  // GUI thread.
  void setModel(const TeachInModel& model);
  const TeachInModel& model() const { return model_; }
  QString summary() const override;

 signals:
  void guideRequested(int pose);  // kRest / kMouth: the simulated hands put the arm there
  void teachRequested(int pose);  // record the held pose
  // Without simulated hands: release the brakes for placement by hand (true) or lock them (false).
  void placementBrakesRequested(bool release);

 protected:
  bool stepComplete() const override {
    return model_.taught[kRest] && model_.taught[kMouth] && model_.teaching < 0;
  }
  void simulatedHandsChanged() override;

 private:
  void refresh();

  TeachInModel model_;
  std::array<QPushButton*, 2> guide_{};
  std::array<QPushButton*, 2> teach_{};
  std::array<QLabel*, 2> state_{};
  PlacementControl* placement_ = nullptr;  // without simulated hands
};

}  // namespace reachstim::wizard
