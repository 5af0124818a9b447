#include "sweep/point_pool.hpp"

#include "sim/simulation.hpp"

#include <CLI/CLI.hpp>

#include <rotorlab/error.hpp>

#include <dlfcn.h>
#include <fcntl.h>
#include <omp.h>
#include <sched.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

extern char** environ;

namespace fs = std::filesystem;

namespace rotorlab {
namespace {

// The variables by which an MPI launcher tells a process its rank; a child that kept them would
// take itself for a rank of the job.
const char* const kLauncherVariables[] = {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE", "PMI_RANK"};
bool launcher_variable(const char* e) {
  return std::strncmp(e, "OMPI_", 5) == 0 || std::strncmp(e, "PMIX_", 5) == 0 || std::strncmp(e, "PMI_", 4) == 0;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  if (in) s << in.rdbuf();
  return s.str();
}

class LocalPool final : public PointPool {
 public:
  std::vector<PointResult> run(const std::vector<PointJob>& jobs, const PoolOptions& o,
                               const PointProgress& progress) override {
    std::vector<PointResult> results(jobs.size());
    PointProcesses procs(point_threads(o, cpu_allocation(1)));
    std::size_t next = 0, done = 0;
    // After SIGINT/SIGTERM (request_stop) no job starts; the running ones stop by the same
    // signal, and the jobs never started count as ended by it.
    while (done < next || (next < jobs.size() && !stop_signal())) {
      while (next < jobs.size() && !stop_signal() && procs.running() < static_cast<std::size_t>(o.slots))
        procs.start(next, jobs[next]), ++next;
      for (auto& [i, r] : procs.reap(true)) {
        results[i] = std::move(r);
        ++done;
        if (progress) progress(i, results[i]);
      }
    }
    if (const int sig = stop_signal(); sig && next < jobs.size()) {
      std::fprintf(stderr, "rotorlab: error: interrupted by signal %d: %zu of %zu points not started\n", sig,
                   jobs.size() - next, jobs.size());
      for (std::size_t i = next; i < jobs.size(); ++i) results[i].exit_code = 128 + sig;
    }
    return results;
  }
  std::string describe(const PoolOptions& o) const override {
    const int t = point_threads(o, cpu_allocation(1));
    return std::to_string(o.slots) + " at a time, " + std::to_string(t) + " thread" + (t == 1 ? "" : "s") + " each";
  }
};

}  // namespace

int cpu_allocation(int ranks_on_node) {
  if (const char* e = std::getenv("OMP_NUM_THREADS"); e && std::atoi(e) > 0) return std::atoi(e);
  cpu_set_t set;
  int mine = 0;
  if (sched_getaffinity(0, sizeof set, &set) == 0) mine = CPU_COUNT(&set);
  if (mine < 1) mine = omp_get_num_procs();
  const long online = sysconf(_SC_NPROCESSORS_ONLN);
  const int share = static_cast<int>(std::max(1L, online / std::max(1, ranks_on_node)));
  return std::max(1, std::min(mine, share));
}

int point_threads(const PoolOptions& o, int allocation) {
  return o.threads > 0 ? o.threads : std::max(1, allocation / std::max(1, o.slots));
}

void add_pool_options(CLI::App& app, PoolArgs& a) {
  app.add_option("-j,--jobs", a.jobs)->expected(1);
  app.add_option("--threads", a.threads)->expected(1);
}

std::string apply_pool_args(const PoolArgs& a, PoolOptions& o) {
  for (const bool jobs : {true, false}) {
    const std::string& text = jobs ? a.jobs : a.threads;
    if (text.empty()) continue;
    const long hi = jobs ? 256 : 1024;
    char* end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (*end != '\0' || v < 1 || v > hi)
      return std::string(jobs ? "-j needs a number of points run at once" : "--threads needs a number of OpenMP threads per point") +
             " in [1, " + std::to_string(hi) + "], not '" + text + "'";
    (jobs ? o.slots : o.threads) = static_cast<int>(v);
  }
  return "";
}

std::string point_executable() {
  if (const char* e = std::getenv("ROTORLAB_EXE")) return e;
  std::error_code ec;
  return fs::read_symlink("/proc/self/exe", ec).string();
}

PointProcesses::PointProcesses(int threads) {
  for (char** e = environ; *e; ++e)
    if (std::strncmp(*e, "OMP_NUM_THREADS=", 16) != 0 && !launcher_variable(*e)) env_.push_back(*e);
  env_.push_back("OMP_NUM_THREADS=" + std::to_string(threads));
}

void PointProcesses::start(std::size_t index, const PointJob& job) {
  std::vector<char*> argv, envp;
  std::vector<std::string> args = job.argv, env = env_;
  for (auto& x : args) argv.push_back(x.data());
  argv.push_back(nullptr);
  for (auto& x : env) envp.push_back(x.data());
  envp.push_back(nullptr);
  std::error_code ec;
  fs::create_directories(fs::path(job.log).parent_path(), ec);  // a rank that does not share DIR
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, job.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) {
    std::fprintf(stderr, "rotorlab: error: cannot start %s: %s\n", argv[0], std::strerror(rc));
    PointResult r;
    r.exit_code = 127;
    failed_.emplace_back(index, r);
    return;
  }
  running_[pid] = {index, job.summary};
}

std::vector<std::pair<std::size_t, PointResult>> PointProcesses::reap(bool block) {
  std::vector<std::pair<std::size_t, PointResult>> out;
  out.swap(failed_);
  auto finished = [&](pid_t pid, int st) {
    const auto it = running_.find(pid);
    if (it == running_.end()) return;
    PointResult r;
    r.exit_code = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    if (!it->second.second.empty()) r.summary = read_text(it->second.second);
    out.emplace_back(it->second.first, std::move(r));
    running_.erase(it);
  };
  for (auto it = running_.begin(); it != running_.end();) {
    const pid_t pid = it->first;
    ++it;
    int st = 0;
    if (::waitpid(pid, &st, WNOHANG) == pid) finished(pid, st);
  }
  while (block && out.empty() && !running_.empty()) {
    int st = 0;
    const pid_t pid = ::waitpid(-1, &st, 0);
    if (pid < 0 && errno != EINTR) break;
    if (pid > 0) finished(pid, st);
  }
  return out;
}

std::string mpi_launcher_variable() {
  for (const char* v : kLauncherVariables)
    if (std::getenv(v)) return v;
  return "";
}

std::unique_ptr<PointPool> make_point_pool() {
  const std::string var = mpi_launcher_variable();
  if (var.empty()) return std::make_unique<LocalPool>();
  // librotorlab_mpi.so lies beside this library: rotorlab run and the -j pool never load MPI.
  Dl_info self{};
  dladdr(reinterpret_cast<void*>(&make_point_pool), &self);
  const std::string lib = (fs::path(self.dli_fname ? self.dli_fname : "").parent_path() / "librotorlab_mpi.so").string();
  // RTLD_GLOBAL: Open MPI's own components resolve libmpi's symbols through the global scope
  void* h = dlopen(lib.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (!h)
    throw Error("started by an MPI launcher (" + var + " is set) but the MPI support cannot be loaded: " + dlerror() +
                "; build rotorlab with libopenmpi-dev installed, or run without mpirun (-j N)");
  auto make = reinterpret_cast<PointPool* (*)()>(dlsym(h, "rotorlab_make_mpi_pool_v1"));
  if (!make) throw Error(lib + " has no rotorlab_make_mpi_pool_v1");
  return std::unique_ptr<PointPool>(make());
}

int run_on_pool(PointPool& pool, const std::function<int()>& body) {
  if (!pool.root()) return pool.serve();
  int rc = 1;
  try {
    rc = body();
  } catch (const ConfigError&) {
    pool.finish(2);
    throw;
  } catch (...) {
    pool.finish(1);
    throw;
  }
  pool.finish(rc);
  return rc;
}

}  // namespace rotorlab
