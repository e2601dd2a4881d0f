// Replays fuzz inputs through a target without libFuzzer: every file named on the command line,
// or found in a directory named there, goes through LLVMFuzzerTestOneInput once. `make test`
// runs each target over its corpus (fuzz/corpus/TARGET: the seeds, what fuzzing added, and every
// input that once crashed), so a fixed defect stays fixed.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

int replay(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "%s: cannot open file\n", file.c_str());
    return 1;
  }
  const std::vector<char> bytes{std::istreambuf_iterator<char>(in), {}};
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  int inputs = 0, failed = 0;
  for (int i = 1; i < argc; ++i) {
    const std::filesystem::path p(argv[i]);
    std::error_code ec;
    if (std::filesystem::is_directory(p, ec)) {
      std::vector<std::filesystem::path> files;
      for (const auto& e : std::filesystem::directory_iterator(p))
        if (e.is_regular_file()) files.push_back(e.path());
      std::sort(files.begin(), files.end());  // a stable order, for a reproducible log
      for (const auto& f : files) failed += replay(f), ++inputs;
    } else {
      failed += replay(p), ++inputs;
    }
  }
  if (inputs == 0) {
    std::fprintf(stderr, "no inputs: give files or corpus directories\n");
    return 1;
  }
  std::printf("%d inputs replayed\n", inputs);
  return failed ? 1 : 0;
}
