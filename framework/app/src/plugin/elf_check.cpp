#include "elf_check.h"

#include <dlfcn.h>
#include <elf.h>
#include <fcntl.h>
#include <link.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <vector>

namespace narrowgap::detail {

namespace {

using Ehdr = ElfW(Ehdr);
using Phdr = ElfW(Phdr);
using Shdr = ElfW(Shdr);

constexpr unsigned char kHostClass = sizeof(void*) == 8 ? ELFCLASS64 : ELFCLASS32;
constexpr unsigned char kHostData = __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__ ? ELFDATA2LSB : ELFDATA2MSB;

// The machine this process runs on, read from the ELF header of this very
// library as the loader mapped it (its first page), so no list of compiler
// macros can go stale.
std::uint16_t hostMachine() {
  static const std::uint16_t machine = [] {
    Dl_info info{};
    if (dladdr(reinterpret_cast<const void*>(&hostMachine), &info) == 0 || info.dli_fbase == nullptr) {
      return std::uint16_t{EM_NONE};
    }
    return static_cast<const Ehdr*>(info.dli_fbase)->e_machine;
  }();
  return machine;
}

std::string machineName(std::uint16_t machine) {
  switch (machine) {
    case EM_386:
      return "x86 (32-bit)";
    case EM_X86_64:
      return "x86-64";
    case EM_ARM:
      return "ARM (32-bit)";
    case EM_AARCH64:
      return "AArch64";
    case EM_PPC:
      return "PowerPC";
    case EM_PPC64:
      return "PowerPC 64";
    case EM_S390:
      return "IBM S/390";
    case EM_MIPS:
      return "MIPS";
    case EM_RISCV:
      return "RISC-V";
    case EM_LOONGARCH:
      return "LoongArch";
    default:
      return "ELF machine " + std::to_string(machine);
  }
}

std::string typeName(std::uint16_t type) {
  switch (type) {
    case ET_NONE:
      return "no file type";
    case ET_REL:
      return "an object file (.o)";
    case ET_EXEC:
      return "an executable";
    case ET_CORE:
      return "a core dump";
    default:
      return "ELF file type " + std::to_string(type);
  }
}

// A file descriptor closed on every return.
class File {
 public:
  explicit File(const std::filesystem::path& file)
      // O_NONBLOCK: a FIFO named like a plugin must not block the host.
      : fd_(::open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY)) {}
  ~File() {
    if (fd_ >= 0) ::close(fd_);
  }
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  int fd() const { return fd_; }

  // Reads exactly `size` bytes at `offset`; false on a short read or error.
  bool readAt(void* out, std::size_t size, std::uint64_t offset) const {
    auto* bytes = static_cast<char*>(out);
    while (size > 0) {
      const ssize_t n = ::pread(fd_, bytes, size, static_cast<off_t>(offset));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return false;
      bytes += n;
      size -= static_cast<std::size_t>(n);
      offset += static_cast<std::uint64_t>(n);
    }
    return true;
  }

