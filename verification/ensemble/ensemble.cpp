#include "verification/ensemble/ensemble.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

#include "solver/run.hpp"
#include "verification/documents/atomic_file.hpp"
#include "verification/documents/config.hpp"
#include "verification/documents/output_set.hpp"
#include "verification/documents/provenance.hpp"
#include "verification/documents/result_io.hpp"
#include "verification/ensemble/runner.hpp"

namespace rocksph {

namespace {

namespace fs = std::filesystem;
using clock_type = std::chrono::steady_clock;

// The files of one finished run, as text, with what the progress line shows.
struct Finished {
  std::size_t todo = 0;  // index into the to-do list
  int rank = 0;
  std::string host;
  double wall = 0, peak_MPa = 0;
  long ae = 0;
  std::string result, curve, ae_csv;
};

// For MPI: a JSON header line, then the three texts back to back.
std::string pack(const Finished& f) {
  nlohmann::json h = {{"todo", f.todo}, {"rank", f.rank}, {"host", f.host}, {"wall", f.wall},
                      {"peak_MPa", f.peak_MPa}, {"ae", f.ae},
                      {"sizes", {f.result.size(), f.curve.size(), f.ae_csv.size()}}};
  return h.dump() + "\n" + f.result + f.curve + f.ae_csv;
}

Finished unpack(const std::string& s) {
  const auto nl = s.find('\n');
  if (nl == std::string::npos) throw std::runtime_error("malformed result message from a rank");
  const auto h = nlohmann::json::parse(s.substr(0, nl));
  Finished f;
  f.todo = h.at("todo").get<std::size_t>();
  f.rank = h.at("rank").get<int>();
  f.host = h.at("host").get<std::string>();
  f.wall = h.at("wall").get<double>();
  f.peak_MPa = h.at("peak_MPa").get<double>();
  f.ae = h.at("ae").get<long>();
  const auto sizes = h.at("sizes").get<std::vector<std::size_t>>();
  const std::size_t pos = nl + 1;
  if (sizes.size() != 3 || pos + sizes[0] + sizes[1] + sizes[2] != s.size())
    throw std::runtime_error("truncated result message from rank " + std::to_string(f.rank));
  f.result = s.substr(pos, sizes[0]);
  f.curve = s.substr(pos + sizes[0], sizes[1]);
  f.ae_csv = s.substr(pos + sizes[0] + sizes[1], sizes[2]);
  return f;
}

// The runner's hooks for one rank: the test's injected failure before a run, and each finished run
// formatted into slots[k] on its worker thread.
RunnerOptions rank_hooks(const std::vector<EnsembleTodo>& todo, const EnsembleExecution& exec, int rank,
                         std::vector<Finished>& slots) {
  RunnerOptions o;
  o.jobs = std::max(1, exec.jobs);
  o.threads = exec.threads;
  o.started = [rank](std::size_t) {
    if (const char* f = std::getenv("ROCKSPH_ENSEMBLE_FAIL_RANK"); f && *f && std::atoi(f) == rank)
      throw std::runtime_error("injected failure (ROCKSPH_ENSEMBLE_FAIL_RANK=" + std::string(f) + ")");
  };
  o.finished = [&todo, &exec, &slots, rank](std::size_t k, RunResult& r) {
    nlohmann::json prov = exec.provenance.is_object() ? exec.provenance : nlohmann::json::object();
    prov["threads"] = r.threads;
    prov["ensemble_run"] = {{"dir", todo[k].dir}, {"rank", rank}, {"host", exec.host}};
    Finished& f = slots[k];
    f.todo = k;
    f.rank = rank;
    f.host = exec.host;
    f.wall = r.wall_seconds;
    f.peak_MPa = r.summary.peak_stress / 1e6;
    f.ae = r.summary.ae_total;
    f.result = result_json_text(result_to_json(r, prov));
    f.curve = curve_csv(r);
    f.ae_csv = ae_csv(r);
  };
  return o;
}

std::string duration(double s) {
  char b[64];
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = std::lround(s);
  if (t >= 3600) std::snprintf(b, sizeof b, "%ldh%02ldm%02lds", t / 3600, t / 60 % 60, t % 60);
  else if (t >= 60) std::snprintf(b, sizeof b, "%ldm%02lds", t / 60, t % 60);
  else std::snprintf(b, sizeof b, "%.1fs", s);
  return b;
}

void write_run_files(const fs::path& dir, const Finished& f) {
  write_file_atomic(dir / "curve.csv", f.curve);
  write_file_atomic(dir / "ae.csv", f.ae_csv);
  write_file_atomic(dir / "result.json", f.result);  // last: its presence means a complete set
}

// Temporary files an interrupted writer left in a run folder that is about to be redone.
void remove_stale_temporaries(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().filename().string().find(".tmp.") != std::string::npos) fs::remove(e.path(), ec);
}

// Rank 0's progress: a line per finished run, and one every progress_every_s while none finishes.
class ProgressLines {
 public:
  ProgressLines(const std::vector<EnsembleTodo>& todo, const EnsembleExecution& exec, bool remote)
      : todo_(todo), exec_(exec), remote_(remote), start_(clock_type::now()), last_(start_) {
    for (const auto& t : todo) total_ += t.work;
  }

