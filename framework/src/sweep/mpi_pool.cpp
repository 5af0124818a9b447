// mpi_pool.cpp — the MPI pool of point_pool.hpp, built as librotorlab_mpi.so (the only code that
// calls MPI) and loaded by make_point_pool() when the process was started by an MPI launcher.
//
// Every rank runs `slots` jobs at once as child processes. Rank 0 hands out the jobs in order to
// whichever rank asks (a rank asks when it has a free slot) and runs its own at the same time;
// each rank sends every result (index, exit code, the text of its summary.json) to rank 0. Waits
// poll with 1 ms naps instead of blocking in MPI: a blocking receive of Open MPI spins on a core
// that a job needs, and rank 0 must answer while its own jobs run.
//
// Messages (MPI_BYTE, on MPI_COMM_WORLD): rank 0 → rank r: kGo {slots, threads}, kJob {index
// (-1: none left), argv, log, summary}, kDone {exit code}; rank r → rank 0: kRequest {},
// kResult {index, exit code, summary, where}.
#include "sweep/point_pool.hpp"

#include <mpi.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>

namespace rotorlab {
namespace {

enum Tag { kGo = 1, kJob, kDone, kRequest, kResult };

struct Writer {
  std::string b;
  Writer& num(std::int64_t v) {
    b.append(reinterpret_cast<const char*>(&v), sizeof v);
    return *this;
  }
  Writer& str(const std::string& s) {
    num(static_cast<std::int64_t>(s.size()));
    b += s;
    return *this;
  }
};

struct Reader {
  const std::string& b;
  std::size_t at = 0;
  std::int64_t num() {
    std::int64_t v = 0;
    if (at + sizeof v <= b.size()) std::memcpy(&v, b.data() + at, sizeof v);
    at += sizeof v;
    return v;
  }
  std::string str() {
    const auto n = static_cast<std::size_t>(num());
    std::string s = at <= b.size() ? b.substr(at, n) : std::string();
    at += n;
    return s;
  }
};

void nap() {
  timespec t{0, 1000000};
  nanosleep(&t, nullptr);
}

void send(int dest, int tag, const std::string& data) {
  MPI_Send(data.data(), static_cast<int>(data.size()), MPI_BYTE, dest, tag, MPI_COMM_WORLD);
}

// The next message from `source` (or MPI_ANY_SOURCE) when one has arrived.
bool try_receive(int source, int& tag, int& from, std::string& data) {
  int flag = 0;
  MPI_Status st;
  MPI_Iprobe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
  if (!flag) return false;
  int n = 0;
  MPI_Get_count(&st, MPI_BYTE, &n);
  data.assign(static_cast<std::size_t>(n), '\0');
  MPI_Recv(data.data(), n, MPI_BYTE, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  tag = st.MPI_TAG;
  from = st.MPI_SOURCE;
  return true;
}

int receive_from_root(std::string& data) {
  int tag = 0, from = 0;
  while (!try_receive(0, tag, from, data)) nap();
  return tag;
}

struct RankInfo {
  char host[64];
  int ranks_on_node, allocation;
};

class MpiPool final : public PointPool {
 public:
  MpiPool() {
    MPI_Init(nullptr, nullptr);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    MPI_Comm node;
    MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
    RankInfo me{};
    MPI_Comm_size(node, &me.ranks_on_node);
    MPI_Comm_free(&node);
    me.allocation = cpu_allocation(me.ranks_on_node);
    gethostname(me.host, sizeof me.host - 1);
    allocation_ = me.allocation;
    where_ = "rank " + std::to_string(rank_) + " on " + me.host;
    ranks_.resize(rank_ == 0 ? static_cast<std::size_t>(size_) : 1);
    MPI_Gather(&me, sizeof me, MPI_BYTE, ranks_.data(), sizeof me, MPI_BYTE, 0, MPI_COMM_WORLD);
  }
  ~MpiPool() override { MPI_Finalize(); }

  bool root() const override { return rank_ == 0; }

  std::vector<PointResult> run(const std::vector<PointJob>& jobs, const PoolOptions& o,
                               const PointProgress& progress) override {
    for (int r = 1; r < size_; ++r) send(r, kGo, Writer().num(o.slots).num(o.threads).b);
    std::vector<PointResult> results(jobs.size());
    std::size_t next = 0, done = 0;
    int stopped = 0;  // ranks told that no job is left
    auto record = [&](std::size_t i, PointResult r) {
      results[i] = std::move(r);
      ++done;
      if (progress) progress(i, results[i]);
    };
    PointProcesses procs(point_threads(o, allocation_));
    while (done < jobs.size() || stopped < size_ - 1) {
      bool busy = false;
      while (next < jobs.size() && procs.running() < static_cast<std::size_t>(o.slots)) procs.start(next, jobs[next]), ++next;
      for (auto& [i, r] : procs.reap(false)) {
        r.where = where_;
        record(i, std::move(r));
        busy = true;
      }
      int tag = 0, from = 0;
      std::string data;
      while (try_receive(MPI_ANY_SOURCE, tag, from, data)) {
        busy = true;
        if (tag == kResult) {
          Reader in{data};
          const auto i = static_cast<std::size_t>(in.num());
          PointResult r;
          r.exit_code = static_cast<int>(in.num());
          r.summary = in.str();
          r.where = in.str();
          if (i < results.size()) record(i, std::move(r));
        } else if (tag == kRequest && next < jobs.size()) {
          Writer w;
          w.num(static_cast<std::int64_t>(next)).num(static_cast<std::int64_t>(jobs[next].argv.size()));
          for (const auto& a : jobs[next].argv) w.str(a);
          send(from, kJob, w.str(jobs[next].log).str(jobs[next].summary).b);
          ++next;
        } else if (tag == kRequest) {
          send(from, kJob, Writer().num(-1).b);
          ++stopped;
        }
      }
      if (!busy) nap();
    }
    return results;
  }

  void finish(int exit_code) override {
    if (rank_ == 0)
      for (int r = 1; r < size_; ++r) send(r, kDone, Writer().num(exit_code).b);
  }

  int serve() override {
    std::string data;
    while (true) {
      const int tag = receive_from_root(data);
      Reader in{data};
      if (tag == kDone) return static_cast<int>(in.num());
      if (tag != kGo) continue;
      PoolOptions o;
      o.slots = static_cast<int>(in.num());
      o.threads = static_cast<int>(in.num());
      if (work(o, data)) return static_cast<int>(Reader{data}.num());
    }
  }

  std::string describe(const PoolOptions& o) const override {
    int lo = 1 << 30, hi = 0;
    std::vector<std::string> hosts;
    for (const auto& r : ranks_) {
      const int t = point_threads(o, r.allocation);
      lo = std::min(lo, t), hi = std::max(hi, t);
      if (std::find(hosts.begin(), hosts.end(), r.host) == hosts.end()) hosts.push_back(r.host);
    }
    const std::string threads = lo == hi ? std::to_string(lo) + (lo == 1 ? " thread" : " threads") + " each"
                                         : std::to_string(lo) + " to " + std::to_string(hi) + " threads each by rank";
    return std::to_string(size_) + " MPI ranks on " + std::to_string(hosts.size()) + (hosts.size() == 1 ? " host" : " hosts") +
           ", " + std::to_string(o.slots) + " at a time per rank, " + threads;
  }

 private:
  // A rank other than 0: asks for a job whenever a slot is free, sends each result. True when
  // rank 0 finished the pool meanwhile (its kDone in `data`; rank 0 failed during the run).
  bool work(const PoolOptions& o, std::string& data) {
    PointProcesses procs(point_threads(o, allocation_));
    bool more = true;
    while (more || procs.running() > 0) {
      while (more && procs.running() < static_cast<std::size_t>(o.slots)) {
        send(0, kRequest, "");
        int tag = 0;
        while ((tag = receive_from_root(data)) != kJob)
          if (tag == kDone) return true;
        Reader in{data};
        const std::int64_t index = in.num();
        if (index < 0) {
          more = false;
          break;
        }
        PointJob job;
        job.argv.resize(static_cast<std::size_t>(in.num()));
        for (auto& a : job.argv) a = in.str();
        job.log = in.str();
        job.summary = in.str();
        procs.start(static_cast<std::size_t>(index), job);
      }
      for (auto& [i, r] : procs.reap(true))
        send(0, kResult, Writer().num(static_cast<std::int64_t>(i)).num(r.exit_code).str(r.summary).str(where_).b);
    }
    return false;
  }

  int rank_ = 0, size_ = 1, allocation_ = 1;
  std::string where_;
  std::vector<RankInfo> ranks_;
};

}  // namespace
}  // namespace rotorlab

extern "C" rotorlab::PointPool* rotorlab_make_mpi_pool_v1() { return new rotorlab::MpiPool(); }
