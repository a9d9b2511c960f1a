#include "verification/ensemble/runner.hpp"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

#include "verification/checks/paper.hpp"

namespace rocksph {

std::vector<PlannedRun> reference_runs(const std::vector<int>& schemes, const RunParams& base) {
  std::vector<PlannedRun> out;
  for (int n : schemes) out.push_back({"scheme" + std::to_string(n), scheme_params(n, base)});
  return out;
}

long particle_count(const RunParams& p) {
  return std::lround(p.geometry.width / p.geometry.dx) * std::lround(p.geometry.height / p.geometry.dx);
}

namespace {
struct Cancelled {};
}  // namespace

// Workers only compute (and call the caller's hooks); finished runs queue up for the calling thread.
struct Runner::State {
  State(const std::vector<PlannedRun>& plan_, std::vector<std::size_t> order_, RunnerOptions options_)
      : plan(plan_), order(std::move(order_)), options(std::move(options_)),
        progress(static_cast<std::size_t>(std::max(1, options.jobs))) {}

  void work(std::size_t w) {
    try {
      while (!stop) {
        const std::size_t k = next.fetch_add(1);
        if (k >= order.size()) return;
        run_one(order[k], progress[w]);
      }
    } catch (const Cancelled&) {
    } catch (...) {
      std::lock_guard lock(mutex);
      if (!error) error = std::current_exception();
      stop = true;
      cv.notify_all();
    }
  }

  void run_one(std::size_t k, std::atomic<long>& slot) {
    const PlannedRun& run = plan[k];
    if (options.started) options.started(k);
    const long np = particle_count(run.params);
    RunObserver obs;
    obs.progress_every = 20;
    obs.progress = [&](const Progress& p) {
      if (stop) throw Cancelled{};
      slot = static_cast<long>(p.step) * np;
    };
    RunResult r = run_specimen(run.params, options.threads, obs);
    if (options.finished) options.finished(k, r);
    slot = 0;
    std::lock_guard lock(mutex);
    done.push_back(k);
    cv.notify_all();
  }

  const std::vector<PlannedRun>& plan;
  std::vector<std::size_t> order;
  RunnerOptions options;
  std::vector<std::atomic<long>> progress;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::condition_variable cv;
  std::deque<std::size_t> done;
  std::exception_ptr error;
  std::vector<std::thread> workers;  // last: started once everything above exists
};

void check_memory_of_jobs(const std::vector<PlannedRun>& plan, const std::vector<std::size_t>& order, int jobs) {
  // The largest `jobs` runs of the plan may be in memory at once; validate() checked each alone, so
  // two 16 GB runs passed on a 25 GB machine (issue 24).
  std::vector<double> bytes;
  for (std::size_t k : order) bytes.push_back(static_cast<double>(particle_count(plan.at(k).params)) * kBytesPerParticle);
  const std::size_t at_once = std::min(bytes.size(), static_cast<std::size_t>(std::max(jobs, 1)));
  if (at_once < 2) return;
  std::partial_sort(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(at_once), bytes.end(), std::greater<>());
  double total = 0;
  for (std::size_t i = 0; i < at_once; ++i) total += bytes[i];
  const std::uint64_t limit = memory_limit();
  if (total <= static_cast<double>(limit)) return;
  char text[256];
  std::snprintf(text, sizeof text,
                "%zu runs at a time need about %.3g GB (%llu bytes per particle), more than the memory limit of %.3g GB "
                "(%s): run fewer at a time",
                at_once, total / 1e9, static_cast<unsigned long long>(kBytesPerParticle), static_cast<double>(limit) / 1e9,
                memory_limit_is_set() ? "--max-memory" : "the machine's memory");
  throw InputError("--jobs", text);
}

Runner::Runner(const std::vector<PlannedRun>& plan, std::vector<std::size_t> order, RunnerOptions options)
    : state_((check_memory_of_jobs(plan, order, options.jobs), std::make_unique<State>(plan, std::move(order), std::move(options)))) {
  const std::size_t n = std::min(state_->progress.size(), state_->order.size());
  for (std::size_t w = 0; w < n; ++w) state_->workers.emplace_back([s = state_.get(), w] { s->work(w); });
}

Runner::~Runner() {
  state_->stop = true;
  for (auto& t : state_->workers)
    if (t.joinable()) t.join();
}

std::optional<std::size_t> Runner::next(std::chrono::milliseconds wait) {
  std::unique_lock lock(state_->mutex);
  state_->cv.wait_for(lock, wait, [&] { return !state_->done.empty() || state_->error; });
  if (state_->error) std::rethrow_exception(state_->error);
  if (state_->done.empty()) return std::nullopt;
  const std::size_t k = state_->done.front();
  state_->done.pop_front();
  return k;
}

long Runner::partial_work() const {
  long s = 0;
  for (const auto& p : state_->progress) s += p.load();
  return s;
}

std::size_t Runner::count() const { return state_->order.size(); }

std::vector<RunResult> run_plan(const std::vector<PlannedRun>& plan, RunnerOptions options) {
  std::vector<RunResult> results(plan.size());
  auto finished = std::move(options.finished);
  options.finished = [&](std::size_t k, RunResult& r) {
    if (finished) finished(k, r);
    results[k] = std::move(r);
  };
  std::vector<std::size_t> order(plan.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  Runner runner(plan, std::move(order), std::move(options));
  for (std::size_t got = 0; got < plan.size();)
    if (runner.next(std::chrono::milliseconds(200))) ++got;
  return results;
}

}  // namespace rocksph
