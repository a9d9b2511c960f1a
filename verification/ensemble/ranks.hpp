#pragma once
// The processes an ensemble's runs are spread over. Ranks itself is one local process (rank 0 of 1:
// every call is a no-op); the command line's MPI communicator (verification/cli/mpi_comm.hpp)
// overrides it under mpirun. The orchestration of the ensemble and the gate (ensemble/, gate/) talks
// to the other ranks only through it, so it runs, and is tested, without MPI.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "verification/ensemble/ensemble.hpp"
#include "verification/ensemble/ensemble_plan.hpp"

namespace rocksph {

class Ranks {
 public:
  virtual ~Ranks() = default;
  virtual bool active() const { return false; }  // launched under mpirun, more than this process
  virtual int rank() const { return 0; }
  virtual int size() const { return 1; }
  virtual void broadcast(std::string& s) { (void)s; }  // rank 0's value of s on every rank
  virtual void broadcast(int& v) { (void)v; }
  virtual void send_to_root(const std::string& s) { (void)s; }
  virtual std::optional<std::string> try_receive() { return std::nullopt; }  // another rank's message, if one waits
  // One line on stderr, then every rank stops (an error on one rank must not leave the others waiting
  // for it): stop_all_ranks(), then exit status 1 here should it return.
  [[noreturn]] void abort(const std::string& what);

 protected:
  // What abort does beyond the line and the exit: under MPI, MPI_Abort. Locally nothing.
  virtual void stop_all_ranks() {}
};

// The runner's link to the other ranks (execute_ensemble).
EnsembleTransport transport_of(Ranks& ranks);

// Rank 0 makes the to-do list with `plan`; every rank receives it. When `plan` throws, rank 0
// rethrows (it alone reports the one-line error and sets mpirun's exit status) and the other ranks
// get nullopt and should end cleanly: a non-zero exit there would let mpirun kill rank 0 before its
// error line reaches stderr.
std::optional<std::vector<EnsembleTodo>> share_todo(Ranks& ranks, const std::function<std::vector<EnsembleTodo>()>& plan);

// The jobs per rank when the user gave none: every core of a local process, one per MPI rank.
int default_jobs(const Ranks& ranks);

}  // namespace rocksph
