// reachstim-cli design --b0 B --a1 A1 --a2 A2 [--delay 6] [--tr1 0.6 --d1 0.999 --tr2 0.5 --d2 0.999]
// The pole-placement RST controller of paper eqs. (8)-(12) for an identified ARX model. Polynomials
// are coefficient arrays of q, highest power first.
#include "app/cli/cli_args.h"
#include "app/cli/cli_output.h"
#include "engine/control/pole_placement.h"

#include <cmath>

namespace reachstim::cli {

int runDesignCommand(const QStringList& arguments) {
  const QString command = "design";
  auto args = CliArgs::parse(arguments);
  if (!args) {
    return fail(command, args.error());
  }
  if (const QStringList unknown = args->unknown({"b0", "a1", "a2", "delay", "tr1", "d1", "tr2", "d2"});
      !unknown.isEmpty()) {
    return fail(command, "unknown option " + unknown.join(", ").toStdString());
  }
  identification::ArxModel model;
  control::PolePlacementSpec spec;
  const struct {
    const char* name;
    double* value;
    bool required;
  } options[] = {{"b0", &model.b0, true},   {"a1", &model.a1, true}, {"a2", &model.a2, true},
                 {"tr1", &spec.tr1, false}, {"d1", &spec.d1, false}, {"tr2", &spec.tr2, false},
                 {"d2", &spec.d2, false}};
  for (const auto& option : options) {
    auto v = option.required ? args->requiredNumber(option.name) : args->number(option.name, *option.value);
    if (!v) {
      return fail(command, v.error());
    }
    *option.value = *v;
  }
  auto delay = args->number("delay", identification::kPaperDelay);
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
