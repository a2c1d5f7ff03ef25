#pragma once
// The smooth reference path of Klauer et al. 2014, section 2.5.3, from the angle at activation y0 to
// the target r:
//   r(k) = y0                                              for 0 <= k < N1
//   r(k) = 0.5 (1 - cos(pi (k - N1) / N)) (r - y0) + y0     for N1 <= k <= N1 + N
//   r(k) = r                                               for k > N1 + N
// The printed formula is garbled ("pi k - N1 / 2N", and its last case reads "N1 <= k <= N2"); the form
// above is the one that starts at y0 and reaches the target exactly at k = N1 + N, as the text says.
// The paper also contradicts itself on N: it prints N = 150 "corresponding to 3 s", but 150 samples at
// 25 Hz are 6 s (3 s would be N = 75). The defaults keep the printed sample counts (N1 = 69, 2.76 s;
// N = 150); the controller engineer picks what the virtual patient uses.

namespace reachstim::control {

inline constexpr int kPaperHoldSamples = 69;         // N1, paper 2.5.3 ("2.76 s")
inline constexpr int kPaperTransitionSamples = 150;  // N, paper 2.5.3 (printed; see above)

// The shape only; start and target are given per activation, so one object serves every activation.
class CosineReference {
 public:
  // hold_samples N1 < 0 counts as 0, transition_samples N < 1 as 1. Any thread; real-time safe.
  explicit CosineReference(int hold_samples = kPaperHoldSamples,
                           int transition_samples = kPaperTransitionSamples);

  // r(k) for sample k since activation (k < 0 gives the start). Any thread; real-time safe.
  double at(long k, double start, double target) const;
  // N1 + N: from here on the reference equals the target. Real-time safe.
  long endSample() const { return static_cast<long>(hold_) + transition_; }
  int holdSamples() const { return hold_; }
  int transitionSamples() const { return transition_; }

 private:
  int hold_, transition_;
};

}  // namespace reachstim::control
