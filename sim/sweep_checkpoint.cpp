#include "sim/sweep_checkpoint.hpp"

#include <pthread.h>
#include <signal.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "sim/sweep_report.hpp"
#include "sim/util/error.hpp"
#include "sim/util/fs.hpp"
#include "sim/util/hash.hpp"
#include "sim/util/parallel.hpp"
#include "sim/util/timer.hpp"

namespace brdf::sim {
namespace {

using ojson = nlohmann::ordered_json;

constexpr int kFormat = 1;  // of the checkpoint file; another value is refused

// What changes the result besides the architecture and the build: compared on resume.
ojson options_json(const SweepConfig& cfg) {
  std::vector<std::uint32_t> codes = cfg.n_codes;
  std::sort(codes.begin(), codes.end());
  return {{"engine", cfg.rtl ? "rtl" : "golden"},
          {"shard", cfg.shard.str()},
          {"n_codes", codes},
          {"cos_range", {cfg.cos_lo, cfg.cos_hi}},
          {"cos_frac", cfg.cos_frac},
          {"cell_error", cfg.cell_error},
          {"keep_mismatches", cfg.keep_mismatches}};
}

// A value in a message: its JSON, shortened.
std::string shown(const ojson& v) {
  const std::string s = v.dump();
  return s.size() <= 60 ? s : s.substr(0, 57) + "...";
}

// A list of n codes as --n takes it ("0-511,700"), shortened; other values as shown().
std::string shown_codes(const ojson& v) {
  if (!v.is_array() ||
      !std::all_of(v.begin(), v.end(), [](const ojson& e) { return e.is_number_unsigned(); })) {
    return shown(v);
  }
  std::string s;
  for (std::size_t i = 0; i < v.size();) {
    std::size_t j = i;
    while (j + 1 < v.size() && v[j + 1].get<std::uint64_t>() == v[j].get<std::uint64_t>() + 1) ++j;
    s += (i ? "," : "") + std::to_string(v[i].get<std::uint64_t>()) +
         (j > i ? "-" + std::to_string(v[j].get<std::uint64_t>()) : "");
    i = j + 1;
  }
  return "'" + (s.size() <= 60 ? s : s.substr(0, 57) + "...") + "'";
}

// The header of every checkpoint of this sweep: what a resume compares. The build's identity
// (sweep_build_id: the executable's hash and the lanes model's key) is taken only here, when a
// checkpoint is written or read: a sweep shorter than its checkpoint interval never reads it.
ojson header_json(const arch::Config& a, const ojson& options) {
  return {{"brdfsim_checkpoint", kFormat},
          {"arch", a.name},
          {"model", sweep_build_id(a, options.value("engine", "") == "rtl")},
          {"options", options}};
}

// The header, the hash of the result's text and the result, serialised once.
std::string checkpoint_text(const arch::Config& a, const ojson& options, const SweepResult& r) {
  const std::string result = sweep_to_json(r).dump();
  ojson head = header_json(a, options);
  head["result_hash"] = util::hash_hex(result);
  std::string text = head.dump();
  text.pop_back();  // its closing brace: the result goes last
  return text + ",\"result\":" + result + "}\n";
}

// The part of the sweep a checkpoint holds, after every check that it is this sweep's.
SweepResult load(const CheckpointOptions& o, const SweepConfig& cfg) {
  auto refuse = [&](const std::string& why) {
    return InputError("--resume: checkpoint '" + o.path + "' " + why +
                      " (run without --resume to start the sweep again)");
  };
  ojson j;
  try {
    j = ojson::parse(util::read_file(o.path));
  } catch (const nlohmann::json::parse_error& e) {
    throw refuse(std::string("is corrupt: not valid JSON (") + e.what() + ")");
  }
  const ojson want = header_json(*cfg.arch, options_json(cfg));
  if (!j.is_object() || !j.contains("brdfsim_checkpoint") || j["brdfsim_checkpoint"] != kFormat) {
    throw refuse("is not a brdfsim sweep checkpoint of format " + std::to_string(kFormat));
  }
  if (!j.contains("result") || !j.contains("result_hash") ||
      j["result_hash"] != util::hash_hex(j["result"].dump())) {
    throw refuse("is corrupt: its result does not match its hash");
  }
  if (j.value("arch", ojson()) != want["arch"]) {
    throw refuse("is of architecture " + shown(j.value("arch", ojson())) + ", this sweep is of '" +
                 cfg.arch->name + "'");
  }
  const ojson theirs = j.value("options", ojson::object());
  for (const auto& [key, value] : want["options"].items()) {
    const ojson t = theirs.is_object() ? theirs.value(key, ojson()) : ojson();
    if (t != value) {
      auto show = key == "n_codes" ? shown_codes : shown;
      throw refuse("was written with other options: " + key + " " + show(t) + " there, " +
                   show(value) + " here");
    }
  }
  // After the options: the engine decides what the build's identity covers.
  if (j.value("model", ojson()) != want["model"]) {
    throw refuse("was written by another build of the models (executable hash and lanes model " +
                 shown(j.value("model", ojson())) + ", this one " + shown(want["model"]) + ")");
  }
  SweepResult r;
  try {
    r = sweep_from_json(j["result"]);
  } catch (const std::invalid_argument& e) {
    throw refuse(std::string("is corrupt: ") + e.what());
  }
  const auto& all = want["options"]["n_codes"];
  for (std::uint32_t n : r.n_codes) {
    if (std::find(all.begin(), all.end(), n) == all.end()) {
      throw refuse("is corrupt: it holds n code " + std::to_string(n) +
                   ", not one of this sweep's");
    }
  }
  return r;
}

// The thread that writes the checkpoint every o.every_s seconds and on SIGINT/SIGTERM, and the
// part of the sweep done so far, joined from each n code's result as it comes.
class Writer {
 public:
  Writer(const CheckpointOptions& o, const arch::Config& a, ojson options, SweepResult done)
      : o_(o),
        arch_(a),
        options_(std::move(options)),
        done_(std::move(done)),
        wall_before_(done_.wall_s) {
    // Blocked here, before the sweep's threads exist, so every thread inherits it and only
    // sigtimedwait() in loop() takes them; wake() only ends the loop.
    sigemptyset(&set_);
    sigaddset(&set_, wake());
    if (o_.handle_signals) {
      sigaddset(&set_, SIGINT);
      sigaddset(&set_, SIGTERM);
    }
    pthread_sigmask(SIG_BLOCK, &set_, nullptr);
    thread_ = std::thread([this] { loop(); });
  }
  ~Writer() { stop(); }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // SweepConfig::on_n_done, on the sweep's threads: only queued, so they spend no more than a
  // copy on it; the writer joins the queue into the result when it writes.
  void record(const SweepResult& piece) {
    const std::lock_guard<std::mutex> lock(mu_);
    queued_.push_back(piece);
  }

