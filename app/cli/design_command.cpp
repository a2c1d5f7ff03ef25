// reachstim-cli design --b0 B --a1 A1 --a2 A2 [--delay 6] [--tr1 0.6 --d1 0.999 --tr2 0.5 --d2 0.999]
// The pole-placement RST controller of paper eqs. (8)-(12) for an identified ARX model. Polynomials
// are coefficient arrays of q, highest power first.
#include "app/cli/cli_output.h"
#include "app/cli/command_options.h"
#include "engine/control/pole_placement.h"

#include <QCoreApplication>

#include <cmath>

namespace reachstim::cli {

int runDesignCommand(CommandOptions& args) {
  const QString& command = args.command();
  identification::ArxModel model;
  control::PolePlacementSpec spec;
  const struct {
    const char* name;
    double* value;
    bool required;
    const char* description;
  } options[] = {
      {"b0", &model.b0, true, QT_TRANSLATE_NOOP("Cli", "ARX numerator coefficient (identify's b0)")},
      {"a1", &model.a1, true, QT_TRANSLATE_NOOP("Cli", "ARX denominator coefficient (identify's a1)")},
      {"a2", &model.a2, true, QT_TRANSLATE_NOOP("Cli", "ARX denominator coefficient (identify's a2)")},
      {"tr1", &spec.tr1, false, QT_TRANSLATE_NOOP("Cli", "10-90 % rise time of the pole pair A_cl1 (s)")},
      {"d1", &spec.d1, false, QT_TRANSLATE_NOOP("Cli", "damping factor of A_cl1")},
      {"tr2", &spec.tr2, false,
       QT_TRANSLATE_NOOP("Cli", "10-90 % rise time of the pole pair A_cl2, the anti-windup observer (s)")},
      {"d2", &spec.d2, false, QT_TRANSLATE_NOOP("Cli", "damping factor of A_cl2")}};
  for (const auto& option : options) {
    const QString description = QCoreApplication::translate("Cli", option.description);
    args.addOption(option.name, "X",
                   option.required ? description
                                   : QCoreApplication::translate("Cli", "%1 (default %2)")
                                         .arg(description, QString::number(*option.value)));
  }
  args.addOption("delay", "N",
                 QCoreApplication::translate("Cli", "dead time in samples, 1 to %1 (default %2)")
                     .arg(identification::kMaxDelay)
                     .arg(identification::kPaperDelay));
  if (auto exit = args.parse()) {
    return *exit;
  }
  for (const auto& option : options) {
    auto v = option.required ? args.requiredNumber(option.name) : args.number(option.name, *option.value);
    if (!v) {
      return fail(command, v.error());
    }
    *option.value = *v;
  }
  auto delay = args.number("delay", identification::kPaperDelay);
  if (!delay) {
    return fail(command, delay.error());
  }
  if (*delay != std::round(*delay) || *delay < 1 || *delay > identification::kMaxDelay) {
    return fail(command, "option --delay needs a whole number of samples between 1 and " +
                             std::to_string(identification::kMaxDelay));
  }
  model.delay = static_cast<int>(*delay);
  auto design = control::designPolePlacement(model, spec);
  if (!design) {
    return fail(command, design.error());
  }
  QJsonArray poles;
  for (const auto& p : design->closed_loop_poles) {
    poles.append(QJsonArray{p.real(), p.imag()});
  }
  return printJson({
      {"R_bar", toJson(design->R_bar)},
      {"S", toJson(design->S)},
      {"T", toJson(design->T)},
      {"R", toJson(design->R)},
      {"A_cl", toJson(design->A_cl)},
      {"A_aw", toJson(design->A_aw)},
      {"A_cl1", toJson(design->A_cl1)},
      {"A_cl2", toJson(design->A_cl2)},
      {"closed_loop_poles", poles},
  });
}

}  // namespace reachstim::cli
