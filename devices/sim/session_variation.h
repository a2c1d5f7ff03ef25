#pragma once
// The same person on another day (docs/VIRTUAL_PATIENT.md "From session to session"): the electrodes
// are placed again, so each muscle's recruitment curve shifts; some days the muscles tire sooner; and
// weeks of NMES training make them stronger and less fatigable. Seeded by the session's date, so a
// session replayed on the same date is the same simulation, and a patient's progress over sessions can
// be shown (progress plots, the fatigue indicator) and tested.
//
// Threads: any; pure. Not real-time safe (it runs before a simulation starts).

#include "devices/sim/subject.h"

#include <cstdint>

namespace reachstim::sim {

struct SessionVariation {
  double electrode_sd = 0.10;          // log-normal spread of a muscle's recruitment charges per placement
  double electrode_limit = 0.25;       // at most +-25 % (a placement further off is corrected at the bedside)
  double fatigue_day_spread = 0.20;    // fatigue time x U(1 - s, 1 + s) per day
  double training_per_session = 0.02;  // strength and fatigue time + 2 % per earlier session ...
  int training_sessions_max = 15;      // ... for the first 15 sessions, then a plateau
};

// `base` as it is on `day` (days since any fixed epoch, e.g. the Julian day of the session date) after
// `earlierSessions` sessions of training. The truth fields are derived again (finalizeSubject).
SubjectParams sessionSubject(const SubjectParams& base, std::int64_t day, int earlierSessions,
                             const SessionVariation& variation = {});

}  // namespace reachstim::sim
