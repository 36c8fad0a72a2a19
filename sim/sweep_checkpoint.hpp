// Sweeps that survive being stopped: the partial result of a sweep written to a file as it goes,
// and a later run of the same sweep that continues from it.
//
// The checkpoint is the sweep's own JSON report (sweep_to_json) over the n codes finished so far,
// built from each n code's result as it completes (SweepConfig::on_n_done) with
// SweepResult::merge, the same exact join as the shard merge. A resumed run sweeps only the other
// n codes and merges them into it, so any number of stops and resumes gives the bits of one
// uninterrupted run (wall_s aside: it sums the runs). An n code being swept when the process
// stops is swept again; n codes are the unit of work.
//
// The file names what identifies the sweep: the architecture, the options that change the result
// (engine, shard, n codes, cos range and format, mismatches kept), the build of the models
// (util::self_exe_hash) and a hash of its result. A resume refuses (InputError, exit code 2) a
// checkpoint that differs in any of them or does not parse, naming the reason.
//
// SIGINT and SIGTERM, while the sweep runs, write a last checkpoint and end the process with the
// code the caller gives (brdfsim: cli::kExitCheckpointed). They are blocked in every thread and
// taken by the writer thread (sigtimedwait), which also writes every `every_s` seconds; so a
// signal never lands in the middle of the sweep's own code. After the last n code a signal no
// longer stops the run: the report is written and the command ends as usual.
#pragma once

#include <cstddef>
#include <string>

#include "sim/sweep.hpp"

namespace brdf::sim {

/// brdfsim sweep's --checkpoint-every. A write of 1,024 n codes' statistics took 10-13 ms of CPU
/// here (brdfsim bench measures it): a quarter of a percent of the interval.
constexpr double kCheckpointEveryS = 5.0;

struct CheckpointOptions {
  std::string path;                    ///< the checkpoint file (brdfsim: OUT/checkpoint.json)
  double every_s = kCheckpointEveryS;  ///< seconds between writes while the sweep runs
  bool resume = false;         ///< continue from `path` if it exists (else start from scratch)
  bool handle_signals = true;  ///< SIGINT/SIGTERM write a last checkpoint and exit
  int signal_exit_code = 75;   ///< the exit code after such a signal
};

/// What the checkpointing of one sweep cost (brdfsim bench reports it).
struct CheckpointCost {
  unsigned writes = 0;  ///< checkpoint files written
  /// CPU time of the writer thread: joining the n codes done, serialising, writing. The sweep's
  /// threads only queue a copy of each n code's result.
  double write_cpu_s = 0;
  std::size_t resumed_codes = 0;  ///< n codes taken from the checkpoint instead of swept
};

/// The sweep `cfg` with a checkpoint: resumed from `o.path` when asked and present, written
/// every o.every_s seconds while it runs. The result is what run_sweep(cfg) returns for the
/// whole sweep. The caller removes the checkpoint (remove_checkpoint) once its report is
/// written. `cost`, if given, receives what the checkpointing cost.
SweepResult run_checkpointed(SweepConfig cfg, const CheckpointOptions& o,
                             CheckpointCost* cost = nullptr);

/// Deletes the checkpoint file, if any.
void remove_checkpoint(const std::string& path);

}  // namespace brdf::sim
