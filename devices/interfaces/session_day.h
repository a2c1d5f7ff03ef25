#pragma once
// The patient as they are on a session's date (docs/VIRTUAL_PATIENT.md "From session to session"):
// electrodes placed again, the day's fatigue, the training of earlier sessions. Only a simulation has a
// day to choose; on hardware the person is simply there. The GUI calls it when the therapist starts a
// session, as `reachstim-cli trial --patient --date` builds its virtual patient for that date.

#include <cstdint>

namespace reachstim {

class SessionDay {
 public:
  virtual ~SessionDay() = default;
  SessionDay() = default;
  SessionDay(const SessionDay&) = delete;
  SessionDay& operator=(const SessionDay&) = delete;

  // Any thread but the tick's; not real-time safe. `day` is the session date's Julian day,
  // `earlierSessions` how many sessions of this patient came before it. The device model takes the day
  // over at its next physics step with no stimulation on (electrodes are placed while nothing is
  // stimulated), so a running ramp never sees its muscle change under it.
  virtual void beginSessionDay(std::int64_t day, int earlierSessions) = 0;
};

}  // namespace reachstim
