// A fixed neural delay as a ring buffer of samples (Geyer & Herr use 5, 10 and 20 ms).
// Default: no delay. Before it has seen `delay` samples, the line answers with the first sample
// it was given (as if the signal had been constant before t = 0), so there is no start-up jump.
#pragma once

#include <vector>

namespace felis::reflex {

class DelayLine {
 public:
  explicit DelayLine(int delay_samples = 0);

  // Pushes the current value; returns the value pushed delay_samples() calls ago.
  double push(double value);
  int delay_samples() const { return static_cast<int>(buffer_.size()); }
  // Forgets the history (the next push primes the line again).
  void reset() { primed_ = false; }

 private:
  std::vector<double> buffer_;
  std::size_t next_ = 0;
  bool primed_ = false;
};

// Number of samples for a delay [s] at a sample period dt [s], rounded to the nearest (>= 0).
int delay_in_samples(double delay_seconds, double dt_seconds);

}  // namespace felis::reflex