  void finished(std::size_t received, const Finished& f, long partial) {
    done_ += todo_[f.todo].work;
    last_ = clock_type::now();
    if (!exec_.say) return;
    const double elapsed = seconds(last_), eta = eta_of(elapsed, partial);
    char line[512];
    std::snprintf(line, sizeof line, "run %zu of %zu done: %s (%s%.1f s; peak %.3f MPa, AE %ld); elapsed %s, ETA %s",
                  received, todo_.size(), todo_[f.todo].dir.c_str(),
                  remote_ ? ("rank " + std::to_string(f.rank) + ", ").c_str() : "", f.wall, f.peak_MPa, f.ae,
                  duration(elapsed).c_str(), received == todo_.size() ? "0s" : duration(eta).c_str());
    exec_.say(line);
  }

  void waiting(std::size_t received, long partial) {
    const auto now = clock_type::now();
    if (!exec_.say || now - last_ < std::chrono::seconds(std::max(1, exec_.progress_every_s))) return;
    last_ = now;
    const double elapsed = seconds(now);
    const double rate = elapsed > 0 ? (done_ + partial) / elapsed : 0;
    char line[256];
    std::snprintf(line, sizeof line, "%zu of %zu runs done, %.0f%% of the work; %.3g M particle-steps/s; elapsed %s, ETA %s",
                  received, todo_.size(), total_ > 0 ? 100.0 * (done_ + partial) / total_ : 100.0, rate * 1e-6,
                  duration(elapsed).c_str(), duration(eta_of(elapsed, partial)).c_str());
    exec_.say(line);
  }

 private:
  double seconds(clock_type::time_point t) const { return std::chrono::duration<double>(t - start_).count(); }
  double eta_of(double elapsed, long partial) const {
    const double rate = elapsed > 0 ? (done_ + partial) / elapsed : 0;
    return rate > 0 ? (total_ - done_ - partial) / rate : NAN;
  }

  const std::vector<EnsembleTodo>& todo_;
  const EnsembleExecution& exec_;
  bool remote_;
  clock_type::time_point start_, last_;
  long total_ = 0, done_ = 0;
};

// Rank 0: writes every run's files as they arrive, from its own workers or from the other ranks.
nlohmann::json collect(const std::vector<EnsembleTodo>& todo, const fs::path& out, const EnsembleExecution& exec,
                       const EnsembleTransport& transport, Runner& runner, std::vector<Finished>& slots) {
  const bool remote = transport.size > 1;
  ProgressLines progress(todo, exec, remote);
  nlohmann::json done = nlohmann::json::array();
  for (std::size_t received = 0; received < todo.size();) {
    std::optional<Finished> f;
    if (auto k = runner.next(std::chrono::milliseconds(remote ? 50 : 200))) f = std::move(slots[*k]);
    if (!f && remote && transport.receive) {
      if (auto msg = transport.receive()) f = unpack(*msg);
    }
    const long partial = runner.partial_work();
    if (!f) {
      progress.waiting(received, partial);
      continue;
    }
    if (f->todo >= todo.size()) throw std::runtime_error("a result message for an unknown run");
    const EnsembleTodo& t = todo[f->todo];
    write_run_files(out / t.dir, *f);
    ++received;
    done.push_back({{"dir", t.dir}, {"rank", f->rank}, {"host", f->host}, {"wall_seconds", f->wall}});
    progress.finished(received, *f, partial);
  }
  return done;
}

// The invocations before this one on DIR, from the provenance.json being replaced (a resumed or
// re-reported ensemble keeps their timings).
nlohmann::json earlier_invocations(const fs::path& out) {
  nlohmann::json history = nlohmann::json::array();
  try {
    const nlohmann::json old = read_json_file(out / "provenance.json", "provenance");
    if (old.is_object() && old.contains("ensemble") && old["ensemble"].is_object()) {
      const auto& oe = old["ensemble"];
      if (oe.contains("history") && oe["history"].is_array()) history = oe["history"];
      nlohmann::json entry = nlohmann::json::object();
      for (const char* k : {"date_utc", "command", "git_commit", "git_dirty"})
        if (old.contains(k)) entry[k] = old[k];
      for (const char* k : {"mode", "ranks", "jobs_per_rank", "threads_per_run", "hosts", "done_now", "kept",
                            "wall_seconds", "particle_steps_per_second"})
        if (oe.contains(k)) entry[k] = oe[k];
      history.push_back(entry);
      if (history.size() > 100) history.erase(history.begin(), history.end() - 100);
    }
  } catch (const std::exception&) {
    // No earlier provenance.json, or an unreadable one: no history.
  }
  return history;
}

}  // namespace

