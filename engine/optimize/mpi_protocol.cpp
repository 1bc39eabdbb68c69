#include "engine/optimize/mpi_protocol.hpp"

#include <algorithm>
#include <chrono>
#include <thread>

#include "engine/optimize/mpi_world.hpp"

namespace felis::optimize::mpi_detail {

void check(int code, const char* what) {
  if (code == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(code, text, &length);
  throw MpiFailure(std::string(what) + ": " + std::string(text, static_cast<std::size_t>(length)));
}

std::chrono::microseconds PollBackoff::next_wait() {
  const auto quiet = std::chrono::steady_clock::now() - last_active_;
  if (quiet < std::chrono::microseconds(kSpinUs)) return std::chrono::microseconds(0);
  const std::chrono::microseconds wait(sleep_us_);
  sleep_us_ = std::min(kLongest, sleep_us_ * 2);
  return wait;
}

void PollBackoff::idle() {
  const std::chrono::microseconds wait = next_wait();
  if (wait.count() == 0)
    std::this_thread::yield();
  else
    std::this_thread::sleep_for(wait);
}

void PollBackoff::active() {
  last_active_ = std::chrono::steady_clock::now();
  sleep_us_ = kShortest;
}

bool poll_message(int source, Envelope& envelope) {
  int flag = 0;
  MPI_Status status;
  check(MPI_Iprobe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status), "MPI_Iprobe");
  if (!flag) return false;
  envelope.source = status.MPI_SOURCE;
  envelope.tag = status.MPI_TAG;
  return true;
}

Envelope wait_for_message(int source, bool watch_signals) {
  PollBackoff backoff;
  Envelope envelope;
  for (;;) {
    if (watch_signals) MpiWorld::throw_if_torn_down();
    if (poll_message(source, envelope)) return envelope;
    backoff.idle();
  }
}

namespace {

int probed_count(const Envelope& envelope, MPI_Datatype type) {
  MPI_Status status;
  check(MPI_Probe(envelope.source, envelope.tag, MPI_COMM_WORLD, &status), "MPI_Probe");
  int count = 0;
  check(MPI_Get_count(&status, type, &count), "MPI_Get_count");
  return count;
}

}  // namespace

std::vector<double> receive_doubles(const Envelope& envelope) {
  std::vector<double> values(static_cast<std::size_t>(probed_count(envelope, MPI_DOUBLE)));
  check(MPI_Recv(values.data(), static_cast<int>(values.size()), MPI_DOUBLE, envelope.source,
                 envelope.tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
        "MPI_Recv");
  return values;
}

std::string receive_text(const Envelope& envelope) {
  std::string text(static_cast<std::size_t>(probed_count(envelope, MPI_CHAR)), '\0');
  check(MPI_Recv(text.data(), static_cast<int>(text.size()), MPI_CHAR, envelope.source,
                 envelope.tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
        "MPI_Recv");
  return text;
}

void send_doubles(const std::vector<double>& values, int destination, int tag) {
  check(MPI_Send(values.data(), static_cast<int>(values.size()), MPI_DOUBLE, destination, tag,
                 MPI_COMM_WORLD),
        "MPI_Send");
}

void send_text(const std::string& text, int destination, int tag) {
  check(MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, destination, tag,
                 MPI_COMM_WORLD),
        "MPI_Send");
}

}  // namespace felis::optimize::mpi_detail