  // Ends the thread. No last write: the caller's report follows at once, and a stop before it
  // is written costs at most one interval of the sweep.
  CheckpointCost finish() {
    stop();
    return cost_;
  }

 private:
  static int wake() { return SIGRTMIN; }

  void stop() {
    if (!thread_.joinable()) return;
    stop_ = true;
    pthread_kill(thread_.native_handle(), wake());
    thread_.join();
  }

  void loop() {
    util::Stopwatch since;
    while (!stop_) {
      const double wait = std::max(0.0, o_.every_s - since.seconds());
      timespec ts{static_cast<time_t>(wait), static_cast<long>((wait - std::floor(wait)) * 1e9)};
      const int sig = sigtimedwait(&set_, nullptr, &ts);
      if (sig == SIGINT || sig == SIGTERM) stopped_by(sig);
      if (stop_ || since.seconds() < o_.every_s) continue;
      since.restart();
      write(false);
    }
  }

  [[noreturn]] void stopped_by(int sig) {
    const char* name = sig == SIGINT ? "SIGINT" : "SIGTERM";
    if (write(true)) {
      std::fprintf(stderr,
                   "\nsweep: %s: stopped; checkpoint '%s' holds %zu n codes: run again with "
                   "--resume (exit code %d)\n",
                   name, o_.path.c_str(), done_.n_codes.size(), o_.signal_exit_code);
      // _Exit, not exit: the sweep's threads still run and static destructors would race them.
      std::_Exit(o_.signal_exit_code);
    }
    std::fprintf(stderr, "\nsweep: %s: stopped; no new checkpoint written\n", name);
    std::_Exit(1);
  }

