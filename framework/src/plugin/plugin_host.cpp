#include "plugin/plugin_host.hpp"

#include <boost/dll/import.hpp>
#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>

#include <elf.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace fs = std::filesystem;

namespace rotorlab {

namespace {

constexpr off_t kMaxLibraryBytes = off_t(1) << 30;  // 1 GiB

#if defined(__x86_64__)
constexpr int kMachine = EM_X86_64;
#elif defined(__aarch64__)
constexpr int kMachine = EM_AARCH64;
#else
constexpr int kMachine = -1;  // not checked
#endif

// The fields of two build fingerprints ("gcc ...; c++ ...; ...; align 64") that differ, with a
// word on the usual cause.
std::string fingerprint_difference(const std::string& plugin, const std::string& kernel) {
  auto fields = [](const std::string& s) {
    std::vector<std::string> f;
    std::size_t b = 0;
    for (std::size_t e; (e = s.find("; ", b)) != std::string::npos; b = e + 2) f.push_back(s.substr(b, e - b));
    f.push_back(s.substr(b));
    return f;
  };
  const auto p = fields(plugin), k = fields(kernel);
  std::string d;
  for (std::size_t i = 0; i < std::max(p.size(), k.size()); ++i) {
    const std::string a = i < p.size() ? p[i] : "", c = i < k.size() ? k[i] : "";
    if (a == c) continue;
    d += (d.empty() ? "" : ", ") + std::string("'") + a + "' against '" + c + "'";
    if (a.rfind("align", 0) == 0)
      d += " (Eigen's alignment follows the instruction set: compile the plugin with the kernel's -march; "
           "rotorlab builds with -march=native unless ROTORLAB_NATIVE=OFF)";
  }
  return d;
}

// The dynamic loader writes every relocation at its r_offset before any code of the library runs:
// each must lie in one of the library's own writable loadable segments (a corrupt entry had made
// dlopen write into another library's memory: SIGSEGV), and name a symbol of its .dynsym.
// `pread_all(buf, n, off)` reads n bytes at off of the file, false when they are not all inside it.
template <class Read, class Bad>
void check_relocations(const Read& pread_all, const std::vector<Elf64_Phdr>& loads, const Elf64_Phdr& dyn,
                       const Elf64_Ehdr& eh, const Bad& bad) {
  if (dyn.p_type != PT_DYNAMIC) return;
  auto file_offset = [&](std::uint64_t vaddr, std::uint64_t len, std::uint64_t& off) {
    for (const auto& l : loads)
      if (vaddr >= l.p_vaddr && len <= l.p_filesz && vaddr - l.p_vaddr <= l.p_filesz - len) {
        off = l.p_offset + (vaddr - l.p_vaddr);
        return true;
      }
    return false;
  };
  if (dyn.p_filesz > (std::uint64_t(1) << 20)) throw bad("corrupt dynamic section");
  std::vector<Elf64_Dyn> d(dyn.p_filesz / sizeof(Elf64_Dyn));
  if (!pread_all(d.data(), d.size() * sizeof(Elf64_Dyn), dyn.p_offset)) throw bad("corrupt dynamic section");
  std::uint64_t rela = 0, relasz = 0, jmprel = 0, pltrelsz = 0;
  for (const auto& e : d) {
    if (e.d_tag == DT_NULL) break;
    if (e.d_tag == DT_RELA) rela = e.d_un.d_ptr;
    if (e.d_tag == DT_RELASZ) relasz = e.d_un.d_val;
    if (e.d_tag == DT_JMPREL) jmprel = e.d_un.d_ptr;
    if (e.d_tag == DT_PLTRELSZ) pltrelsz = e.d_un.d_val;
  }
  std::uint64_t nsym = 0;  // .dynsym entries, from the section headers when there are any
  for (unsigned i = 0; i < eh.e_shnum; ++i) {
    Elf64_Shdr sh{};
    if (pread_all(&sh, sizeof sh, eh.e_shoff + std::uint64_t(i) * sizeof sh) && sh.sh_type == SHT_DYNSYM &&
        sh.sh_entsize == sizeof(Elf64_Sym))
      nsym = sh.sh_size / sizeof(Elf64_Sym);
  }
  for (const auto& [addr, bytes] : {std::pair{rela, relasz}, std::pair{jmprel, pltrelsz}}) {
    if (bytes == 0) continue;
    std::uint64_t off = 0;
    if (bytes > (std::uint64_t(256) << 20) || !file_offset(addr, bytes, off))
      throw bad("corrupt relocation table");
    std::vector<Elf64_Rela> r(bytes / sizeof(Elf64_Rela));
    if (!pread_all(r.data(), r.size() * sizeof(Elf64_Rela), off)) throw bad("corrupt relocation table");
    for (const auto& x : r) {
      bool inside = false;
      for (const auto& l : loads)
        inside = inside || ((l.p_flags & PF_W) && x.r_offset >= l.p_vaddr && x.r_offset - l.p_vaddr <= l.p_memsz &&
                            l.p_memsz - (x.r_offset - l.p_vaddr) >= 8);
      if (!inside)
        throw bad("corrupt relocation: it would write at address " + std::to_string(x.r_offset) +
                  ", outside the library's writable segments");
      if (nsym > 0 && ELF64_R_SYM(x.r_info) >= nsym) throw bad("corrupt relocation: no such symbol");
    }
  }
}

// Reads the plugin note from the ELF file before it is loaded: the file must be a regular file of
// at most 1 GiB, an ELF shared object for this machine whose segments lie inside the file (a
// truncated library would fault when mapped), with a .rotorlab_plugin section holding a note of
// this ABI and build fingerprint. Throws Error otherwise; no code of the library has run.
void inspect_library_file(const std::string& file) {
  struct stat st{};
  if (::stat(file.c_str(), &st) != 0)
    throw Error("cannot load plugin library '" + file + "': " + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) throw Error("cannot load plugin library '" + file + "': not a regular file");
  if (st.st_size > kMaxLibraryBytes)
    throw Error("cannot load plugin library '" + file + "': larger than 1 GiB");
  const int fd = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw Error("cannot load plugin library '" + file + "': " + std::strerror(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode))
    throw Error("cannot load plugin library '" + file + "': not a regular file");
  const off_t size = st.st_size;
  auto bad = [&](const std::string& why) { return Error("cannot load plugin library '" + file + "': " + why); };
  auto inside = [&](std::uint64_t off, std::uint64_t n) {
    return off <= static_cast<std::uint64_t>(size) && n <= static_cast<std::uint64_t>(size) - off;
  };
  auto pread_all = [&](void* buf, std::size_t n, std::uint64_t off) {
    return inside(off, n) && ::pread(fd, buf, n, static_cast<off_t>(off)) == static_cast<ssize_t>(n);
  };
  auto read_at = [&](void* buf, std::size_t n, std::uint64_t off, const char* what) {
    if (!inside(off, n))
      throw bad(std::string("truncated or corrupt ELF file (") + what + " beyond its " + std::to_string(size) +
                " bytes)");
    if (!pread_all(buf, n, off)) throw bad(std::string("cannot read its ") + what + ": " + std::strerror(errno));
  };
  Elf64_Ehdr eh{};
  if (size < static_cast<off_t>(sizeof eh)) throw bad("not an ELF shared library (" + std::to_string(size) + " bytes)");
  read_at(&eh, sizeof eh, 0, "ELF header");
  if (std::memcmp(eh.e_ident, ELFMAG, SELFMAG) != 0) throw bad("not an ELF shared library");
  if (eh.e_ident[EI_CLASS] != ELFCLASS64 || eh.e_ident[EI_DATA] != ELFDATA2LSB)
    throw bad("not a 64-bit little-endian ELF file");
  if (eh.e_type != ET_DYN) throw bad("not a shared library (ELF type " + std::to_string(eh.e_type) + ")");
  if (kMachine >= 0 && eh.e_machine != kMachine)
    throw bad("built for another machine (ELF machine " + std::to_string(eh.e_machine) + ")");
  if (eh.e_phentsize != sizeof(Elf64_Phdr) || eh.e_shentsize != sizeof(Elf64_Shdr))
    throw bad("corrupt ELF header");
  std::vector<Elf64_Phdr> loads;
  Elf64_Phdr dynamic{};
  for (unsigned i = 0; i < eh.e_phnum; ++i) {
    Elf64_Phdr ph{};
    read_at(&ph, sizeof ph, eh.e_phoff + std::uint64_t(i) * sizeof ph, "program header");
    if (ph.p_type == PT_LOAD && (ph.p_offset > static_cast<std::uint64_t>(size) ||
                                 ph.p_filesz > static_cast<std::uint64_t>(size) - ph.p_offset))
      throw bad("truncated: a loadable segment ends at byte " + std::to_string(ph.p_offset + ph.p_filesz) +
                " of a " + std::to_string(size) + "-byte file");
    if (ph.p_type == PT_LOAD) loads.push_back(ph);
    if (ph.p_type == PT_DYNAMIC) dynamic = ph;
  }
  check_relocations(pread_all, loads, dynamic, eh, bad);
  const char* kNoNote = "'%s' is not a rotorlab plugin (no " ROTORLAB_PLUGIN_NOTE_SECTION
                        " section: a library built before plugin ABI 7 has none; rebuild it)";
  auto no_note = [&] {
    char m[1024];
    std::snprintf(m, sizeof m, kNoNote, file.c_str());
    return Error(m);
  };
  if (eh.e_shnum == 0 || eh.e_shstrndx >= eh.e_shnum) throw no_note();
  Elf64_Shdr names{};
  read_at(&names, sizeof names, eh.e_shoff + std::uint64_t(eh.e_shstrndx) * sizeof names, "section header");
  if (names.sh_size > (1u << 20)) throw bad("corrupt section-name table");
  std::string strtab(names.sh_size, '\0');
  read_at(strtab.data(), strtab.size(), names.sh_offset, "section-name table");
  for (unsigned i = 0; i < eh.e_shnum; ++i) {
    Elf64_Shdr sh{};
    read_at(&sh, sizeof sh, eh.e_shoff + std::uint64_t(i) * sizeof sh, "section header");
    if (sh.sh_name >= strtab.size() || std::strcmp(strtab.c_str() + sh.sh_name, ROTORLAB_PLUGIN_NOTE_SECTION) != 0)
      continue;
    // At least the note (AddressSanitizer pads instrumented globals with a redzone after them).
    if (sh.sh_size < sizeof(PluginNote) || sh.sh_size > sizeof(PluginNote) + 4096 || sh.sh_type != SHT_PROGBITS)
      throw bad("its " ROTORLAB_PLUGIN_NOTE_SECTION " section is not a rotorlab plugin note");
    PluginNote note{};
    read_at(&note, sizeof note, sh.sh_offset, "plugin note");
    note.magic[sizeof note.magic - 1] = '\0';
    note.fingerprint[sizeof note.fingerprint - 1] = '\0';
    if (std::strcmp(note.magic, kPluginNoteMagic) != 0)
      throw bad("its " ROTORLAB_PLUGIN_NOTE_SECTION " section is not a rotorlab plugin note");
    if (note.abi != kPluginAbiVersion)
      throw Error("plugin '" + file + "' was built for plugin ABI " + std::to_string(note.abi) +
                  " but this rotorlab has plugin ABI " + std::to_string(kPluginAbiVersion) +
                  "; rebuild the plugin against this rotorlab");
    const std::string fp = note.fingerprint;
    if (fp != ROTORLAB_BUILD_FINGERPRINT)
      throw Error("plugin '" + file + "' has build fingerprint [" + fp + "] but this rotorlab has [" +
                  ROTORLAB_BUILD_FINGERPRINT + "]; they differ in " +
                  fingerprint_difference(fp, ROTORLAB_BUILD_FINGERPRINT) + "; rebuild the plugin against this rotorlab");
    return;
  }
  throw no_note();
}

}  // namespace

const std::vector<std::string>& plugin_kinds() {
  static const std::vector<std::string> k{"wake", "blade", "body", "trim"};
  return k;
}

PluginHost::PluginHost() = default;

PluginHost::~PluginHost() {
  entries_.clear();  // factories and schemas point into the libraries: drop them first
}

void PluginHost::add_entry(TypeEntry e) {
  if (const TypeEntry* old = find(e.kind, e.type))
    throw Error("plugin type '" + e.type + "' (" + e.kind + ") is registered twice: by " +
                (old->library.empty() ? old->plugin : old->library) + " and by " +
                (cur_library_.empty() ? cur_plugin_ : cur_library_));
  e.library = cur_library_;
  e.plugin = cur_plugin_;
  e.version = cur_version_;
  entries_.push_back(std::move(e));
}

const TypeEntry* PluginHost::find(const std::string& kind, const std::string& type) const {
  for (const auto& e : entries_)
    if (e.kind == kind && e.type == type) return &e;
  return nullptr;
}

std::vector<std::string> PluginHost::types(const std::string& kind) const {
  std::vector<std::string> t;
  for (const auto& e : entries_)
    if (e.kind == kind) t.push_back(e.type);
  std::sort(t.begin(), t.end());
  return t;
}

void PluginHost::register_builtin(void (*fn)(Registrar&), const std::string& plugin,
                                  const std::string& version) {
  cur_library_.clear();
  cur_plugin_ = plugin;
  cur_version_ = version;
  fn(*this);
}

void PluginHost::load_library(const std::string& file) {
  std::error_code ec;
  const std::string canon = fs::weakly_canonical(file, ec).string();
  if (std::find(loaded_files_.begin(), loaded_files_.end(), canon) != loaded_files_.end()) return;
  inspect_library_file(file);  // before any code of the library runs
  auto lib = std::make_shared<boost::dll::shared_library>();
  try {
    lib->load(file, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  } catch (const std::exception& e) {  // Boost.DLL's message carries dlerror()'s
    std::string why = e.what();
    const auto at = why.find("dlerror system message: ");
    if (at != std::string::npos) why = why.substr(at + 24);
    if (!why.empty() && why.back() == ')') why.pop_back();
    throw Error("cannot load plugin library '" + file + "': " + why);
  }
  if (!lib->has("rotorlab_abi_version"))
    throw Error("'" + file + "' is not a rotorlab plugin (no rotorlab_abi_version symbol)");
  const int abi = lib->get_alias<int()>("rotorlab_abi_version")();
  const std::string fp = lib->get_alias<const char*()>("rotorlab_build_fingerprint")();
  if (abi != kPluginAbiVersion)
    throw Error("plugin '" + file + "' was built for plugin ABI " + std::to_string(abi) +
                " but this rotorlab has plugin ABI " + std::to_string(kPluginAbiVersion) +
                "; rebuild the plugin against this rotorlab");
  if (fp != ROTORLAB_BUILD_FINGERPRINT)
    throw Error("plugin '" + file + "' has build fingerprint [" + fp + "] but this rotorlab has [" +
                ROTORLAB_BUILD_FINGERPRINT + "]; they differ in " + fingerprint_difference(fp, ROTORLAB_BUILD_FINGERPRINT) +
                "; rebuild the plugin against this rotorlab");
  if (!lib->has("rotorlab_register_v1"))
    throw Error("plugin '" + file + "' has no rotorlab_register_v1 entry point");
  std::string info = lib->has("rotorlab_plugin_info")
                         ? lib->get_alias<const char*()>("rotorlab_plugin_info")()
                         : fs::path(file).stem().string() + "\n?";
  const auto nl = info.find('\n');
  cur_library_ = file;
  cur_plugin_ = info.substr(0, nl);
  cur_version_ = nl == std::string::npos ? "?" : info.substr(nl + 1);
  libs_.push_back(lib);  // keep the library before any of its code runs
  lib->get_alias<void(Registrar&)>("rotorlab_register_v1")(*this);
  cur_library_.clear();
  loaded_files_.push_back(canon);
}

void PluginHost::load_default_paths() {
  dirs_.clear();
  const fs::path exe = boost::dll::program_location().string();
  dirs_.push_back((exe.parent_path().parent_path() / "lib" / "rotorlab" / "plugins").string());
  if (const char* env = std::getenv("ROTORLAB_PLUGIN_PATH")) {
    std::string s(env), cur;
    for (char c : s + ":") {
      if (c == ':') {
        if (!cur.empty() && fs::path(cur).is_absolute()) {
          dirs_.push_back(cur);
        } else if (!cur.empty()) {
          warnings_.push_back("ROTORLAB_PLUGIN_PATH entry '" + cur +
                              "' ignored: entries must be absolute (the current directory is never searched)");
        }
        cur.clear();
      } else {
        cur += c;
      }
    }
  }
  for (const auto& d : dirs_) {
    std::error_code ec;
    if (!fs::is_directory(d, ec)) continue;
    std::vector<std::string> files;
    for (const auto& f : fs::directory_iterator(d, ec))
      if (f.path().extension() == ".so") files.push_back(f.path().string());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      try {
        load_library(f);
      } catch (const std::exception& e) {
        warnings_.push_back(e.what());
      }
    }
  }
}

}  // namespace rotorlab
