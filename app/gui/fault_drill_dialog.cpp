#include "app/gui/fault_drill_dialog.h"

#include "app/bedside/fault_schedule.h"
#include "app/gui/bedside_controller.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTime>
#include <QVBoxLayout>

namespace reachstim::gui {

namespace {

// What each fault is, for a therapist (the command-line name stays beside it).
QString kindText(FaultKind kind) {
  switch (kind) {
    case FaultKind::EStop:
      return FaultDrillDialog::tr("Emergency stop pressed");
    case FaultKind::EncoderFreeze:
      return FaultDrillDialog::tr("Encoders freeze");
    case FaultKind::EncoderNan:
      return FaultDrillDialog::tr("An encoder reports no number");
    case FaultKind::EncoderJump:
      return FaultDrillDialog::tr("An encoder jumps by 20°");
    case FaultKind::StimNoAck:
      return FaultDrillDialog::tr("Stimulator stops acknowledging");
    case FaultKind::StimUnplugged:
      return FaultDrillDialog::tr("Stimulator unplugged");
    case FaultKind::BrakeOpen:
      return FaultDrillDialog::tr("A brake fails open");
    case FaultKind::ExtraLoad:
      return FaultDrillDialog::tr("Extra load on a joint");
    case FaultKind::TrackerLost:
      return FaultDrillDialog::tr("Tracker loses the hand");
  }
  return {};
}

QString jointText(Joint joint) {
  switch (joint) {
    case Joint::ShoulderElevation:
      return FaultDrillDialog::tr("shoulder elevation");
    case Joint::ShoulderRotation:
      return FaultDrillDialog::tr("shoulder rotation");
    case Joint::Elbow:
      return FaultDrillDialog::tr("elbow");
  }
  return {};
}

const bedside::FaultKindName* kindNamed(const QString& name) {
  for (const auto& k : bedside::faultKinds()) {
    if (QString::fromUtf8(k.name.data(), static_cast<qsizetype>(k.name.size())) == name) {
      return &k;
    }
  }
  return nullptr;
}

}  // namespace

FaultDrillDialog::FaultDrillDialog(BedsideController& controller, QWidget* parent)
    : QDialog(parent), controller_(controller) {
  setObjectName("faultDrillDialog");
  setWindowTitle(tr("Fault drill (virtual patient)"));
  auto* layout = new QVBoxLayout(this);
  auto* intro = new QLabel(tr("Break the virtual patient on purpose and watch ReachStim stop safely: the "
                              "header names the cause. Repair the devices, then reset the safe state."),
                           this);
  intro->setWordWrap(true);
  layout->addWidget(intro);

  auto* form = new QFormLayout;
  kind_ = new QComboBox(this);
  kind_->setObjectName("faultKind");
  for (const auto& k : bedside::faultKinds()) {
    const QString name = QString::fromUtf8(k.name.data(), static_cast<qsizetype>(k.name.size()));
    kind_->addItem(QString("%1 (%2)").arg(kindText(k.kind), name), name);
  }
  joint_ = new QComboBox(this);
  joint_->setObjectName("faultJoint");
  for (Joint j : kAllJoints) {
    const QString name =
        QString::fromUtf8(reachstim::name(j).data(), static_cast<qsizetype>(reachstim::name(j).size()));
    joint_->addItem(QString("%1 (%2)").arg(jointText(j), name), name);
  }
  torque_ = new QDoubleSpinBox(this);
  torque_->setObjectName("faultTorque");
  torque_->setRange(-10.0, 10.0);
  torque_->setDecimals(1);
  torque_->setSingleStep(0.5);
  torque_->setValue(-2.0);
  torque_->setSuffix(tr(" Nm"));
  delay_ = new QDoubleSpinBox(this);
  delay_->setObjectName("faultDelay");
  delay_->setRange(0.0, 600.0);
  delay_->setDecimals(1);
  delay_->setSuffix(tr(" s"));
  delay_->setSpecialValueText(tr("now"));
  form->addRow(tr("Fault:"), kind_);
  form->addRow(tr("Joint:"), joint_);
  form->addRow(tr("Extra torque:"), torque_);
  form->addRow(tr("After:"), delay_);
  layout->addLayout(form);

  auto* buttons = new QHBoxLayout;
  arm_ = new QPushButton(tr("Arm fault"), this);
  arm_->setObjectName("armFault");
  arm_->setAutoDefault(false);
  repair_ = new QPushButton(tr("Repair all devices"), this);
  repair_->setObjectName("repairFaults");
  repair_->setAutoDefault(false);
  buttons->addWidget(arm_);
  buttons->addWidget(repair_);
  buttons->addStretch();
  layout->addLayout(buttons);
  log_ = new QPlainTextEdit(this);
  log_->setObjectName("drillLog");
  log_->setReadOnly(true);
  layout->addWidget(log_, 1);

  connect(kind_, &QComboBox::currentIndexChanged, this, &FaultDrillDialog::updateFields);
  connect(arm_, &QPushButton::clicked, this, &FaultDrillDialog::onArm);
  connect(repair_, &QPushButton::clicked, this, [this] {
    controller_.repairFaults();
    note(tr("Devices repaired; faults not injected yet dropped. Reset the safe state to go on."));
  });
  connect(&controller_, &BedsideController::faultInjected, this, [this](const QString& fault, int count) {
    note(count > 1 ? tr("Injected %1 faults, the last: %2.").arg(count).arg(fault)
                   : tr("Injected: %1.").arg(fault));
  });
  const bool available = controller_.faultDrillAvailable();
  arm_->setEnabled(available);
  repair_->setEnabled(available);
  updateFields();
  resize(520, 420);
}

QString FaultDrillDialog::faultText() const {
  QString text = kind_->currentData().toString();
  const bedside::FaultKindName* kind = kindNamed(text);
  if (kind && kind->joint != 0) {
    text += ':' + joint_->currentData().toString();
  }
  if (kind && kind->kind == FaultKind::ExtraLoad) {
    text += ':' + QString::number(torque_->value(), 'g', 6);
  }
  return text + '@' + QString::number(delay_->value(), 'g', 6);
}

bool FaultDrillDialog::selectKind(const QString& kind) {
  const int i = kind_->findData(kind);
  if (i >= 0) {
    kind_->setCurrentIndex(i);
  }
  return i >= 0;
}

bool FaultDrillDialog::selectJoint(const QString& joint) {
  const int i = joint_->findData(joint);
  if (i >= 0) {
    joint_->setCurrentIndex(i);
  }
  return i >= 0;
}

QString FaultDrillDialog::logText() const {
  return log_->toPlainText();
}

void FaultDrillDialog::updateFields() {
  const bedside::FaultKindName* kind = kindNamed(kind_->currentData().toString());
  joint_->setEnabled(kind && kind->joint != 0);
  torque_->setEnabled(kind && kind->kind == FaultKind::ExtraLoad);
}

void FaultDrillDialog::onArm() {
  const QString text = faultText();
  auto armed = controller_.armFault(text);
  if (!armed) {
    note(tr("Not armed: %1").arg(QString::fromStdString(armed.error())));
    return;
  }
  const QString fault = QString::fromStdString(bedside::faultText(*armed));
  note(armed->time_s > 0.0 ? tr("Armed: %1, in %2 s.").arg(fault).arg(armed->time_s)
                           : tr("Armed: %1, now.").arg(fault));
}

void FaultDrillDialog::note(const QString& text) {
  const QString line = QTime::currentTime().toString("hh:mm:ss") + "  " + text;
  log_->appendPlainText(line);
  emit message(tr("Fault drill: %1").arg(text));
}

}  // namespace reachstim::gui