  // Joins the queued n codes into the result and writes it, when something is new (or always).
  // A failed write is reported and the sweep goes on: the next may succeed, and the report at
  // the end is written (or fails) on its own. Its CPU time, not wall: what it takes from the
  // sweep's threads on a busy machine.
  bool write(bool always) {
    const double cpu0 = util::thread_cpu_seconds();
    std::vector<SweepResult> queued;
    {
      const std::lock_guard<std::mutex> lock(mu_);
      queued.swap(queued_);
    }
    if (queued.empty() && !always) return true;
    for (const SweepResult& p : queued) done_.merge(p);
    done_.wall_s = wall_before_ + run_.seconds();
    try {
      util::write_file_atomic(o_.path, checkpoint_text(arch_, options_, done_));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "sweep: checkpoint not written: %s\n", e.what());
      return false;
    }
    ++cost_.writes;
    cost_.write_cpu_s += util::thread_cpu_seconds() - cpu0;
    return true;
  }

  const CheckpointOptions o_;
  const arch::Config& arch_;
  const ojson options_;
  std::mutex mu_;
  std::vector<SweepResult> queued_;  // under mu_
  SweepResult done_;                 // the writer thread's only
  const double wall_before_;
  const util::Stopwatch run_;
  CheckpointCost cost_;
  sigset_t set_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace

SweepResult run_checkpointed(SweepConfig cfg, const CheckpointOptions& o, CheckpointCost* cost) {
  if (cfg.arch == nullptr)
    throw std::invalid_argument("sweep: no architecture configured (see sweep_config())");
  const std::size_t total = cfg.n_codes.size();
  const unsigned threads = util::thread_count(cfg.threads, total);
  const bool found = o.resume && util::exists(o.path);
  if (o.resume && !found)
    std::cerr << "sweep: no checkpoint '" << o.path << "' yet: starting from the first n code\n";
  if (!o.resume && util::exists(o.path))
    std::cerr << "sweep: replacing the checkpoint '" << o.path << "' (--resume continues one)\n";
  SweepResult before = found ? load(o, cfg) : empty_result(cfg);
  if (!found) before.threads = 0;  // no thread has run any of it
  std::vector<std::uint32_t> rest_codes;
  for (std::uint32_t n : cfg.n_codes) {
    if (!std::binary_search(before.n_codes.begin(), before.n_codes.end(), n))
      rest_codes.push_back(n);
  }
  if (found) {
    std::cerr << "sweep: resumed from '" << o.path << "': " << before.n_codes.size() << " of "
              << total << " n codes done, " << rest_codes.size() << " to go\n";
  }
  SweepResult whole = before;
  Writer w(o, *cfg.arch, options_json(cfg), before);
  cfg.on_n_done = [&w](const SweepResult& piece) { w.record(piece); };
  cfg.n_codes = rest_codes;
  if (!rest_codes.empty()) {
    const SweepResult rest = run_sweep(cfg);
    whole.merge(rest);
    whole.wall_s = before.wall_s + rest.wall_s;
  }
  // As one uninterrupted run of these options reports them.
  whole.shards = {cfg.shard.str()};
  whole.threads = threads;
  CheckpointCost c = w.finish();
  c.resumed_codes = before.n_codes.size();
  if (cost != nullptr) *cost = c;
  return whole;
}

void remove_checkpoint(const std::string& path) { std::remove(path.c_str()); }

}  // namespace brdf::sim
