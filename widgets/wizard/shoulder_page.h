#pragma once
// Wizard step 3, shoulder identification (paper 2.5.2): the medial deltoid's step response recorded with
// the elevation brake released, the identified ARX model's simulated response drawn over it, the fit,
// the model and the designed controller's closed-loop poles; the therapist accepts or records again.
//
// Threading: GUI thread only, every method.

#include "widgets/wizard/setup_models.h"
#include "widgets/wizard/setup_page.h"

class QCustomPlot;
class QLabel;
class QProgressBar;
class QPushButton;

namespace reachstim::wizard {

class ShoulderPage : public SetupPage {
  Q_OBJECT
 public:
  // GUI thread.
  explicit ShoulderPage(QWidget* parent = nullptr);

  // GUI thread.
  void setModel(const ShoulderModel& model);
  const ShoulderModel& model() const { return model_; }
  QCustomPlot* plot() const { return plot_; }
  QString summary() const override;

 signals:
  void placeArmRequested();  // the simulated hands put the arm in the rest pose and let the brakes hold it
  void recordRequested();    // start (or redo) the step response
  void stopRequested();
  void acceptRequestedByTherapist();  // the model and the design are good

 protected:
  bool stepComplete() const override { return model_.accepted && !model_.running; }
  void simulatedHandsChanged() override;

 private:
  void refresh();

  ShoulderModel model_;
  QCustomPlot* plot_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* fit_ = nullptr;
  QLabel* poles_ = nullptr;
  QPushButton* place_ = nullptr;
  QPushButton* record_ = nullptr;
  QPushButton* stop_ = nullptr;
  QPushButton* accept_ = nullptr;
};

}  // namespace reachstim::wizard
