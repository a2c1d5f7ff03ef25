#include "app/gui/session_dialog.h"

#include <QDate>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace reachstim::gui {

namespace {

QPlainTextEdit* notesEdit(QWidget* parent, const char* name) {
  auto* edit = new QPlainTextEdit(parent);
  edit->setObjectName(name);
  edit->setTabChangesFocus(true);
  edit->setMaximumHeight(70);
  return edit;
}

}  // namespace

SessionDialog::SessionDialog(QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Patient and session"));
  setModal(false);
  auto* layout = new QVBoxLayout(this);
  auto* fields = new QFormLayout;
  code_ = new QLineEdit(this);
  code_->setObjectName("patientCode");
  code_->setPlaceholderText(tr("pseudonymised code, e.g. P-0042 (no name)"));
  notes_ = notesEdit(this, "patientNotes");
  notes_->setPlaceholderText(tr("optional; stored when the patient is new"));
  therapist_ = new QLineEdit(this);
  therapist_->setObjectName("therapist");
  exoskeleton_ = notesEdit(this, "exoskeletonNotes");
  exoskeleton_->setPlaceholderText(tr("fit, spring setting, strap positions"));
  electrodes_ = notesEdit(this, "electrodeNotes");
  electrodes_->setPlaceholderText(tr("electrode sizes and placement"));
  fields->addRow(tr("Patient code"), code_);
  fields->addRow(tr("Patient notes"), notes_);
  fields->addRow(tr("Date"), new QLabel(QDate::currentDate().toString(Qt::ISODate), this));
  fields->addRow(tr("Therapist"), therapist_);
  fields->addRow(tr("Exoskeleton set-up"), exoskeleton_);
  fields->addRow(tr("Electrode set-up"), electrodes_);
  layout->addLayout(fields);
  error_ = new QLabel(this);
  error_->setObjectName("sessionError");
  error_->setWordWrap(true);
  error_->setStyleSheet("color: #b00020;");
  error_->hide();
  layout->addWidget(error_);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Cancel, this);
  auto* start = buttons->addButton(tr("Start session"), QDialogButtonBox::AcceptRole);
  start->setObjectName("startSession");
  start->setEnabled(false);
  layout->addWidget(buttons);
  connect(code_, &QLineEdit::textChanged, this,
          [start](const QString& text) { start->setEnabled(!text.trimmed().isEmpty()); });
  connect(buttons, &QDialogButtonBox::accepted, this, [this] { emit sessionRequested(form()); });
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
}

SessionForm SessionDialog::form() const {
  SessionForm f;
  f.patientCode = code_->text().trimmed();
  f.patientNotes = notes_->toPlainText();
  f.therapist = therapist_->text();
  f.exoskeletonNotes = exoskeleton_->toPlainText();
  f.electrodeNotes = electrodes_->toPlainText();
  return f;
}

void SessionDialog::setForm(const SessionForm& f) {
  code_->setText(f.patientCode);
  notes_->setPlainText(f.patientNotes);
  therapist_->setText(f.therapist);
  exoskeleton_->setPlainText(f.exoskeletonNotes);
  electrodes_->setPlainText(f.electrodeNotes);
}

void SessionDialog::showError(const QString& text) {
  error_->setText(text);
  error_->setVisible(!text.isEmpty());
}

}  // namespace reachstim::gui
