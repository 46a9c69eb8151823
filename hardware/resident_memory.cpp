#include "hardware/resident_memory.hpp"

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace msh::hardware {
namespace {

// One /proc/self/smaps entry, as far as trimming needs it.
struct Mapping {
  std::uintptr_t start = 0;
  std::uintptr_t end = 0;
  std::string perms;
  unsigned long inode = 0;
  std::string path;
  long private_dirty_kb = 0;
  long anonymous_kb = 0;
  long shared_dirty_kb = 0;
};

std::vector<Mapping> read_smaps() {
  std::vector<Mapping> maps;
  std::ifstream in("/proc/self/smaps");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    // A mapping header: "start-end perms offset dev inode [path]"; field lines start with an
    // upper-case key ("Rss:", "VmFlags:").
    const char c = line.front();
    const bool header = (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
    if (header) {
      std::istringstream hs(line);
      std::string range;
      std::string offset;
      std::string dev;
      Mapping m;
      hs >> range >> m.perms >> offset >> dev >> m.inode;
      std::getline(hs >> std::ws, m.path);
      const auto dash = range.find('-');
      if (dash == std::string::npos) continue;
      m.start = std::stoull(range.substr(0, dash), nullptr, 16);
      m.end = std::stoull(range.substr(dash + 1), nullptr, 16);
      maps.push_back(std::move(m));
      continue;
    }
    if (maps.empty()) continue;
    std::istringstream fs(line);
    std::string key;
    long kb = 0;
    fs >> key >> kb;
    if (key == "Private_Dirty:") maps.back().private_dirty_kb = kb;
    if (key == "Shared_Dirty:") maps.back().shared_dirty_kb = kb;
    if (key == "Anonymous:") maps.back().anonymous_kb = kb;
  }
  return maps;
}

}  // namespace

ResidentMemory read_resident_memory() {
  ResidentMemory r;
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key) {
    long kb = -1;
    if (key == "VmRSS:" || key == "VmHWM:" || key == "RssAnon:" || key == "RssFile:") {
      in >> kb;
      if (key == "VmRSS:") r.rss_kb = kb;
      if (key == "VmHWM:") r.peak_kb = kb;
      if (key == "RssAnon:") r.anon_kb = kb;
      if (key == "RssFile:") r.file_kb = kb;
    }
    in.ignore(1 << 16, '\n');
  }
  return r;
}

StartupTrim trim_startup_pages() {
  StartupTrim t;
#if defined(__GLIBC__)
  t.heap_trimmed = ::malloc_trim(0) != 0;
#endif
  // Read every mapping first, advise afterwards: the advice must not race the listing.
  for (const Mapping& m : read_smaps()) {
    const bool file = m.inode != 0 && !m.path.empty() && m.path.front() == '/';
    // Never writable (r--, r-x): text, .rodata, .eh_frame, the loader's tables, RELRO after
    // relocation (its relocated pages are dirty, so the clean test below skips it).
    const bool read_only = m.perms == "r--p" || m.perms == "r-xp" || m.perms == "r--s";
    const bool clean = m.private_dirty_kb == 0 && m.shared_dirty_kb == 0 && m.anonymous_kb == 0;
    if (!file || !read_only || !clean || m.end <= m.start) continue;
    if (::madvise(reinterpret_cast<void*>(m.start), m.end - m.start, MADV_DONTNEED) == 0) {
      t.advised_bytes += m.end - m.start;
      ++t.mappings;
    }
  }
  return t;
}

}  // namespace msh::hardware
