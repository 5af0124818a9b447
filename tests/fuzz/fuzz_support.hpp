// fuzz_support.hpp — shared by the libFuzzer targets (docs/reliability.md): a private scratch
// directory and the one rule of every target, that a rotorlab::ConfigError or rotorlab::Error is
// a normal outcome of bad input while anything else (a crash, a hang, a leak, a sanitizer report
// or another exception escaping) is a finding.
#pragma once
#include <rotorlab/error.hpp>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <string>
#include <unistd.h>

namespace rotorlab::fuzz {

/// A directory of this process under $TMPDIR (or /tmp), created once.
inline const std::string& scratch_dir() {
  static const std::string dir = [] {
    const char* t = std::getenv("TMPDIR");
    std::string tmpl = std::string(t && *t ? t : "/tmp") + "/rotorlab_fuzz_XXXXXX";
    if (!mkdtemp(tmpl.data())) {
      std::perror("rotorlab fuzz: mkdtemp");
      std::abort();
    }
    return tmpl;
  }();
  return dir;
}

/// Replaces `path` by the bytes of the input.
inline void write_file(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f || (size && std::fwrite(data, 1, size, f) != size) || std::fclose(f) != 0) {
    std::perror(("rotorlab fuzz: cannot write " + path).c_str());
    std::abort();
  }
}

/// Runs `f`; a ConfigError or Error it throws is the normal outcome of bad input.
template <class F>
void bad_input_is_normal(F&& f) {
  try {
    f();
  } catch (const ConfigError&) {
  } catch (const Error&) {
  }
}

/// Writes the input to each scratch file `names` in turn and calls `read(path)` on it.
template <class Read>
void read_as(std::initializer_list<const char*> names, const std::uint8_t* data, std::size_t size,
             Read&& read) {
  for (const char* n : names) {
    const std::string path = scratch_dir() + "/" + n;
    write_file(path, data, size);
    bad_input_is_normal([&] { read(path); });
  }
}

}  // namespace rotorlab::fuzz
