// rotorlab sweep and study under `mpirun --oversubscribe -np 2` (docs/sweeps.md): the 50-point
// Caradonna-Tung collective sweep gives the table of -j 1, also when the ranks do not share the
// output directory; failing points are recorded and the others complete; exit codes and
// messages as with -j; a two-variant study writes its report. Every command is the real
// bin/rotorlab under the mpirun CMake found (ROTORLAB_MPIEXEC), which, as root (CI), needs the
// OMPI_ALLOW_RUN_AS_ROOT pair that this test sets.
#include "app/cli.hpp"
#include "sweep/point_pool.hpp"
#include "sweep/sweep_test_support.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

using sweep_test::column;
using sweep_test::read_csv;

namespace {
const std::string kSrc = ROTORLAB_SOURCE_DIR;
const std::string kExe = std::string(ROTORLAB_BINARY_DIR) + "/bin/rotorlab";
const std::string kSweep = kSrc + "/configs/sweeps/caradonna_tung_collective.yaml";
const bool kEnvSet = setenv("ROTORLAB_EXE", kExe.c_str(), 1) == 0 && setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1) == 0 &&
                     setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1) == 0;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string fresh(const std::string& tag) { return sweep_test::fresh("mpi_" + tag); }

// Runs `mpirun --oversubscribe -np 2 ARGS` (OMP_NUM_THREADS unset: the ranks' threads come from
// their allocation); returns its exit code, its stderr in *err.
int mpirun(const std::string& args, std::string* err, const std::string& tag) {
  const std::string log = fresh(tag + ".stderr");
  const std::string cmd = std::string("env -u OMP_NUM_THREADS ") + ROTORLAB_MPIEXEC + " --oversubscribe -np 2 " +
                          args + " > /dev/null 2> " + log;
  const int st = std::system(cmd.c_str());
  *err = slurp(log);
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (auto at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

// The threads of each point under mpirun, from rank 0's layout line "..., 1 at a time per rank,
// N threads each": at least 1, at most the machine's CPUs / 2 ranks.
int mpi_threads(const std::string& err) {
  const std::string key = " at a time per rank, ";
  const auto at = err.find(key);
  if (at == std::string::npos) return ADD_FAILURE() << err, 0;
  const int n = std::atoi(err.c_str() + at + key.size());
  EXPECT_GE(n, 1);
  EXPECT_LE(n, std::max(1L, sysconf(_SC_NPROCESSORS_ONLN) / 2));
  return n;
}

// The two tables have the same header and rows, every cell equal but the wall times (each still
// a number) and the threads column (`threads_a` and `threads_b`: the physics does not depend on
// them). Returns the number of cells compared.
std::size_t expect_same_table(const std::string& a, const std::string& b, int threads_a, int threads_b) {
  const auto ta = read_csv(a), tb = read_csv(b);
  EXPECT_EQ(ta.size(), 51u);
  EXPECT_EQ(tb.size(), ta.size());
  if (ta.empty() || tb.size() != ta.size()) return 0;
  EXPECT_EQ(tb[0], ta[0]);
  std::size_t compared = 0;
  for (std::size_t i = 1; i < ta.size(); ++i) {
    EXPECT_EQ(tb[i].size(), ta[i].size()) << "row " << i;
    for (std::size_t c = 0; c < ta[0].size() && c < ta[i].size() && c < tb[i].size(); ++c) {
      if (ta[0][c].find("wall_time") != std::string::npos) {
        EXPECT_GE(std::stod(tb[i][c]), 0.0) << ta[0][c];
      } else if (ta[0][c] == "threads") {
        EXPECT_EQ(ta[i][c], std::to_string(threads_a)) << "row " << i;
        EXPECT_EQ(tb[i][c], std::to_string(threads_b)) << "row " << i;
      } else {
        EXPECT_EQ(tb[i][c], ta[i][c]) << "row " << i << " column " << ta[0][c];
        ++compared;
      }
    }
  }
  return compared;
}

// The threads of each point of the in-process -j 1 reference.
int j1_threads() { return rotorlab::point_threads(rotorlab::PoolOptions{1, 0}, rotorlab::cpu_allocation(1)); }

bool can_unshare_mounts() { return std::system("unshare -m true > /dev/null 2>&1") == 0; }
}  // namespace

// OMP_NUM_THREADS is each process's allocation; a job's threads are the allocation over the jobs
// it runs at once, or the explicit --threads.
TEST(PointPool, ThreadsOfAJobFromTheAllocation) {
  using rotorlab::PoolOptions;
  EXPECT_EQ(rotorlab::point_threads(PoolOptions{2, 0}, 5), 2);
  EXPECT_EQ(rotorlab::point_threads(PoolOptions{4, 0}, 2), 1);
  EXPECT_EQ(rotorlab::point_threads(PoolOptions{4, 3}, 2), 3);
  setenv("OMP_NUM_THREADS", "6", 1);
  EXPECT_EQ(rotorlab::cpu_allocation(4), 6);
  unsetenv("OMP_NUM_THREADS");
  EXPECT_GE(rotorlab::cpu_allocation(1), rotorlab::cpu_allocation(1000));
  EXPECT_EQ(rotorlab::cpu_allocation(1000), 1);
}

// MPI is loaded only when a launcher's variable is in the environment.
TEST(PointPool, MpiOnlyUnderALauncher) {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE", "PMI_RANK"}) unsetenv(v);
  EXPECT_EQ(rotorlab::mpi_launcher_variable(), "");
  EXPECT_TRUE(rotorlab::make_point_pool()->root());
  EXPECT_EQ(rotorlab::make_point_pool()->describe(rotorlab::PoolOptions{2, 3}), "2 at a time, 3 threads each");
  setenv("PMI_SIZE", "1", 1);
  EXPECT_EQ(rotorlab::mpi_launcher_variable(), "PMI_SIZE");
  unsetenv("PMI_SIZE");
}

// The 50 points over two ranks: the table of -j 1, cell for cell; both ranks ran points and only
// rank 0 reported the layout and the end.
TEST(SweepMpi, TwoRanksGiveTheTableOfOneJob) {
  const std::string d1 = fresh("j1"), d2 = fresh("np2");
  ASSERT_EQ(rotorlab::cli_main({"sweep", kSweep, "-o", d1, "-j", "1", "--quiet"}), 0);
  std::string err;
  ASSERT_EQ(mpirun(kExe + " sweep " + kSweep + " -o " + d2, &err, "np2"), 0) << err;
  EXPECT_GT(expect_same_table(d1 + "/sweep.csv", d2 + "/sweep.csv", j1_threads(), mpi_threads(err)), 50u * 20u);
  EXPECT_EQ(count(err, "[rotorlab] sweep: 50 points, 2 MPI ranks on 1 host, 1 at a time per rank, "), 1u) << err;
  EXPECT_EQ(count(err, "[rotorlab] sweep: 50 points, 0 failed; wrote " + d2 + "/sweep.csv"), 1u) << err;
  const std::size_t on0 = count(err, " (exit 0, rank 0 on "), on1 = count(err, " (exit 0, rank 1 on ");
  EXPECT_EQ(on0 + on1, 50u) << err;
  EXPECT_GT(on1, 0u) << err;
  EXPECT_GT(on0, 0u) << err;
  EXPECT_GT(fs::file_size(d2 + "/sweep.png"), 10000u);
}

// Rank 1 writes its points into a folder that rank 0 cannot see (a tmpfs over DIR in its own
// mount namespace): the rows come by message, so the table is still that of -j 1, while rank
// 0's DIR/points holds only the points rank 0 ran.
TEST(SweepMpi, RanksThatDoNotShareTheOutputDirectorySendTheirRows) {
  if (!can_unshare_mounts()) GTEST_SKIP() << "unshare -m is not permitted here";
  const std::string d1 = fresh("private_j1"), d2 = fresh("private_np2");
  ASSERT_EQ(rotorlab::cli_main({"sweep", kSweep, "-o", d1, "-j", "1", "--quiet"}), 0);
  fs::create_directories(d2);
  const std::string log = fresh("private.stderr");
  const std::string run = kExe + " sweep " + kSweep + " -o " + d2 + " --force";
  const std::string cmd = std::string("env -u OMP_NUM_THREADS ") + ROTORLAB_MPIEXEC + " --oversubscribe -np 1 " + run +
                          " : -np 1 unshare -m sh -c 'mount -t tmpfs none " + d2 + " && exec " + run + "' > /dev/null 2> " + log;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(log);
  const std::string err = slurp(log);
  EXPECT_GT(expect_same_table(d1 + "/sweep.csv", d2 + "/sweep.csv", j1_threads(), mpi_threads(err)), 50u * 20u);
  const std::size_t on0 = count(err, " (exit 0, rank 0 on "), on1 = count(err, " (exit 0, rank 1 on ");
  EXPECT_EQ(on0 + on1, 50u) << err;
  EXPECT_GT(on1, 0u) << err;
  std::size_t here = 0;
  for (const auto& e : fs::directory_iterator(d2 + "/points")) here += e.is_directory();
  EXPECT_EQ(here, on0);
}

// Point 17 has a collective that is not a number (its run exits 2) and point 33 is killed by
// SIGKILL (a wrapper around rotorlab): their rows hold exit codes 2 and 137 with status none and
// no numbers; the other 48 complete; mpirun exits 1 as -j does, and only rank 0 reports.
TEST(SweepMpi, FailingPointsAreRecordedAndTheOthersComplete) {
  const std::string d = fresh("fail");
  fs::create_directories(d + "_in");
  const std::string file = d + "_in/sweep.yaml", wrapper = d + "_in/rotorlab.sh";
  {
    std::ofstream f(file);
    f << "case: " << kSrc << "/configs/validation/caradonna_tung_hover.yaml\nsweep:\n  rotors.rotor.collective_deg: [";
    for (int i = 0; i < 50; ++i) {
      char b[32];
      std::snprintf(b, sizeof b, "%.12g", 12.0 * double(i) / 49.0);
      f << (i ? ", " : "") << (i == 17 ? std::string("seventeen") : std::string(b));
    }
    f << "]\nset: {time.revolutions: 4}\n";
  }
  std::ofstream(wrapper) << "#!/bin/sh\ncase \"$*\" in *points/0033*) kill -KILL $$;; esac\nexec " << kExe << " \"$@\"\n";
  fs::permissions(wrapper, fs::perms::owner_all);
  std::string err;
  EXPECT_EQ(mpirun("-x ROTORLAB_EXE=" + wrapper + " " + kExe + " sweep " + file + " -o " + d, &err, "fail"), 1) << err;
  EXPECT_EQ(count(err, "[rotorlab] sweep: 50 points, 2 failed; wrote " + d + "/sweep.csv"), 1u) << err;
  const auto t = read_csv(d + "/sweep.csv");
  ASSERT_EQ(t.size(), 51u);
  const std::size_t ct = column(t[0], "components.rotor.CT");
  for (std::size_t i = 1; i < t.size(); ++i) {
    const std::size_t p = i - 1;
    ASSERT_GT(t[i].size(), ct) << i;
    EXPECT_EQ(t[i][0], std::to_string(p));
    if (p == 17 || p == 33) {
      EXPECT_EQ(t[i][1], p == 17 ? "2" : "137");
      EXPECT_EQ(t[i][2], "none");
      EXPECT_EQ(t[i][3], p == 17 ? "seventeen" : "8.08163265306");
      EXPECT_EQ(t[i][ct], "");
    } else {
      EXPECT_EQ(t[i][1], "0") << p;
      EXPECT_EQ(t[i][2], "ok") << p;
      if (p > 0) {
        EXPECT_GT(std::stod(t[i][ct]), 0.0) << p;  // positive thrust at positive collective
      }
    }
  }
  EXPECT_EQ(t[1][ct], "0");
  EXPECT_GT(std::stod(t[50][ct]), 0.008);
  EXPECT_EQ(count(slurp(d + "/points/0017.log"),
                  "error: rotors.rotor.collective_deg: expected a number, got 'seventeen'\n"), 1u);
}

// Bad input under mpirun (an option, a sweep file): exit 2 with the message once (rank 0), nothing
// run.
TEST(SweepMpi, BadInputExitsTwoWithOneMessage) {
  const std::string d = fresh("badopt");
  std::string err;
  EXPECT_EQ(mpirun(kExe + " sweep " + kSweep + " -o " + d + " -j 0", &err, "badopt"), 2) << err;
  EXPECT_EQ(count(err, "rotorlab: error: -j needs a number of points run at once in [1, 256], not '0'\n"), 1u) << err;
  EXPECT_FALSE(fs::exists(d));
  // a mistake in the sweep file: its line, once
  fs::create_directories(d + "_in");
  std::ofstream(d + "_in/bad.yaml") << "case: " << kSrc << "/configs/validation/caradonna_tung_hover.yaml\n"
                                    << "sweep: {rotors.rotor.collective_deg: [1, 2]}\ncombine: zipped\n";
  EXPECT_EQ(mpirun(kExe + " sweep " + d + "_in/bad.yaml -o " + d, &err, "badfile"), 2) << err;
  EXPECT_EQ(count(err, "bad.yaml:3:10: error: combine: expected factorial or zip\n"), 1u) << err;
  EXPECT_EQ(count(err, "rotorlab: 1 error; nothing was run\n"), 1u) << err;
  EXPECT_FALSE(fs::exists(d));
}

// The two-variant study of StudyCommand.RunsTwoVariantsAndWritesTheReport over two ranks: one
// variant on each (the second with an unset before its set), the report with its tables and
// figures.
TEST(StudyMpi, TwoVariantsOnTwoRanksWriteTheReport) {
  const std::string dir = fresh("study");
  fs::create_directories(dir);
  const std::string c = kSrc + "/configs/abc/isolated_rotor.yaml";
  std::ofstream(dir + "/s.yaml") << "name: mini\nvariants:\n"
                                 << "  - {name: combined, case: " << c << "}\n"
                                 << "  - {name: independent, case: " << c
                                 << ", unset: [wake.coaxial], set: [\"wake.coaxial=independent\"]}\n"
                                 << "differences: [[combined, independent]]\n";
  std::string err;
  ASSERT_EQ(mpirun(kExe + " study " + dir + "/s.yaml -o " + dir + "/out --quick", &err, "study"), 0) << err;
  EXPECT_EQ(count(err, "[rotorlab] study mini: 2 variants, 2 MPI ranks on 1 host, 1 at a time per rank, "), 1u) << err;
  EXPECT_EQ(count(err, "[rotorlab] study: variant 'combined' done on rank 0 on "), 1u) << err;
  EXPECT_EQ(count(err, "[rotorlab] study: variant 'independent' done on rank 1 on "), 1u) << err;
  const std::string md = slurp(dir + "/out/report.md");
  EXPECT_NE(md.find("| Lower rotor |"), std::string::npos);
  EXPECT_NE(md.find("% change"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir + "/out/figures/maps_diff_combined_independent.png"));
  const std::string man = slurp(dir + "/out/study.json");
  EXPECT_EQ(count(man, "\"exit_code\": 0"), 2u) << man;
  EXPECT_GT(fs::file_size(dir + "/out/independent.log"), 0u);
  EXPECT_NE(slurp(dir + "/out/independent/summary.json")
                .find("\"command\": \"rotorlab run " + c + " -o " + dir +
                      "/out/independent --force --unset wake.coaxial --set wake.coaxial=independent --quick\""),
            std::string::npos);
}
