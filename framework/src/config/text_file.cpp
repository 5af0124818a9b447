#include "config/text_file.hpp"

#include <rotorlab/error.hpp>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace rotorlab {

std::string read_text_file(const std::string& path, std::size_t max_bytes, const std::string& what) {
  auto fail = [&](const std::string& reason, const std::string& hint = "") {
    throw ConfigError(Diagnostic{SourceLocation{path, 0, 0}, "", "cannot read " + what + " '" + path + "': " + reason,
                                 hint});
  };
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);  // follows links: the target must be a regular file
  if (ec) fail(ec.message(), "check the path (relative paths are relative to the file that names them)");
  if (!fs::is_regular_file(st)) fail(fs::is_directory(st) ? "a directory" : "not a regular file");
  const std::string too_large = "larger than the limit of " + std::to_string(max_bytes) + " bytes";
  if (fs::file_size(path, ec) > max_bytes && !ec) fail(too_large);
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(std::strerror(errno));
  std::string text;
  char buf[65536];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes) fail(too_large);  // the file grew after the size check
  }
  if (in.bad()) fail(std::strerror(errno));
  return text;
}

std::string shipped_dir(const char* env_var, const char* build_tree, const std::string& installed) {
  if (const char* e = std::getenv(env_var)) return e;
  std::error_code ec;
  if (build_tree && fs::is_directory(build_tree, ec)) return build_tree;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return (exe.parent_path().parent_path() / "share" / "rotorlab" / installed).string();
}

}  // namespace rotorlab
