#pragma once
// MPI for the commands that run ensembles (ensemble, gate): started only when the binary is built
// with MPI (ROCKSPH_WITH_MPI) and launched by mpirun; otherwise one local "rank". All MPI calls are
// made by each rank's main thread (MPI_THREAD_FUNNELED). The orchestration that uses it lives in
// the ensemble and gate layers, which see it as Ranks.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "solver/params.hpp"
#include "verification/ensemble/ranks.hpp"

#ifdef ROCKSPH_WITH_MPI
#include <mpi.h>
#endif

namespace rocksph::cli {

#ifdef ROCKSPH_WITH_MPI
inline constexpr bool mpi_built = true;
#else
inline constexpr bool mpi_built = false;
#endif

// MPI_COMM_WORLD as the ensemble's ranks (verification/ensemble/ranks.hpp); without mpirun, or in a
// build without MPI, the one local rank of Ranks itself.
class Comm final : public Ranks {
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
  ~Comm() override {
#ifdef ROCKSPH_WITH_MPI
    if (active_) MPI_Finalize();
#endif
  }
  Comm(const Comm&) = delete;
  Comm& operator=(const Comm&) = delete;

  bool active() const override { return active_; }
  int rank() const override { return rank_; }
  int size() const override { return size_; }

  void broadcast(std::string& s) override {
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
  void broadcast(int& v) override {
#ifdef ROCKSPH_WITH_MPI
    if (active_) MPI_Bcast(&v, 1, MPI_INT, 0, MPI_COMM_WORLD);
#else
    (void)v;
#endif
  }
  void send_to_root(const std::string& s) override {
#ifdef ROCKSPH_WITH_MPI
    MPI_Send(s.data(), static_cast<int>(s.size()), MPI_CHAR, 0, result_tag, MPI_COMM_WORLD);
#else
    (void)s;
#endif
  }
  std::optional<std::string> try_receive() override {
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

 protected:
  void stop_all_ranks() override {
#ifdef ROCKSPH_WITH_MPI
    if (active_) MPI_Abort(MPI_COMM_WORLD, 1);
#endif
  }

 private:
  [[maybe_unused]] static constexpr int result_tag = 6;
  bool active_ = false;
  int rank_ = 0, size_ = 1;
};

}  // namespace rocksph::cli
