#include "widgets/wizard/intro_pages.h"

#include <QLabel>
#include <QVBoxLayout>

namespace reachstim::wizard {

PreflightPage::PreflightPage(QWidget* parent) : SetupPage(parent) {
  setTitle(tr("Before the set-up"));
  setSubTitle(
      tr("The exoskeleton is strapped on, the electrodes are on biceps and anterior, medial and "
         "posterior deltoid, the camera sees the hand marker."));
  auto* layout = new QVBoxLayout(this);
  text_ = new QLabel(this);
  text_->setObjectName("preflightText");
  text_->setWordWrap(true);
  layout->addWidget(text_);
  layout->addStretch();
  setModel({});
}

void PreflightPage::setModel(const PreflightModel& model) {
  const bool wasComplete = stepComplete();
  model_ = model;
  QString text = tr("Backend: %1.").arg(model_.backend.isEmpty() ? tr("none") : model_.backend);
  text += "<br>";
  text += model_.problems.isEmpty() ? tr("Preflight: no problems found. Next starts the threshold search.")
                                    : tr("Preflight found problems; fix them first:<ul><li>%1</li></ul>")
                                          .arg(model_.problems.join("</li><li>"));
  text_->setText(text);
  if (wasComplete != stepComplete()) {
    emit completeChanged();
  }
}

SummaryPage::SummaryPage(QWidget* parent) : SetupPage(parent) {
  setTitle(tr("Set-up complete"));
  setSubTitle(tr("These results are used by every trial of this session."));
  auto* layout = new QVBoxLayout(this);
  text_ = new QLabel(this);
  text_->setObjectName("summaryText");
  text_->setWordWrap(true);
  text_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(text_);
  layout->addStretch();
}

void SummaryPage::setModel(const SummaryModel& model) {
  const bool wasComplete = stepComplete();
  model_ = model;
  QString text = model_.lines.join("<br>");
  if (!model_.storedPath.isEmpty()) {
    text += "<br><br>" + tr("Stored as %1").arg(model_.storedPath.toHtmlEscaped());
  }
  if (!model_.error.isEmpty()) {
    text += "<br><br><span style='color:#b00000'>" + model_.error.toHtmlEscaped() + "</span>";
  }
  text_->setText(text);
  if (wasComplete != stepComplete()) {
    emit completeChanged();
  }
}

}  // namespace reachstim::wizard
