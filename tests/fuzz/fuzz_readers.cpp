// A seeded mutation fuzzer for every reader of user files: the case file (TOML), the specimen
// files (CSV, LAMMPS data, YADE text, VTP) and drpack's state file. Each input is a corpus file
// with random byte flips, insertions, deletions, duplicated runs and splices from another corpus
// file. A reader may refuse an input only with drpack::Error (the named error the CLI prints);
// any other exception, a crash or an input that takes longer than the watchdog is a finding, and
// the input is saved beside the corpus as crash-<kind>-<n>.
//   drpack_fuzz KIND CORPUS_DIR SECONDS [SEED]      KIND: case | csv | lammps | yade | vtp | drpk
// libFuzzer is not used: this runs with g++ alone, reproducibly for a seed.
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include "drpack/core/error.hpp"
#include "drpack/core/rng.hpp"
#include "drpack/io/case_config.hpp"
#include "drpack/io/checkpoint.hpp"
#include "drpack/io/exports.hpp"

namespace fs = std::filesystem;
using namespace drpack;

namespace {

std::string current_input_path;  // the input under test, for the watchdog's message

void on_alarm(int) {
  const char msg[] = "drpack_fuzz: an input took longer than the watchdog (a hang); it is kept as ";
  [[maybe_unused]] auto n = ::write(2, msg, sizeof(msg) - 1);
  n = ::write(2, current_input_path.c_str(), current_input_path.size());
  n = ::write(2, "\n", 1);
  std::_Exit(70);
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

std::string mutate(std::string s, const std::vector<std::string>& corpus, Rng& rng) {
  const auto pick = [&](std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(rng.uniform() * n); };
  const int edits = 1 + static_cast<int>(rng.uniform() * 8);
  for (int e = 0; e < edits; ++e) {
    const double kind = rng.uniform();
    const std::size_t at = pick(s.size() + 1);
    if (kind < 0.3 && !s.empty()) {
      s[std::min(at, s.size() - 1)] ^= static_cast<char>(1 << pick(8));
    } else if (kind < 0.45) {
      static const char* tokens[] = {"nan", "inf", "-1", "0", "1e308",        "-0",     "[",  "]", "=",
                                     "\"",  ",",   "\n", "#", "999999999999", "1e-320", "[[", "{", " "};
      s.insert(std::min(at, s.size()), tokens[pick(std::size(tokens))]);
    } else if (kind < 0.6 && !s.empty()) {
      s.erase(std::min(at, s.size() - 1), 1 + pick(16));
    } else if (kind < 0.75 && !s.empty()) {
      const std::size_t from = pick(s.size()), len = std::min<std::size_t>(1 + pick(64), s.size() - from);
      s.insert(std::min(at, s.size()), s.substr(from, len));
    } else if (kind < 0.9) {
      const std::string& other = corpus[pick(corpus.size())];
      if (!other.empty()) {
        const std::size_t from = pick(other.size()),
                          len = std::min<std::size_t>(1 + pick(256), other.size() - from);
        s.insert(std::min(at, s.size()), other.substr(from, len));
      }
    } else {
      s.resize(at);  // truncation
    }
  }
  return s.size() > (1u << 20) ? s.substr(0, 1u << 20) : s;
}

// State files end with an FNV-1a 64 of all bytes before it (io/checkpoint.cpp): the fuzzer
// reseals half of its inputs so that the parser behind the checksum is reached too.
std::string reseal(std::string s) {
  if (s.size() < 16) return s;
  std::uint64_t h = 14695981039346656037ULL;
  for (std::size_t i = 0; i < s.size() - 8; ++i)
    h = (h ^ static_cast<unsigned char>(s[i])) * 1099511628211ULL;
  std::memcpy(s.data() + s.size() - 8, &h, 8);
  return s;
}

using Target = std::function<void(const std::string& input, const std::string& path)>;

Target target_for(const std::string& kind, const std::string& scratch) {
  if (kind == "case")
    return [scratch](const std::string& text, const std::string&) { parse_case(text, "fuzz.toml", scratch); };
  if (kind == "drpk") return [](const std::string&, const std::string& path) { read_checkpoint(path); };
  const ExportFormat f = parse_export_format(kind);
  return [f](const std::string&, const std::string& path) { read_specimen(path, f); };
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s case|csv|lammps|yade|vtp|drpk CORPUS_DIR SECONDS [SEED]\n", argv[0]);
    return 2;
  }
  const std::string kind = argv[1];
  const fs::path corpus_dir = argv[2];
  const double seconds = std::atof(argv[3]);
  Rng rng(argc > 4 ? std::strtoull(argv[4], nullptr, 10) : 1);
  std::vector<std::string> corpus;
  for (const auto& e : fs::directory_iterator(corpus_dir))
    if (e.is_regular_file() && e.path().filename().string().rfind("crash-", 0) != 0)
      corpus.push_back(read_file(e.path()));
  if (corpus.empty()) {
    std::fprintf(stderr, "drpack_fuzz: no corpus files in %s\n", corpus_dir.c_str());
    return 2;
  }
  const fs::path scratch = fs::temp_directory_path() / ("drpack-fuzz-" + std::to_string(::getpid()));
  fs::create_directories(scratch);
  const std::string path = (scratch / ("input." + kind)).string();
  current_input_path = path;
  std::signal(SIGALRM, on_alarm);
  const Target run = target_for(kind, scratch.string());
  const auto start = std::chrono::steady_clock::now();
  long inputs = 0, refused = 0, findings = 0;
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < seconds) {
    std::string input = mutate(corpus[static_cast<std::size_t>(rng.uniform() * corpus.size())], corpus, rng);
    if (kind == "drpk" && rng.uniform() < 0.5) input = reseal(std::move(input));
    std::ofstream(path, std::ios::binary) << input;
    ::alarm(10);  // a reader of a 1 MiB input that takes 10 s is hanging
    try {
      run(input, path);
    } catch (const Error&) {
      ++refused;
    } catch (const std::exception& e) {
      const fs::path saved = corpus_dir / ("crash-" + kind + "-" + std::to_string(findings++));
      std::ofstream(saved, std::ios::binary) << input;
      std::fprintf(stderr, "finding: %s (not a drpack::Error): saved %s\n", e.what(), saved.c_str());
    }
    ::alarm(0);
    ++inputs;
  }
  fs::remove_all(scratch);
  std::printf("%s: %ld inputs in %.0f s, %ld refused with a named error, %ld findings\n", kind.c_str(),
              inputs, seconds, refused, findings);
  return findings == 0 ? 0 : 1;
}
