#include "app/cli/cli_output.h"

#include <QJsonDocument>

#include <cstdio>

namespace reachstim::cli {

int printJson(const QJsonObject& object) {
  const QByteArray text = QJsonDocument(object).toJson(QJsonDocument::Indented);
  std::fwrite(text.constData(), 1, static_cast<size_t>(text.size()), stdout);
  std::fflush(stdout);
  return kExitOk;
}

int fail(const QString& command, const std::string& message) {
  std::string line = message;
  for (char& c : line) {
    if (c == '\n' || c == '\r') {
      c = ' ';
    }
  }
  std::fprintf(stderr, "reachstim-cli %s: %s\n", command.toUtf8().constData(), line.c_str());
  return kExitBadInput;
}

}  // namespace reachstim::cli