std::string host_name() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

nlohmann::json execute_ensemble(const std::vector<EnsembleTodo>& todo, const fs::path& out,
                                const EnsembleExecution& exec, const EnsembleTransport& transport) {
  const bool root = transport.rank == 0;
  std::vector<std::size_t> mine;
  for (std::size_t k = 0; k < todo.size(); ++k)
    if (static_cast<int>(k % static_cast<std::size_t>(std::max(1, transport.size))) == transport.rank)
      mine.push_back(k);
  if (root) {  // rank 0 writes every run's files
    for (const auto& t : todo) remove_stale_temporaries(out / t.dir);
    // An ensemble.json beside runs still to do describes another plan (or runs since removed): it
    // goes now, so that an interrupted re-plan leaves no finished-looking summary of the old one.
    std::error_code ec;
    if (!todo.empty()) fs::remove(out / "ensemble.json", ec);
  }

  std::vector<PlannedRun> plan;
  for (const auto& t : todo) plan.push_back({t.dir, t.params});
  std::vector<Finished> slots(todo.size());
  Runner runner(plan, mine, rank_hooks(todo, exec, transport.rank, slots));
  if (root) return collect(todo, out, exec, transport, runner, slots);
  for (std::size_t sent = 0; sent < runner.count();) {
    if (auto k = runner.next(std::chrono::milliseconds(200))) {
      transport.send(pack(slots[*k]));
      slots[*k] = {};
      ++sent;
    }
  }
  return nlohmann::json::array();
}

void write_ensemble_provenance(const fs::path& out, const nlohmann::json& provenance, const EnsembleRecord& rec,
                               const std::string& ensemble_text, const nlohmann::json& hashes) {
  nlohmann::json prov = provenance.is_object() ? provenance : nlohmann::json::object();
  prov["threads"] = rec.threads;
  std::vector<std::string> hosts;
  for (const auto& d : rec.done) {
    const std::string h = d.value("host", "");
    if (!h.empty() && std::find(hosts.begin(), hosts.end(), h) == hosts.end()) hosts.push_back(h);
  }
  prov["ensemble"] = {{"mode", rec.mode},
                      {"ranks", rec.ranks},
                      {"jobs_per_rank", rec.jobs},
                      {"threads_per_run", rec.threads},
                      {"hosts", hosts},
                      {"runs", rec.runs},
                      {"kept", rec.runs - rec.done_now},
                      {"done_now", rec.done_now},
                      {"wall_seconds", rec.wall_seconds},
                      {"particle_steps_done_now", rec.work_done},
                      {"particle_steps_per_second", rec.wall_seconds > 0 ? rec.work_done / rec.wall_seconds : 0.0},
                      {"done", rec.done},
                      {"ensemble_json_sha256", sha256_hex(ensemble_text)},
                      {"result_json_sha256", hashes}};
  prov["ensemble"]["history"] = earlier_invocations(out);
  write_file_atomic(out / "provenance.json", prov.dump(2) + "\n");
}

nlohmann::json run_local_ensemble(const EnsemblePlan& plan, const fs::path& out, int jobs,
                                  const nlohmann::json& provenance, const Say& say,
                                  const char* option) {
  const auto start = clock_type::now();
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw InputError(option, "cannot make " + out.string() + ": " + ec.message());
  const OutputLock lock(out, option);  // a second writer would redo the same runs into the same folders
  std::vector<std::string> reasons;
  const std::vector<EnsembleTodo> todo = ensemble_todo(plan, out, &reasons);
  if (say) {
    say(std::to_string(plan.runs.size()) + " runs, " + std::to_string(plan.runs.size() - todo.size()) +
        " complete, " + std::to_string(todo.size()) + " to do on " + std::to_string(jobs) + " job(s)");
    for (const auto& r : reasons) say("redo " + r);
  }
  EnsembleExecution exec;
  exec.jobs = std::max(1, jobs);
  exec.provenance = provenance;
  exec.host = host_name();
  exec.say = say;
  EnsembleRecord rec;
  rec.jobs = exec.jobs;
  rec.done = execute_ensemble(todo, out, exec);
  return finish_ensemble(plan, todo, out, provenance, start, rec);
}

nlohmann::json finish_ensemble(const EnsemblePlan& plan, const std::vector<EnsembleTodo>& todo, const fs::path& out,
                               const nlohmann::json& provenance, std::chrono::steady_clock::time_point start,
                               EnsembleRecord& record) {
  nlohmann::json hashes = nlohmann::json::object();
  const std::string text = write_ensemble_json(plan, out, &hashes);
  record.runs = plan.runs.size();
  record.done_now = todo.size();
  record.work_done = 0;
  for (const auto& t : todo) record.work_done += t.work;
  record.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_ensemble_provenance(out, provenance, record, text, hashes);
  return nlohmann::json::parse(text);
}

}  // namespace rocksph
