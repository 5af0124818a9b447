// rotorlab/state.hpp — the binary archive of a run's state, for checkpoint and restart
// (docs/design.md §Checkpoint and restart).
//
// A StateWriter appends named, typed entries, grouped into named sections; a StateReader reads
// them back in the same order and checks every name and type, so a plugin that reads what another
// wrote (or a changed plugin) fails with the place and both names instead of reading garbage.
// Doubles are stored as their raw 64 bits: a restored run continues bitwise identically. Integers
// are stored as 64-bit, Eigen matrices with their shape (column-major), strings with their length.
// Only state is archived; caches (fast-summation trees, lazily built tables) are rebuilt from it.
//
// Format: "rotorlab-state" magic, a format version (kStateFormatVersion), then entries
// (tag byte, name, payload) in host byte order; a checkpoint is read only by the build that wrote it.
#pragma once
#include <rotorlab/error.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace rotorlab {

inline constexpr std::uint32_t kStateFormatVersion = 1;

namespace state_detail {
inline constexpr char kMagic[] = "rotorlab-state";
enum Tag : std::uint8_t { kBegin = 1, kEnd, kInt, kReal, kBool, kString, kRealMatrix, kIntMatrix };
inline const char* tag_name(std::uint8_t t) {
  switch (t) {
    case kBegin: return "section";
    case kEnd: return "end of section";
    case kInt: return "integer";
    case kReal: return "real";
    case kBool: return "bool";
    case kString: return "string";
    case kRealMatrix: return "real matrix";
    case kIntMatrix: return "integer matrix";
    default: return "unknown entry";
  }
}
}  // namespace state_detail

class StateWriter {
 public:
  StateWriter() {
    raw(state_detail::kMagic, sizeof state_detail::kMagic);
    pod(kStateFormatVersion);
  }
  /// Opens a section; entries until the matching end() belong to it.
  void begin(const std::string& section) {
    head(state_detail::kBegin, section);
    ++depth_;
  }
  void end() {
    if (depth_ == 0) throw Error("StateWriter::end() without begin()");
    --depth_;
    head(state_detail::kEnd, "");
  }
  void put(const std::string& name, double v) {
    head(state_detail::kReal, name);
    pod(bits(v));
  }
  void put(const std::string& name, bool v) {
    head(state_detail::kBool, name);
    pod(static_cast<std::uint8_t>(v ? 1 : 0));
  }
  template <class I, std::enable_if_t<std::is_integral_v<I> && !std::is_same_v<I, bool>, int> = 0>
  void put(const std::string& name, I v) {
    head(state_detail::kInt, name);
    pod(static_cast<std::int64_t>(v));
  }
  template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
  void put(const std::string& name, E v) {
    put(name, static_cast<std::int64_t>(v));
  }
  void put(const std::string& name, const std::string& v) {
    head(state_detail::kString, name);
    pod(static_cast<std::uint64_t>(v.size()));
    raw(v.data(), v.size());
  }
  void put(const std::string& name, const char* v) { put(name, std::string(v)); }
  /// An Eigen matrix or vector of doubles or integers, with its shape.
  template <class D>
  void put(const std::string& name, const Eigen::DenseBase<D>& m) {
    using S = typename D::Scalar;
    static_assert(std::is_same_v<S, double> || std::is_integral_v<S>, "state matrices hold doubles or integers");
    head(std::is_same_v<S, double> ? state_detail::kRealMatrix : state_detail::kIntMatrix, name);
    pod(static_cast<std::int64_t>(m.rows()));
    pod(static_cast<std::int64_t>(m.cols()));
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      for (Eigen::Index i = 0; i < m.rows(); ++i) {
        if constexpr (std::is_same_v<S, double>) pod(bits(m(i, j)));
        else pod(static_cast<std::int64_t>(m(i, j)));
      }
  }
  /// A sequence (std::vector, std::deque) of any type put() takes: its size, then each element.
  template <class C>
  void put_sequence(const std::string& name, const C& c) {
    put(name + ".size", static_cast<std::int64_t>(c.size()));
    for (const auto& x : c) put(name, x);
  }
  /// The archive's bytes (every section closed).
  const std::string& bytes() const {
    if (depth_ != 0) throw Error("StateWriter: " + std::to_string(depth_) + " section(s) not closed");
    return buf_;
  }

