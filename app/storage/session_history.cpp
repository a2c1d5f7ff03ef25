#include "app/storage/session_history.h"

#include <algorithm>

namespace reachstim::storage {

Result<int> sessionsBefore(TrialStore& store, const QString& code, const QDate& date) {
  auto found = store.patientByCode(code);
  if (!found) {
    return Error{found.error()};
  }
  if (!found->has_value()) {
    return 0;
  }
  auto sessions = store.sessionsOf((*found)->id);
  if (!sessions) {
    return Error{sessions.error()};
  }
  return static_cast<int>(
      std::count_if(sessions->begin(), sessions->end(), [&](const SessionInfo& s) { return s.date < date; }));
}

}  // namespace reachstim::storage
