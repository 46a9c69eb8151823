// Scans the given files and folders (*.cpp, *.hpp) for statements with more than one random
// draw (draw_scan.hpp). Prints `file:line: N draws in one statement: ...` for each and exits 1 if
// any was found, 2 on a usage or read error, 0 otherwise.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <vector>

#include "draw_scan.hpp"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: msh_draw_scan PATH...\n";
    return 2;
  }
  std::vector<fs::path> files;
  for (int a = 1; a < argc; ++a) {
    const fs::path p(argv[a]);
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      for (const auto& e : fs::recursive_directory_iterator(p)) {
        const auto ext = e.path().extension();
        if (e.is_regular_file() && (ext == ".cpp" || ext == ".hpp")) files.push_back(e.path());
      }
    } else if (fs::is_regular_file(p, ec)) {
      files.push_back(p);
    } else {
      std::cerr << "msh_draw_scan: " << p.string() << ": no such file or folder\n";
      return 2;
    }
  }
  std::sort(files.begin(), files.end());
  int bad = 0;
  for (const auto& f : files) {
    std::ifstream in(f, std::ios::binary);
    if (!in) {
      std::cerr << "msh_draw_scan: " << f.string() << ": cannot read\n";
      return 2;
    }
    std::ostringstream text;
    text << in.rdbuf();
    for (const auto& d : msh::build_rules::find_multi_draw_statements(text.str())) {
      std::cout << f.string() << ":" << d.line << ": " << d.draws
                << " random draws in one statement (their order is unspecified): " << d.statement
                << "\n";
      ++bad;
    }
  }
  std::cout << "msh_draw_scan: " << files.size() << " files, " << bad
            << " statements with more than one draw\n";
  return bad == 0 ? 0 : 1;
}
