// point_pool.hpp (private) — runs the point jobs of a sweep or the variants of a study as child
// processes (docs/sweeps.md), on this machine (`-j N`) or over the ranks of an MPI job.
//
// A job is one command line (`rotorlab run CASE -o DIR --set ...`) with a log file for its
// stdout and stderr and the summary.json it writes; its result is its exit code and the text of
// that summary.json, read by the process that ran it. Both pools give the results in job order
// on the root process:
//   - the local pool runs `slots` jobs at once;
//   - the MPI pool (mpi_pool.cpp, its own library librotorlab_mpi.so, loaded only when the
//     process was started by an MPI launcher) runs `slots` jobs at once on every rank; rank 0
//     hands out the next job to whichever rank has a free slot (while running its own) and
//     receives every result by message, so it never reads another rank's files.
// Each child runs with OMP_NUM_THREADS from point_threads() and without the launcher's variables.
#pragma once
#include <rotorlab/export.hpp>

#include <sys/types.h>

#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace CLI { class App; }

namespace rotorlab {

struct PointJob {
  std::vector<std::string> argv;  ///< argv[0]: the executable
  std::string log;                ///< stdout and stderr of the child (its folder is created)
  std::string summary;            ///< summary.json the child writes ("" none to read)
};

struct PointResult {
  int exit_code = -1;    ///< 128 + signal for a child ended by a signal, 127 when it could not start
  std::string summary;   ///< the text of the job's summary.json, "" when it wrote none
  std::string where;     ///< "" on the local pool, else "rank R on HOST"
};

/// How many jobs each process runs at once, and their threads (0: from the allocation).
struct PoolOptions {
  int slots = 1;
  int threads = 0;
};

/// The CPUs of this process: OMP_NUM_THREADS when set, else the CPUs it may run on, at most the
/// machine's CPUs / `ranks_on_node` (the MPI ranks sharing this machine).
ROTORLAB_API int cpu_allocation(int ranks_on_node);

/// The OpenMP threads of one job: `o.threads` when given, else allocation / slots (at least 1).
ROTORLAB_API int point_threads(const PoolOptions& o, int allocation);

/// The text of `-j N` (slots, 1 to 256) and `--threads N` (1 to 1024) as given on the command
/// line ("" when absent), declared on a CLI11 app by add_pool_options.
struct PoolArgs {
  std::string jobs, threads;
};
ROTORLAB_API void add_pool_options(CLI::App& app, PoolArgs& a);
/// Checks PoolArgs into `o`. Returns "" or the message naming the option and its valid values.
ROTORLAB_API std::string apply_pool_args(const PoolArgs& a, PoolOptions& o);

/// The executable of the jobs: $ROTORLAB_EXE (tests that drive the command from another binary
/// or through a wrapper), else this process's executable.
ROTORLAB_API std::string point_executable();

/// The child processes of one process's jobs.
class ROTORLAB_API PointProcesses {
 public:
  explicit PointProcesses(int threads);
  /// Starts job `index`; a job that cannot start is finished at once with exit code 127.
  void start(std::size_t index, const PointJob& job);
  /// The jobs started and not yet reaped.
  std::size_t running() const { return running_.size() + failed_.size(); }
  /// The jobs that have finished; with `block`, waits for at least one while any runs.
  std::vector<std::pair<std::size_t, PointResult>> reap(bool block);

 private:
  std::vector<std::string> env_;
  std::map<pid_t, std::pair<std::size_t, std::string>> running_;  // pid: index, summary path
  std::vector<std::pair<std::size_t, PointResult>> failed_;
};

/// Called on the root as each job finishes: its index and result.
using PointProgress = std::function<void(std::size_t, const PointResult&)>;

class ROTORLAB_API PointPool {
 public:
  virtual ~PointPool() = default;
  /// false on the MPI ranks other than 0: they call serve() instead of run().
  virtual bool root() const { return true; }
  /// Runs every job across the pool and returns the results in job order.
  virtual std::vector<PointResult> run(const std::vector<PointJob>& jobs, const PoolOptions& o,
                                       const PointProgress& progress) = 0;
  /// Ends the pool with the command's exit code (the MPI ranks other than 0 return it).
  virtual void finish(int exit_code) {}
  /// On the MPI ranks other than 0: runs the jobs rank 0 hands out until it finishes; returns
  /// the exit code it finished with.
  virtual int serve() { return 0; }
  /// One line for the progress report: where the jobs run, how many at once, their threads.
  virtual std::string describe(const PoolOptions& o) const = 0;
};

/// The MPI pool when this process was started by an MPI launcher (OMPI_COMM_WORLD_SIZE,
/// PMIX_RANK, PMI_SIZE or PMI_RANK in the environment), else the local pool. Throws Error when
/// launched by MPI and librotorlab_mpi.so cannot be loaded.
ROTORLAB_API std::unique_ptr<PointPool> make_point_pool();

/// The MPI launcher variable found in the environment ("" none).
ROTORLAB_API std::string mpi_launcher_variable();

/// Runs `body` as the root of `pool`: on the other MPI ranks it serves the jobs instead. The pool
/// is finished with body's exit code (2 for a ConfigError, 1 for another exception, rethrown).
ROTORLAB_API int run_on_pool(PointPool& pool, const std::function<int()>& body);

}  // namespace rotorlab

// The entry point of librotorlab_mpi.so: an MPI pool over MPI_COMM_WORLD (MPI_Init done).
extern "C" ROTORLAB_API rotorlab::PointPool* rotorlab_make_mpi_pool_v1();