 private:
  int fd_;
};

// [offset, offset + count * entry) within [0, file_size), without overflow.
bool tableFits(std::uint64_t offset, std::uint64_t count, std::uint64_t entry, std::uint64_t file_size) {
  if (offset > file_size) return false;
  if (entry != 0 && count > (file_size - offset) / entry) return false;
  return true;
}

bool rangeFits(std::uint64_t offset, std::uint64_t size, std::uint64_t file_size) {
  return offset <= file_size && size <= file_size - offset;
}

std::string bytes(std::uint64_t n) { return std::to_string(n) + (n == 1 ? " byte" : " bytes"); }

std::string truncated(const std::string& what, std::uint64_t end, std::uint64_t file_size) {
  return "truncated or corrupt ELF file: " + what + " ends at byte " + std::to_string(end) + " but the file has " +
         bytes(file_size);
}

// The end of a range, for a message; saturates instead of overflowing.
std::uint64_t endOf(std::uint64_t offset, std::uint64_t size) {
  return size > UINT64_MAX - offset ? UINT64_MAX : offset + size;
}
std::uint64_t tableBytes(std::uint64_t count, std::uint64_t entry) {
  return count > UINT64_MAX / entry ? UINT64_MAX : count * entry;
}

// More sections than any linker writes; refusing them bounds what is read.
constexpr std::uint64_t kMaxSections = std::uint64_t{1} << 20;

// The ELF identification: the magic number, then a class, byte order and
// version this host loads.
std::optional<std::string> identRefusal(const File& file, std::uint64_t size) {
  unsigned char ident[EI_NIDENT] = {};
  if (size < SELFMAG || !file.readAt(ident, SELFMAG, 0) || std::memcmp(ident, ELFMAG, SELFMAG) != 0) {
    return "not an ELF shared library (no ELF magic number at its start; " + bytes(size) + ")";
  }
  if (size < EI_NIDENT || !file.readAt(ident, EI_NIDENT, 0)) {
    return "truncated ELF file: " + bytes(size) + ", shorter than the ELF identification (16 bytes)";
  }
  if (ident[EI_CLASS] != kHostClass) {
    const char* theirs = ident[EI_CLASS] == ELFCLASS32   ? "32-bit"
                         : ident[EI_CLASS] == ELFCLASS64 ? "64-bit"
                                                         : "unknown-class";
    return std::string("a ") + theirs + " ELF file; this host loads " + (kHostClass == ELFCLASS64 ? "64" : "32") +
           "-bit libraries";
  }
  if (ident[EI_DATA] != kHostData) {
    const char* theirs = ident[EI_DATA] == ELFDATA2MSB   ? "big-endian"
                         : ident[EI_DATA] == ELFDATA2LSB ? "little-endian"
                                                         : "unknown byte order";
    return std::string("a ") + theirs + " ELF file; this host is " +
           (kHostData == ELFDATA2LSB ? "little-endian" : "big-endian");
  }
  if (ident[EI_VERSION] != EV_CURRENT) return "unknown ELF version " + std::to_string(ident[EI_VERSION]);
  return std::nullopt;
}

// The ELF header, read into `eh`: a shared library for this host's machine.
std::optional<std::string> headerRefusal(const File& file, std::uint64_t size, Ehdr& eh) {
  if (size < sizeof eh || !file.readAt(&eh, sizeof eh, 0)) {
    return "truncated ELF file: " + bytes(size) + ", shorter than an ELF header (" + bytes(sizeof eh) + ")";
  }
  if (eh.e_type != ET_DYN) return "not a shared library but " + typeName(eh.e_type);
  const std::uint16_t host = hostMachine();
  if (host != EM_NONE && eh.e_machine != host) {
    return "built for " + machineName(eh.e_machine) + "; this host is " + machineName(host);
  }
  if (eh.e_ehsize != sizeof(Ehdr)) return "corrupt ELF header: header size " + std::to_string(eh.e_ehsize);
  return std::nullopt;
}

// The section header table, read into `sections` (optional for the loader,
// but a library built by a linker has one, at the end of the file: the first
// thing a cut loses).
std::optional<std::string> readSections(const File& file, std::uint64_t size, const Ehdr& eh,
                                        std::vector<Shdr>& sections) {
  std::uint64_t section_count = eh.e_shnum;
  if (eh.e_shoff == 0) return std::nullopt;
  if (eh.e_shentsize != sizeof(Shdr))
    return "corrupt ELF header: section header size " + std::to_string(eh.e_shentsize);
  if (section_count == 0) {  // extended numbering: the count is in section 0
    Shdr first{};
    if (!tableFits(eh.e_shoff, 1, sizeof(Shdr), size) || !file.readAt(&first, sizeof first, eh.e_shoff)) {
      return truncated("the section header table", endOf(eh.e_shoff, sizeof(Shdr)), size);
    }
    section_count = first.sh_size;
  }
  if (!tableFits(eh.e_shoff, section_count, sizeof(Shdr), size)) {
    return truncated("the section header table (" + std::to_string(section_count) + " entries)",
                     endOf(eh.e_shoff, tableBytes(section_count, sizeof(Shdr))), size);
  }
  if (section_count > kMaxSections) return "corrupt ELF file: " + std::to_string(section_count) + " sections";
  sections.resize(section_count);
  if (!file.readAt(sections.data(), section_count * sizeof(Shdr), eh.e_shoff)) {
    return std::string("cannot read the section header table");
  }
  return std::nullopt;
}

// The program headers: what the loader maps, inside the file, with at least
// one loadable and one dynamic segment.
std::optional<std::string> segmentsRefusal(const File& file, std::uint64_t size, const Ehdr& eh,
                                           const std::vector<Shdr>& sections) {
  std::uint64_t segment_count = eh.e_phnum;
  if (segment_count == PN_XNUM) {
    if (sections.empty()) return std::string("corrupt ELF header: extended program header count without sections");
    segment_count = sections[0].sh_info;
  }
  if (segment_count == 0) return std::string("no program headers: nothing to load");
  if (eh.e_phentsize != sizeof(Phdr))
    return "corrupt ELF header: program header size " + std::to_string(eh.e_phentsize);
  if (!tableFits(eh.e_phoff, segment_count, sizeof(Phdr), size)) {
    return truncated("the program header table", endOf(eh.e_phoff, tableBytes(segment_count, sizeof(Phdr))), size);
  }
  std::vector<Phdr> segments(segment_count);
  if (!file.readAt(segments.data(), segment_count * sizeof(Phdr), eh.e_phoff)) {
    return std::string("cannot read the program header table");
  }
  bool loadable = false;
  bool dynamic = false;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const Phdr& p = segments[i];
    if (p.p_type != PT_LOAD && p.p_type != PT_DYNAMIC) continue;
    const std::string what = std::string(p.p_type == PT_LOAD ? "loadable segment " : "dynamic segment ") +
                             std::to_string(i) + " (file offset " + std::to_string(p.p_offset) + ", " +
                             bytes(p.p_filesz) + ")";
    if (!rangeFits(p.p_offset, p.p_filesz, size)) return truncated(what, endOf(p.p_offset, p.p_filesz), size);
    if (p.p_type == PT_LOAD) {
      if (p.p_filesz > p.p_memsz) return "corrupt ELF file: " + what + " is larger in the file than in memory";
      loadable = true;
    } else {
      dynamic = true;
    }
  }
  if (!loadable) return std::string("no loadable segment");
  if (!dynamic) return std::string("not a shared library: no dynamic segment");
  return std::nullopt;
}

