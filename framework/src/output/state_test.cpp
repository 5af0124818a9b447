// Tests of the state archive (rotorlab/state.hpp): bitwise round trips of every entry type and
// the exact errors on a mismatch, a truncated archive and a foreign file.
#include <rotorlab/state.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <deque>
#include <functional>
#include <limits>

using namespace rotorlab;

namespace {
std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}
std::string message(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(State, RoundTripsEveryTypeBitwise) {
  const double nan_payload = [] {
    const std::uint64_t b = 0x7ff8000000000123ull;
    double v;
    std::memcpy(&v, &b, sizeof v);
    return v;
  }();
  Eigen::MatrixXd m(2, 3);
  m << 0.1, -0.0, 1e-310, std::numeric_limits<double>::infinity(), nan_payload, 1.0 / 3.0;
  const Eigen::Vector3d v(0.1, 0.2, 0.3);
  const Eigen::VectorXi iv = (Eigen::VectorXi(3) << -1, 0, 7).finished();
  std::deque<Eigen::VectorXd> dq{Eigen::VectorXd::Constant(2, 0.7), Eigen::VectorXd(0)};
  StateWriter w;
  w.begin("outer");
  w.put("x", 0.1 + 0.2);
  w.put("n", -123456789012345L);
  w.put("flag", true);
  w.put("s", std::string("a\0b", 3));
  w.begin("inner");
  w.put("m", m);
  w.put("v", v);
  w.put("iv", iv);
  w.end();
  w.put_sequence("dq", dq);
  w.end();
  StateReader r(w.bytes(), "test");
  r.begin("outer");
  EXPECT_EQ(bits(r.read<double>("x")), bits(0.1 + 0.2));
  EXPECT_EQ(r.read<long>("n"), -123456789012345L);
  EXPECT_TRUE(r.read<bool>("flag"));
  EXPECT_EQ(r.read<std::string>("s"), std::string("a\0b", 3));
  r.begin("inner");
  const auto m2 = r.read<Eigen::MatrixXd>("m");
  ASSERT_EQ(m2.rows(), 2);
  ASSERT_EQ(m2.cols(), 3);
  for (Eigen::Index k = 0; k < m.size(); ++k) EXPECT_EQ(bits(m2(k)), bits(m(k))) << k;
  EXPECT_EQ(r.read<Eigen::Vector3d>("v"), v);
  EXPECT_EQ(r.read<Eigen::VectorXi>("iv"), iv);
  r.end();
  std::deque<Eigen::VectorXd> dq2;
  r.get_sequence("dq", dq2);
  ASSERT_EQ(dq2.size(), 2u);
  EXPECT_EQ(dq2[0], dq[0]);
  EXPECT_EQ(dq2[1].size(), 0);
  r.end();
  EXPECT_TRUE(r.at_end());
}

TEST(State, NamesTheMismatchWithItsSection) {
  StateWriter w;
  w.begin("wake (vtm)");
  w.put("lambda", 0.05);
  w.end();
  StateReader r(w.bytes(), "DIR/checkpoint/state.bin");
  r.begin("wake (vtm)");
  EXPECT_EQ(message([&] { r.read<Eigen::MatrixXd>("cells"); }),
            "DIR/checkpoint/state.bin: in wake (vtm): expected real matrix 'cells', found real 'lambda'");
}

TEST(State, ChecksShapesCountsAndRange) {
  StateWriter w;
  w.put("m", Eigen::MatrixXd::Zero(2, 4));
  w.put("count", 3);
  w.put("big", 1L << 40);
  {
    StateReader r(w.bytes(), "a");
    EXPECT_EQ(message([&] { r.read<Eigen::Vector3d>("m"); }), "a: matrix 'm' is 2x4, expected 3x1");
  }
  StateReader r(w.bytes(), "a");
  r.read<Eigen::MatrixXd>("m");
  EXPECT_EQ(message([&] { io_count(r, "count", 4); }), "a: 'count' is 3 in the checkpoint, 4 in this case");
  EXPECT_EQ(message([&] { r.read<int>("big"); }), "a: integer 'big' = 1099511627776 is out of range");
}

TEST(State, RefusesATruncatedOrForeignArchive) {
  StateWriter w;
  w.put("v", Eigen::VectorXd::Zero(100));
  const std::string half = w.bytes().substr(0, w.bytes().size() / 2);
  StateReader r(half, "half");
  EXPECT_EQ(message([&] { r.read<Eigen::VectorXd>("v"); }), "half: the archive ends inside 'v'");
  EXPECT_EQ(message([] { StateReader("rotorlab-stats\0\1\0\0\0", "x"); }), "x: the archive ends inside 'the format header'");
  EXPECT_EQ(message([] { StateReader(std::string(20, 'x'), "y"); }), "y: not a rotorlab state archive");
  EXPECT_EQ(message([] { StateWriter w; w.begin("open"); (void)w.bytes(); }), "StateWriter: 1 section(s) not closed");
}