 private:
  static std::uint64_t bits(double v) {
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
  }
  template <class T>
  void pod(T v) {
    raw(&v, sizeof v);
  }
  void raw(const void* p, std::size_t n) { buf_.append(static_cast<const char*>(p), n); }
  void head(std::uint8_t tag, const std::string& name) {
    pod(tag);
    pod(static_cast<std::uint32_t>(name.size()));
    raw(name.data(), name.size());
  }
  std::string buf_;
  int depth_ = 0;
};

class StateReader {
 public:
  /// `source` names the archive in error messages (e.g. the checkpoint file).
  StateReader(std::string bytes, std::string source) : buf_(std::move(bytes)), source_(std::move(source)) {
    char magic[sizeof state_detail::kMagic];
    raw(magic, sizeof magic, "the format header");
    if (std::memcmp(magic, state_detail::kMagic, sizeof magic) != 0)
      throw Error(source_ + ": not a rotorlab state archive");
    std::uint32_t v = 0;
    raw(&v, sizeof v, "the format version");
    if (v != kStateFormatVersion)
      throw Error(source_ + ": state format version " + std::to_string(v) + ", this build reads version " +
                  std::to_string(kStateFormatVersion));
  }
  void begin(const std::string& section) {
    expect(state_detail::kBegin, section);
    path_.push_back(section);
  }
  void end() {
    expect(state_detail::kEnd, "");
    path_.pop_back();
  }
  void get(const std::string& name, double& v) {
    expect(state_detail::kReal, name);
    v = real();
  }
  void get(const std::string& name, bool& v) {
    expect(state_detail::kBool, name);
    std::uint8_t b = 0;
    raw(&b, 1, name);
    v = b != 0;
  }
  template <class I, std::enable_if_t<std::is_integral_v<I> && !std::is_same_v<I, bool>, int> = 0>
  void get(const std::string& name, I& v) {
    expect(state_detail::kInt, name);
    v = narrow<I>(integer(name), name);
  }
  template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
  void get(const std::string& name, E& v) {
    std::int64_t i = 0;
    get(name, i);
    v = static_cast<E>(i);
  }
  void get(const std::string& name, std::string& v) {
    expect(state_detail::kString, name);
    std::uint64_t n = 0;
    raw(&n, sizeof n, name);
    if (n > buf_.size() - pos_) truncated(name);
    v.assign(buf_, pos_, n);
    pos_ += n;
  }
  /// Into an Eigen matrix or vector (resized; a fixed size must match the stored shape).
  template <class D>
  void get(const std::string& name, Eigen::PlainObjectBase<D>& m) {
    using S = typename D::Scalar;
    static_assert(std::is_same_v<S, double> || std::is_integral_v<S>, "state matrices hold doubles or integers");
    expect(std::is_same_v<S, double> ? state_detail::kRealMatrix : state_detail::kIntMatrix, name);
    std::int64_t r = 0, c = 0;
    raw(&r, sizeof r, name);
    raw(&c, sizeof c, name);
    const bool fits = r >= 0 && c >= 0 && (D::RowsAtCompileTime == Eigen::Dynamic || D::RowsAtCompileTime == r) &&
                      (D::ColsAtCompileTime == Eigen::Dynamic || D::ColsAtCompileTime == c);
    if (!fits)
      fail("matrix '" + name + "' is " + std::to_string(r) + "x" + std::to_string(c) + ", expected " +
           dim(D::RowsAtCompileTime) + "x" + dim(D::ColsAtCompileTime));
    if (static_cast<std::uint64_t>(r) * static_cast<std::uint64_t>(c) > (buf_.size() - pos_) / 8) truncated(name);
    m.resize(r, c);
    for (Eigen::Index j = 0; j < c; ++j)
      for (Eigen::Index i = 0; i < r; ++i) {
        if constexpr (std::is_same_v<S, double>) m(i, j) = real();
        else m(i, j) = narrow<S>(integer(name), name);
      }
  }
  template <class C>
  void get_sequence(const std::string& name, C& c) {
    std::int64_t n = 0;
    get(name + ".size", n);
    if (n < 0) fail("'" + name + ".size' is negative");
    c.clear();
    for (std::int64_t k = 0; k < n; ++k) {
      typename C::value_type x{};
      get(name, x);
      c.push_back(std::move(x));
    }
  }
  template <class T>
  T read(const std::string& name) {
    T v{};
    get(name, v);
    return v;
  }
  bool at_end() const { return pos_ == buf_.size(); }
  /// Throws Error with the archive and section path: "<source>: in a/b: <what>".
  [[noreturn]] void fail(const std::string& what) const {
    std::string where;
    for (const auto& p : path_) where += (where.empty() ? "" : "/") + p;
    throw Error(source_ + ": " + (where.empty() ? "" : "in " + where + ": ") + what);
  }

