#pragma once
// The base of every calibration-wizard page (STYLE.md item 10): step metadata and a safety gate on top of
// QWizardPage. A page shows a model and emits the therapist's intents; it never computes a result.
//   isRequired()              the set-up cannot finish without this step (default true);
//   allowedWhileStimulating() whether Next may be pressed while a muscle is stimulated (default false);
//   isComplete()              the step's own completeness AND the stimulation gate;
//   summary()                 one line for the summary page, detail is the page itself.
// validatePage() emits acceptRequested() before the wizard moves on, so the owner stores the step's result.
//
// Threading: GUI thread only, every method.

#include <QWizardPage>

namespace reachstim::wizard {

class SetupPage : public QWizardPage {
  Q_OBJECT
 public:
  // GUI thread.
  explicit SetupPage(QWidget* parent = nullptr) : QWizardPage(parent) {}

  // GUI thread. Metadata (see the header comment).
  virtual bool isRequired() const { return true; }
  virtual bool allowedWhileStimulating() const { return false; }
  virtual QString summary() const = 0;

  // GUI thread. Whether any channel delivers charge right now (from the session's status).
  void setStimulating(bool stimulating);
  bool stimulating() const { return stimulating_; }
  // GUI thread. Whether the page offers the virtual patient's simulated-hands buttons.
  void setSimulatedHands(bool available);
  bool simulatedHands() const { return simulatedHands_; }

  // GUI thread.
  bool isComplete() const final { return stepComplete() && (allowedWhileStimulating() || !stimulating_); }
  bool validatePage() override;

 signals:
  // GUI thread. The wizard is about to leave the page forwards: store the step's result now.
  void acceptRequested();

 protected:
  // GUI thread. The step's own completeness, without the gate.
  virtual bool stepComplete() const = 0;
  // GUI thread. Called when simulatedHands() changes (show or hide the buttons).
  virtual void simulatedHandsChanged() {}

 private:
  bool stimulating_ = false;
  bool simulatedHands_ = true;
};

}  // namespace reachstim::wizard
