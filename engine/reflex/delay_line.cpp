#include "engine/reflex/delay_line.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace felis::reflex {

DelayLine::DelayLine(int delay_samples) {
  if (delay_samples < 0) throw std::invalid_argument("DelayLine: negative delay");
  buffer_.resize(static_cast<std::size_t>(delay_samples));
}

double DelayLine::push(double value) {
  if (buffer_.empty()) return value;
  if (!primed_) {
    std::fill(buffer_.begin(), buffer_.end(), value);
    next_ = 0;
    primed_ = true;
  }
  const double oldest = buffer_[next_];
  buffer_[next_] = value;
  if (++next_ == buffer_.size()) next_ = 0;  // (no integer division: 64 lines a step)
  return oldest;
}

int delay_in_samples(double delay_seconds, double dt_seconds) {
  if (!(dt_seconds > 0.0)) throw std::invalid_argument("delay_in_samples: dt must be > 0");
  return std::max(0, static_cast<int>(std::lround(delay_seconds / dt_seconds)));
}

}  // namespace felis::reflex
