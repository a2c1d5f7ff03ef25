#pragma once
// Wizard step 1, stimulation thresholds (paper 2.3): per muscle the therapist places the arm, starts the
// slow ramp, presses "Motion visible" at the first visible contraction and "Maximum tolerated" when the
// user says so; Stop zeroes the charge at any moment. The table shows what was found.
//
// Threading: GUI thread only, every method.

#include "widgets/wizard/setup_models.h"
#include "widgets/wizard/setup_page.h"

class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace reachstim::wizard {

class ThresholdPage : public SetupPage {
  Q_OBJECT
 public:
  // GUI thread.
  explicit ThresholdPage(QWidget* parent = nullptr);

  // GUI thread.
  void setModel(const ThresholdModel& model);
  const ThresholdModel& model() const { return model_; }
  // GUI thread. The muscle the buttons act on (index(Muscle)); follows the first unfinished one.
  int selectedMuscle() const { return selected_; }
  void selectMuscle(int muscle);
  QString summary() const override;

 signals:
  void placeArmRequested(int muscle);
  void startRequested(int muscle);
  void motionVisibleRequested();
  void maximumToleratedRequested();
  void stopRequested();

 protected:
  bool stepComplete() const override { return model_.complete && model_.rampingMuscle < 0; }
  void simulatedHandsChanged() override;

 private:
  void refresh();

  ThresholdModel model_;
  int selected_ = static_cast<int>(index(Muscle::DeltoidMedial));
  QTableWidget* table_ = nullptr;
  QProgressBar* charge_ = nullptr;
  QLabel* moved_ = nullptr;
  QLabel* patient_ = nullptr;
  QLabel* hint_ = nullptr;
  QPushButton* place_ = nullptr;
  QPushButton* start_ = nullptr;
  QPushButton* visible_ = nullptr;
  QPushButton* maximum_ = nullptr;
  QPushButton* stop_ = nullptr;
};

// The order the page walks through the muscles: the medial deltoid first (its onset is required), then
// the horizontal rotators, then the biceps -- the order of the headless set-up.
inline constexpr std::array<Muscle, kMuscleCount> kThresholdOrder{
    Muscle::DeltoidMedial, Muscle::DeltoidAnterior, Muscle::DeltoidPosterior, Muscle::Biceps};

}  // namespace reachstim::wizard
