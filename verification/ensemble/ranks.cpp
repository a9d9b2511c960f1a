#include "verification/ensemble/ranks.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <thread>

#include "solver/errors.hpp"

namespace rocksph {

void Ranks::abort(const std::string& what) {
  std::fprintf(stderr, "rocksph: error: rank %d: %s\n", rank(), what.c_str());
  std::fflush(stderr);
  stop_all_ranks();
  std::_Exit(1);
}

EnsembleTransport transport_of(Ranks& ranks) {
  EnsembleTransport t;
  t.rank = ranks.rank();
  t.size = ranks.size();
  t.send = [&ranks](const std::string& s) { ranks.send_to_root(s); };
  t.receive = [&ranks] { return ranks.try_receive(); };
  return t;
}

std::optional<std::vector<EnsembleTodo>> share_todo(Ranks& ranks, const std::function<std::vector<EnsembleTodo>()>& plan) {
  const bool root = ranks.rank() == 0;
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
  ranks.broadcast(status);
  if (status != 0) {
    if (root) std::rethrow_exception(error);
    return std::nullopt;
  }
  if (!ranks.active()) return todo;
  std::string message = root ? todo_to_text(todo) : std::string();
  ranks.broadcast(message);
  if (root) return todo;
  try {
    return todo_from_text(message);
  } catch (const std::exception& e) {
    ranks.abort(std::string("cannot read the to-do list: ") + e.what());
  }
}

int default_jobs(const Ranks& ranks) {
  return ranks.active() ? 1 : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace rocksph