// Every section with bytes in the file lies inside it.
std::optional<std::string> sectionsRefusal(const std::vector<Shdr>& sections, std::uint64_t size) {
  for (std::size_t i = 1; i < sections.size(); ++i) {
    const Shdr& s = sections[i];
    if (s.sh_type == SHT_NOBITS || s.sh_type == SHT_NULL) continue;
    if (!rangeFits(s.sh_offset, s.sh_size, size)) {
      return truncated("section " + std::to_string(i) + " (file offset " + std::to_string(s.sh_offset) + ", " +
                           bytes(s.sh_size) + ")",
                       endOf(s.sh_offset, s.sh_size), size);
    }
  }
  return std::nullopt;
}

}  // namespace

// The checks in the order a reader of the file meets them, the first
// refusal winning: the identification, the header, the sections' table, the
// segments, then the sections themselves.
std::optional<std::string> elfRefusalReason(const std::filesystem::path& path) {
  const File file(path);
  if (file.fd() < 0) return "cannot open: " + std::string(std::strerror(errno));
  struct stat st {};
  if (::fstat(file.fd(), &st) != 0) return "cannot read its size: " + std::string(std::strerror(errno));
  if (!S_ISREG(st.st_mode)) return std::string("not a regular file");
  const auto size = static_cast<std::uint64_t>(st.st_size);

  if (auto refusal = identRefusal(file, size)) return refusal;
  Ehdr eh{};
  if (auto refusal = headerRefusal(file, size, eh)) return refusal;
  std::vector<Shdr> sections;
  if (auto refusal = readSections(file, size, eh, sections)) return refusal;
  if (auto refusal = segmentsRefusal(file, size, eh, sections)) return refusal;
  return sectionsRefusal(sections, size);
}

}  // namespace narrowgap::detail
