// Tests of the output files' write checks.
#include "output/output_writer.hpp"

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("rotorlab_output_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string contents(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

// FIPS 180-2, appendix B.1 and B.2: the one-block and two-block test messages (digests as
// printed there; coreutils sha256sum gives the same).
TEST(OutputFiles, Sha256OfTheStandardTestMessages) {
  EXPECT_EQ(rotorlab::sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(rotorlab::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

// Issue 19: a failed write (here EFBIG under a file-size limit) is an error naming the file and
// errno, and leaves no temporary file.
TEST(OutputFiles, AFailedWriteNamesTheFileAndErrnoAndRemovesTheTemporary) {
  const fs::path d = scratch("efbig");
  const std::string path = (d / "summary.json").string();
  rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string message = "no error";
  try {
    rotorlab::write_file_atomic(path, std::string(10000, 'x'));
  } catch (const rotorlab::Error& e) {
    message = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_EQ(message, "cannot write '" + path + "': File too large");
  EXPECT_TRUE(fs::is_empty(d));  // neither the file nor its temporary
}

// Issue 19: an output file that is a link is replaced, never written through.
TEST(OutputFiles, ALinkAtTheOutputIsReplacedNotWrittenThrough) {
  const fs::path d = scratch("link");
  std::ofstream(d / "target") << "keep";
  fs::create_symlink(d / "target", d / "summary.json");
  rotorlab::write_file_atomic((d / "summary.json").string(), "{}\n");
  EXPECT_FALSE(fs::is_symlink(d / "summary.json"));
  EXPECT_EQ(contents(d / "summary.json"), "{}\n");
  EXPECT_EQ(contents(d / "target"), "keep");
}
