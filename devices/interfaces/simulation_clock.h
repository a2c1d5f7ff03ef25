#pragma once
// The virtual patient's clock: a simulated world only moves when the loop advances it by one sample
// period after each tick. Hardware has no such capability (the world moves by itself).

namespace reachstim {

class SimulationClock {
 public:
  virtual ~SimulationClock() = default;
  SimulationClock() = default;
  SimulationClock(const SimulationClock&) = delete;
  SimulationClock& operator=(const SimulationClock&) = delete;

  // Tick thread only; real-time safe. Lets `dt_s` of simulated time pass.
  virtual void advance(double dt_s) = 0;
  // Tick thread only; real-time safe. Simulated seconds since the start.
  virtual double time() const = 0;
};

}  // namespace reachstim
