// Files the host must refuse before dlopen: truncated copies of a real plugin,
// foreign ELF headers, text named like a plugin. Each is checked on its own
// and then discovered through the registry: without the check, dlopen of a
// truncated copy maps pages past the end of the file and the first touch kills
// this test process with SIGBUS.
#include <elf.h>
#include <link.h>
#include <sys/stat.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <cstring>
#include <vector>

#include "elf_check.h"
#include "plugin_test_support.h"

namespace narrowgap {
namespace {

namespace fs = std::filesystem;
using detail::elfRefusalReason;
using ::testing::HasSubstr;

std::vector<char> readAll(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeAll(const fs::path& file, const std::vector<char>& bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

template <typename T>
T at(const std::vector<char>& bytes, std::size_t offset) {
  T value;
  std::memcpy(&value, bytes.data() + offset, sizeof value);
  return value;
}

template <typename T>
void put(std::vector<char>& bytes, std::size_t offset, const T& value) {
  std::memcpy(bytes.data() + offset, &value, sizeof value);
}

class ElfCheckTest : public ::testing::Test {
 protected:
  void SetUp() override {
    original_ = readAll(test::fixtureFile("ik_dummy"));
    ASSERT_GT(original_.size(), sizeof(ElfW(Ehdr)));
    eh_ = at<ElfW(Ehdr)>(original_, 0);
  }

  // Writes `bytes` as the only plugin file of a fresh folder, checks it and
  // discovers it; returns the reason it was refused ("" if it loaded).
  std::string refuse(const std::vector<char>& bytes) {
    const fs::path file = dir_.path() / ("case" + std::to_string(cases_++)) / "libnarrowgap_ik_dummy.so";
    fs::create_directories(file.parent_path());
    writeAll(file, bytes);
    const auto reason = elfRefusalReason(file);
    PluginRegistry registry;
    registry.discover({file.parent_path()});
    if (!reason) {
      EXPECT_EQ(registry.plugins().size(), 1u);
      return "";
    }
    EXPECT_TRUE(registry.plugins().empty()) << *reason;
    EXPECT_EQ(registry.refused().size(), 1u);
    if (registry.refused().size() == 1u) {
      EXPECT_EQ(registry.refused()[0].reason, *reason);
    }
    return *reason;
  }

  std::vector<char> truncatedTo(std::size_t size) const {
    return std::vector<char>(original_.begin(), original_.begin() + static_cast<std::ptrdiff_t>(size));
  }

  test::TempDir dir_;
  int cases_ = 0;
  std::vector<char> original_;
  ElfW(Ehdr) eh_{};
};

TEST_F(ElfCheckTest, TheCompleteLibraryPasses) { EXPECT_EQ(refuse(original_), ""); }

TEST_F(ElfCheckTest, RefusesTruncatedCopiesAtEveryKindOfLength) {
  std::vector<std::size_t> lengths = {0, 1, 4, 15, 16, 63, sizeof(ElfW(Ehdr))};
  lengths.push_back(eh_.e_phoff + eh_.e_phnum * sizeof(ElfW(Phdr)) - 1);  // inside the program headers
  lengths.push_back(eh_.e_phoff + eh_.e_phnum * sizeof(ElfW(Phdr)));      // just after them
  std::size_t last_load_end = 0;
  for (int i = 0; i < eh_.e_phnum; ++i) {
    const auto ph = at<ElfW(Phdr)>(original_, eh_.e_phoff + i * sizeof(ElfW(Phdr)));
    if (ph.p_type == PT_LOAD) {
      last_load_end = std::max<std::size_t>(last_load_end, ph.p_offset + ph.p_filesz);
      lengths.push_back(ph.p_offset + ph.p_filesz / 2);  // in the middle of each loadable segment
    }
  }
  lengths.push_back(last_load_end - 1);
  lengths.push_back(original_.size() / 2);
  lengths.push_back(eh_.e_shoff);           // the section header table cut off
  lengths.push_back(original_.size() - 1);  // one byte short
  for (const std::size_t length : lengths) {
    ASSERT_LT(length, original_.size());
    const std::string reason = refuse(truncatedTo(length));
    EXPECT_FALSE(reason.empty()) << "a copy of " << length << " of " << original_.size() << " bytes was loaded";
    if (length >= SELFMAG) {
      EXPECT_THAT(reason, HasSubstr("truncated")) << length << " bytes";
    } else {
      EXPECT_THAT(reason, HasSubstr("not an ELF shared library")) << length << " bytes";
    }
  }
}

TEST_F(ElfCheckTest, NamesWhatWasCutOff) {
  EXPECT_THAT(refuse(truncatedTo(original_.size() - 1)),
              HasSubstr("the section header table (" + std::to_string(eh_.e_shnum) + " entries) ends at byte " +
                        std::to_string(original_.size()) + " but the file has " + std::to_string(original_.size() - 1) +
                        " bytes"));
  EXPECT_THAT(refuse(truncatedTo(sizeof(ElfW(Ehdr)) - 1)), HasSubstr("shorter than an ELF header"));
}

TEST_F(ElfCheckTest, RefusesALoadableSegmentReachingPastTheEnd) {
  std::vector<char> bytes = original_;
  eh_.e_shoff = 0;  // no section table, so that only the segment is wrong
  eh_.e_shnum = 0;
  put(bytes, 0, eh_);
  for (int i = 0; i < eh_.e_phnum; ++i) {
    const std::size_t offset = eh_.e_phoff + i * sizeof(ElfW(Phdr));
    auto ph = at<ElfW(Phdr)>(bytes, offset);
    if (ph.p_type != PT_LOAD) continue;
    ph.p_filesz = bytes.size();
    ph.p_memsz = bytes.size();
    put(bytes, offset, ph);
  }
  EXPECT_THAT(refuse(bytes), HasSubstr("loadable segment"));
}

TEST_F(ElfCheckTest, RefusesAnotherMachine) {
  std::vector<char> bytes = original_;
  auto eh = eh_;
  eh.e_machine = eh_.e_machine == EM_AARCH64 ? EM_X86_64 : EM_AARCH64;
  put(bytes, 0, eh);
  EXPECT_THAT(refuse(bytes), HasSubstr(eh.e_machine == EM_AARCH64 ? "built for AArch64; this host is"
                                                                  : "built for x86-64; this host is"));
}

TEST_F(ElfCheckTest, RefusesAnotherClassAndByteOrder) {
  std::vector<char> bytes = original_;
  bytes[EI_CLASS] = sizeof(void*) == 8 ? ELFCLASS32 : ELFCLASS64;
  EXPECT_THAT(refuse(bytes), HasSubstr(sizeof(void*) == 8 ? "a 32-bit ELF file" : "a 64-bit ELF file"));
  bytes = original_;
  bytes[EI_DATA] = bytes[EI_DATA] == ELFDATA2LSB ? ELFDATA2MSB : ELFDATA2LSB;
  EXPECT_THAT(refuse(bytes), HasSubstr("ELF file; this host is"));
}

TEST_F(ElfCheckTest, RefusesAnExecutableAndAnObjectFile) {
  std::vector<char> bytes = original_;
  auto eh = eh_;
  eh.e_type = ET_EXEC;
  put(bytes, 0, eh);
  EXPECT_THAT(refuse(bytes), HasSubstr("not a shared library but an executable"));
  eh.e_type = ET_REL;
  put(bytes, 0, eh);
  EXPECT_THAT(refuse(bytes), HasSubstr("an object file"));
}

TEST_F(ElfCheckTest, RefusesASectionCountThatDoesNotFit) {
  std::vector<char> bytes = original_;
  auto eh = eh_;
  eh.e_shnum = 0xfff0;
  put(bytes, 0, eh);
  EXPECT_THAT(refuse(bytes), HasSubstr("the section header table (65520 entries)"));
}

TEST_F(ElfCheckTest, RefusesTextNamedLikeAPlugin) {
  const std::string text = "#!/bin/sh\necho this is not a library, though it is long enough for an ELF header\n";
  EXPECT_THAT(refuse(std::vector<char>(text.begin(), text.end())), HasSubstr("not an ELF shared library"));
}

TEST_F(ElfCheckTest, AFifoNamedLikeAPluginDoesNotBlock) {
  const fs::path fifo = dir_.path() / "libnarrowgap_ik_fifo.so";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(elfRefusalReason(fifo).value_or(""), "not a regular file");
  PluginRegistry registry;
  registry.load(fifo);
  ASSERT_EQ(registry.refused().size(), 1u);
  EXPECT_EQ(registry.refused()[0].reason, "not a regular file");
}

}  // namespace
}  // namespace narrowgap
