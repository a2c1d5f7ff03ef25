// A task definition file (resources/tasks/*.json, or a clinic's own folder). Property: a file that
// reads gives a task with at least one step and a name.
#include "app/task_files/task_file.h"

#include <cstdint>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto task = reachstim::task_files::parseTaskJson(
      QByteArray(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size)), "fuzz.json");
  if (task && (task->steps.empty() || task->name.empty())) {
    std::abort();
  }
  return 0;
}
