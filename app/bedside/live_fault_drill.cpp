#include "app/bedside/live_fault_drill.h"

namespace reachstim::bedside {

void LiveFaultDrill::apply(double now_s) noexcept {
  FaultSpec fault;
  while (armed_.tryPop(fault)) {
    fault.time_s += now_s;  // the delay counts from this tick
    if (!schedule_.add(fault)) {
      refused_.fetch_add(1, std::memory_order_acq_rel);
    }
  }
  // After taking the armed ones: a repair drops whatever was armed before it.
  if (repair_.exchange(false, std::memory_order_acq_rel)) {
    schedule_.clear();
    return;
  }
  FaultSpec last;
  if (const std::size_t n = schedule_.apply(now_s, &last); n > 0) {
    injected_.publish(last);  // before the count: a reader that sees the count finds the fault
    count_.fetch_add(n, std::memory_order_acq_rel);
  }
}

}  // namespace reachstim::bedside