 private:
  static std::string dim(int n) { return n == Eigen::Dynamic ? "N" : std::to_string(n); }
  static std::string entry(std::uint8_t tag, const std::string& name) {
    if (tag == state_detail::kEnd) return "end of section";
    return std::string(state_detail::tag_name(tag)) + " '" + name + "'";
  }
  [[noreturn]] void truncated(const std::string& name) const { fail("the archive ends inside '" + name + "'"); }
  void raw(void* p, std::size_t n, const std::string& name) {
    if (n > buf_.size() - pos_) truncated(name);
    std::memcpy(p, buf_.data() + pos_, n);
    pos_ += n;
  }
  double real() {
    std::uint64_t b = 0;
    raw(&b, sizeof b, "a real");
    double v;
    std::memcpy(&v, &b, sizeof v);
    return v;
  }
  std::int64_t integer(const std::string& name) {
    std::int64_t v = 0;
    raw(&v, sizeof v, name);
    return v;
  }
  template <class I>
  I narrow(std::int64_t v, const std::string& name) const {
    const I x = static_cast<I>(v);
    if (static_cast<std::int64_t>(x) != v) fail("integer '" + name + "' = " + std::to_string(v) + " is out of range");
    return x;
  }
  void expect(std::uint8_t tag, const std::string& name) {
    const std::string want = entry(tag, name);
    if (at_end()) fail("expected " + want + ", found the end of the archive");
    std::uint8_t t = 0;
    std::uint32_t n = 0;
    raw(&t, 1, name);
    raw(&n, sizeof n, name);
    if (n > buf_.size() - pos_) truncated(name);
    const std::string found(buf_, pos_, n);
    pos_ += n;
    if (t != tag || found != name) fail("expected " + want + ", found " + entry(t, found));
  }
  std::string buf_, source_;
  std::size_t pos_ = 0;
  std::vector<std::string> path_;
};

/// One description of a state serves both directions: io(w, "x", x) puts x, io(r, "x", x) gets it.
/// A plugin writes its entries once, in a template over the archive and its own constness:
///   template <class A, class S> static void state_io(A& a, S& s) { io(a, "lambda", s.lambda_); }
///   void save_state(StateWriter& w) const override { state_io(w, *this); }
///   void load_state(StateReader& r) override { state_io(r, *this); }
template <class T>
void io(StateWriter& w, const std::string& name, const T& v) {
  w.put(name, v);
}
template <class T>
void io(StateReader& r, const std::string& name, T& v) {
  r.get(name, v);
}
template <class C>
void io_sequence(StateWriter& w, const std::string& name, const C& c) {
  w.put_sequence(name, c);
}
template <class C>
void io_sequence(StateReader& r, const std::string& name, C& c) {
  r.get_sequence(name, c);
}

/// The size of a container whose elements follow: written, and on reading the container resized.
template <class C>
void io_size(StateWriter& w, const std::string& name, const C& c) {
  w.put(name, static_cast<std::uint64_t>(c.size()));
}
template <class C>
void io_size(StateReader& r, const std::string& name, C& c) {
  c.resize(static_cast<std::size_t>(r.read<std::uint64_t>(name)));
}

/// A count that the case fixes (rotors, panels, cells per level): written, and on reading checked
/// against `expected`, failing with both numbers.
inline void io_count(StateWriter& w, const std::string& name, std::size_t expected) { w.put(name, expected); }
inline void io_count(StateReader& r, const std::string& name, std::size_t expected) {
  const auto n = r.read<std::uint64_t>(name);
  if (n != expected)
    r.fail("'" + name + "' is " + std::to_string(n) + " in the checkpoint, " + std::to_string(expected) +
           " in this case");
}

}  // namespace rotorlab
