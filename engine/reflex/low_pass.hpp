// A first-order low-pass on one afferent signal: the sensory stand-in for spindle / load-receptor
// dynamics that a rigid 1 ms control loop otherwise lacks (issue 17: the forelimb's stance reflexes
// read the fibre velocity and the ground force sample by sample and vibrate at ~100 Hz).
// tau = 0 passes the input through unchanged. The exact step of dy/dt = (x - y) / tau for an input
// held over one sample: y += (1 - e^{-dt/tau}) (x - y). The first input primes the state (as if the
// signal had been constant before t = 0), so there is no start-up transient.
#pragma once

namespace felis::reflex {

class LowPass {
 public:
  // tau_seconds >= 0, dt_seconds > 0 (throws std::invalid_argument otherwise).
  LowPass(double tau_seconds = 0.0, double dt_seconds = 1.0);

  // Feeds the current input; returns the filtered value.
  double step(double value);
  // Forgets the state (the next input primes it again).
  void reset() { primed_ = false; }
  double gain() const { return alpha_; }  // 1 - e^{-dt/tau}; 1 when tau = 0

 private:
  double alpha_ = 1.0;
  double state_ = 0.0;
  bool primed_ = false;
};

}  // namespace felis::reflex
