#pragma once
// The calibration wizard's first and last pages: the preflight check before anything is stimulated
// (STYLE.md item 11: the problems are listed, Next stays disabled until there are none), and the summary
// of what the set-up produced and where it was stored.
//
// Threading: GUI thread only, every method.

#include "widgets/wizard/setup_models.h"
#include "widgets/wizard/setup_page.h"

class QLabel;

namespace reachstim::wizard {

class PreflightPage : public SetupPage {
  Q_OBJECT
 public:
  // GUI thread.
  explicit PreflightPage(QWidget* parent = nullptr);
  // GUI thread.
  void setModel(const PreflightModel& model);
  QString summary() const override { return {}; }
  bool isRequired() const override { return false; }

 protected:
  bool stepComplete() const override { return model_.problems.isEmpty(); }

 private:
  PreflightModel model_;
  QLabel* text_ = nullptr;
};

class SummaryPage : public SetupPage {
  Q_OBJECT
 public:
  // GUI thread.
  explicit SummaryPage(QWidget* parent = nullptr);
  // GUI thread.
  void setModel(const SummaryModel& model);
  const SummaryModel& model() const { return model_; }
  QString summary() const override { return {}; }

 protected:
  bool stepComplete() const override { return !model_.lines.isEmpty(); }

 private:
  SummaryModel model_;
  QLabel* text_ = nullptr;
};

}  // namespace reachstim::wizard
