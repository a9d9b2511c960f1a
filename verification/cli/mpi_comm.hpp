#pragma once
// MPI for the commands that run ensembles (ensemble, gate): started only when the binary is built
// with MPI (ROCKSPH_WITH_MPI) and launched by mpirun; otherwise one local "rank". All MPI calls are
// made by each rank's main thread (MPI_THREAD_FUNNELED).
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "solver/params.hpp"
#include "verification/ensemble/ensemble.hpp"

#ifdef ROCKSPH_WITH_MPI
#include <mpi.h>
#endif

namespace rocksph::cli {

#ifdef ROCKSPH_WITH_MPI
inline constexpr bool mpi_built = true;
#else
inline constexpr bool mpi_built = false;
#endif

class Comm {
 public:
  Comm() {
#ifdef ROCKSPH_WITH_MPI
    if (std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE")) {
      int provided = 0;
      MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
      MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
      MPI_Comm_size(MPI_COMM_WORLD, &size_);
      active_ = true;
    }
#endif
  }
  ~Comm() {
#ifdef ROCKSPH_WITH_MPI
    if (active_) MPI_Finalize();
#endif
  }
  Comm(const Comm&) = delete;
  Comm& operator=(const Comm&) = delete;

  bool active() const { return active_; }
  int rank() const { return rank_; }
  int size() const { return size_; }

  // Rank 0's value of s on every rank.
  void broadcast(std::string& s) {
#ifdef ROCKSPH_WITH_MPI
    if (!active_) return;
    unsigned long long n = s.size();
    MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
    s.resize(n);
    if (n > 0) MPI_Bcast(s.data(), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD);
#else
    (void)s;
#endif
  }
  void broadcast(int& v) {
#ifdef ROCKSPH_WITH_MPI
    if (active_) MPI_Bcast(&v, 1, MPI_INT, 0, MPI_COMM_WORLD);
#else
    (void)v;
#endif
  }
  void send_to_root(const std::string& s) {
#ifdef ROCKSPH_WITH_MPI
    MPI_Send(s.data(), static_cast<int>(s.size()), MPI_CHAR, 0, result_tag, MPI_COMM_WORLD);
#else
    (void)s;
#endif
  }
  // A message from another rank, if one is waiting.
  std::optional<std::string> try_receive() {
#ifdef ROCKSPH_WITH_MPI
    if (!active_) return std::nullopt;
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, result_tag, MPI_COMM_WORLD, &flag, &st);
    if (!flag) return std::nullopt;
    int count = 0;
    MPI_Get_count(&st, MPI_CHAR, &count);
    std::string s(static_cast<std::size_t>(count), '\0');
    MPI_Recv(s.data(), count, MPI_CHAR, st.MPI_SOURCE, result_tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    return s;
#else
    return std::nullopt;
#endif
  }
  // One line on stderr, then every rank stops (an error on one rank must not leave the others
  // waiting for it).
  [[noreturn]] void abort(const std::string& what) {
    std::fprintf(stderr, "rocksph: error: rank %d: %s\n", rank_, what.c_str());
    std::fflush(stderr);
#ifdef ROCKSPH_WITH_MPI
    if (active_) MPI_Abort(MPI_COMM_WORLD, 1);
#endif
    std::_Exit(1);
  }

 private:
  [[maybe_unused]] static constexpr int result_tag = 6;
  bool active_ = false;
  int rank_ = 0, size_ = 1;
};

// The runner's link to the other ranks.
inline EnsembleTransport transport_of(Comm& comm) {
  EnsembleTransport t;
  t.rank = comm.rank();
  t.size = comm.size();
  t.send = [&comm](const std::string& s) { comm.send_to_root(s); };
  t.receive = [&comm] { return comm.try_receive(); };
  return t;
}

// Rank 0 makes the to-do list with `plan`; every rank receives it. When `plan` throws, rank 0
// rethrows (it alone reports the one-line error and sets mpirun's exit status) and the other ranks
// get nullopt and should end cleanly: a non-zero exit there would let mpirun kill rank 0 before its
// error line reaches stderr.
inline std::optional<std::vector<EnsembleTodo>> share_todo(Comm& comm,
                                                           const std::function<std::vector<EnsembleTodo>()>& plan) {
  const bool root = comm.rank() == 0;
  std::vector<EnsembleTodo> todo;
  int status = 0;
  std::exception_ptr error;
  if (root) {
    try {
      todo = plan();
    } catch (const InputError&) {
      status = 2, error = std::current_exception();
    } catch (const std::exception&) {
      status = 1, error = std::current_exception();
    }
  }
  comm.broadcast(status);
  if (status != 0) {
    if (root) std::rethrow_exception(error);
    return std::nullopt;
  }
  if (!comm.active()) return todo;
  std::string message = root ? todo_to_text(todo) : std::string();
  comm.broadcast(message);
  if (root) return todo;
  try {
    return todo_from_text(message);
  } catch (const std::exception& e) {
    comm.abort(std::string("cannot read the to-do list: ") + e.what());
  }
}

}  // namespace rocksph::cli
