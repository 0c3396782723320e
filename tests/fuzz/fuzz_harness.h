#pragma once
/**
 * @file fuzz_harness.h
 * @brief A seeded mutation fuzzer without libFuzzer: inputs are corpus files (tests/fuzz_corpus/)
 * mutated by a std::mt19937_64 (byte flips, random bytes, special tokens such as `nan`, `1e400`
 * or huge counts, digit tweaks, deleted, duplicated, swapped and empty lines, duplicated blocks,
 * truncation, splices of two corpus files). Each target says whether its parser accepted or
 * rejected an input and throws Finding when the contract is broken; any other exception, a crash,
 * a sanitizer report or an input that runs longer than the watchdog's bound is a finding too.
 *
 * Input k of seed S is mutated by its own generator (seeded from S and k), so
 * `--seed S --input k` replays exactly the input a run reported, whatever came before it.
 *
 * Options (each also as an environment variable, the option wins):
 *   --seconds T    (PDAMP_FUZZ_SECONDS, default 30) wall-time budget of the run
 *   --iterations N (PDAMP_FUZZ_ITERATIONS, default unlimited) at most N inputs
 *   --seed S       (PDAMP_FUZZ_SEED, default 20261218) the run's seed
 *   --input k      replay input k of the seed only (prints it, then checks it)
 *   --corpus DIR   the corpus root (default: the source tree's tests/fuzz_corpus)
 *   --findings DIR where a finding's input is written (default: the working directory)
 */
#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <mutex>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <typeinfo>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

namespace pdamp::fuzz
{
  /// The contract of a parser is broken; the message says how.
  struct Finding : std::runtime_error
  {
    using std::runtime_error::runtime_error;
  };

  enum class Outcome
  {
    accepted,
    rejected
  };

  /// The message of a documented rejection must be one non-empty line (the program prints it as
  /// `pdamp: error: <what>`).
  inline void check_one_line(const char* what, const char* type)
  {
    const std::string text(what);
    if (text.empty())
      throw Finding(std::string(type) + " with an empty message");
    if (text.find('\n') != std::string::npos)
      throw Finding(std::string(type) + " message spans several lines: \"" + text + "\"");
  }

  /// Read a whole file.
  inline std::string read_file(const std::filesystem::path& path)
  {
    std::ifstream in(path, std::ios::binary);
    if (!in)
      throw std::runtime_error("fuzz: cannot read " + path.string());
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }

  /// Valid inputs to start from, and regression inputs of fixed findings (files named
  /// `reject-*`), which need only keep the contract: the valid ones must be accepted unmutated.
  struct Corpus
  {
    std::vector<std::string> inputs;
    std::vector<std::string> names;
    std::vector<bool>        must_accept;

    void add(std::string input, std::string name, bool valid)
    {
      inputs.push_back(std::move(input));
      names.push_back(std::move(name));
      must_accept.push_back(valid);
    }
  };

  /// The regular files of a folder, sorted by name (not the file system's order).
  inline std::vector<std::filesystem::path> sorted_files(const std::filesystem::path& dir)
  {
    std::vector<std::filesystem::path> paths;
    for (const auto& entry : std::filesystem::directory_iterator(dir))
      if (entry.is_regular_file())
        paths.push_back(entry.path());
    std::sort(paths.begin(), paths.end());
    return paths;
  }

  inline bool is_regression(const std::filesystem::path& p) { return p.filename().string().rfind("reject-", 0) == 0; }

  /// The files of a corpus folder, one input each, sorted by name (not the file system's order).
  inline Corpus load_corpus(const std::filesystem::path& dir)
  {
    Corpus corpus;
    for (const auto& p : sorted_files(dir))
      corpus.add(read_file(p), p.filename().string(), !is_regression(p));
    if (corpus.inputs.empty())
      throw std::runtime_error("fuzz: empty corpus " + dir.string());
    return corpus;
  }

  /// The files of a corpus folder that hold one input per line (blank lines and lines starting
  /// with `#` skipped; the two characters `\n` stand for a line break inside an input).
  inline Corpus load_lines(const std::filesystem::path& dir)
  {
    Corpus corpus;
    for (const auto& p : sorted_files(dir))
    {
      std::istringstream in(read_file(p));
      int                n = 0;
      for (std::string line; std::getline(in, line);)
        if (++n, !line.empty() && line[0] != '#')
        {
          for (std::size_t at = line.find("\\n"); at != std::string::npos; at = line.find("\\n", at + 1))
            line.replace(at, 2, "\n");
          corpus.add(line, p.filename().string() + ":" + std::to_string(n), !is_regression(p));
        }
    }
    if (corpus.inputs.empty())
      throw std::runtime_error("fuzz: no inputs in " + dir.string());
    return corpus;
  }

  /// Tokens that parsers of numbers, lists and sections tend to get wrong.
  inline const std::vector<std::string>& special_tokens()
  {
    static const std::vector<std::string> tokens = {
      "nan", "NaN", "-nan", "inf", "-inf", "INFINITY", "-0", "0", "0.0", "-1", "1e400", "-1e400", "1e-400",
      "4.9e-324", "2.2250738585072014e-308", "1.7976931348623157e308", "0x1p3", "1e", "e5", ".", "-", "+",
      "100000", "100001", "99999", "1e5", "4294967295", "4294967296", "4294967297", "2147483648",
      "9223372036854775807", "9223372036854775808", "99999999999999999999999", "-2147483649", " ", "\t",
      "\n", "\r\n", "\r", "\v", "\f", "#", ",", ":", "::", ",,", "=", "/", "//", "\\", "\\\n", "\"", "'",
      std::string(1, '\0'), "\xff", "\xc3\xa9", "atoms", "Atoms", "Velocities", "xlo xhi", "ylo yhi",
      "zlo zhi", "atom types", "subsection", "end", "set", "include", "auto", "true", "false"};
    return tokens;
  }

  /// Mutations of one input, drawn from its own generator.
  class Mutator
  {
  public:
    explicit Mutator(std::mt19937_64& rng)
      : rng_(rng)
    {}

    std::size_t below(std::size_t n) { return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }
    bool        chance(double p) { return std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < p; }

    /// 1 to 8 mutations (fewer more often), sometimes none: the corpus itself must pass.
    std::string mutate(std::string s, const std::vector<std::string>& corpus)
    {
      if (chance(0.02))
        return s;
      std::size_t n = 1;
      while (n < 8 && chance(0.5))
        ++n;
      for (std::size_t i = 0; i < n; ++i)
        mutate_once(s, corpus);
      return s;
    }

  private:
    std::mt19937_64& rng_;

    const std::string& token() { return special_tokens()[below(special_tokens().size())]; }

    static std::vector<std::string> split_lines(const std::string& s)
    {
      std::vector<std::string> lines;
      std::size_t              begin = 0;
      while (begin <= s.size())
      {
        const std::size_t end = s.find('\n', begin);
        if (end == std::string::npos)
        {
          if (begin < s.size())
            lines.push_back(s.substr(begin));
          break;
        }
        lines.push_back(s.substr(begin, end - begin + 1)); // keeps its '\n'
        begin = end + 1;
      }
      return lines;
    }

    static std::string join(const std::vector<std::string>& lines)
    {
      std::string s;
      for (const auto& l : lines)
        s += l;
      return s;
    }

    /// [begin, end) of a number-like run of characters around a random position, if any.
    bool number_span(const std::string& s, std::size_t& begin, std::size_t& end)
    {
      const auto is_num = [](char c) {
        return (c >= '0' && c <= '9') || c == '.' || c == 'e' || c == 'E' || c == '-' || c == '+';
      };
      for (int tries = 0; tries < 8 && !s.empty(); ++tries)
      {
        std::size_t p = below(s.size());
        if (!(s[p] >= '0' && s[p] <= '9'))
          continue;
        begin = end = p;
        while (begin > 0 && is_num(s[begin - 1]))
          --begin;
        while (end < s.size() && is_num(s[end]))
          ++end;
        return true;
      }
      return false;
    }

    void mutate_once(std::string& s, const std::vector<std::string>& corpus)
    {
      switch (below(14))
      {
        case 0: // flip one bit
          if (!s.empty())
            s[below(s.size())] ^= static_cast<char>(1u << below(8));
          break;
        case 1: // a random byte replaces one
          if (!s.empty())
            s[below(s.size())] = static_cast<char>(below(256));
          break;
        case 2: // a random byte inserted
          s.insert(s.begin() + static_cast<std::ptrdiff_t>(below(s.size() + 1)), static_cast<char>(below(256)));
          break;
        case 3: // a run of bytes deleted
          if (!s.empty())
          {
            const std::size_t p = below(s.size());
            s.erase(p, 1 + below(std::min<std::size_t>(16, s.size() - p)));
          }
          break;
        case 4: // a special token inserted
          s.insert(below(s.size() + 1), token());
          break;
        case 5: // a number replaced by a special token
        case 6:
        {
          std::size_t b = 0, e = 0;
          if (number_span(s, b, e))
            s.replace(b, e - b, token());
          else
            s.insert(below(s.size() + 1), token());
          break;
        }
        case 7: // one digit changed (100000 -> 100001, a count off by one, ...)
          for (int tries = 0; tries < 16 && !s.empty(); ++tries)
          {
            const std::size_t p = below(s.size());
            if (s[p] >= '0' && s[p] <= '9')
            {
              s[p] = static_cast<char>('0' + below(10));
              break;
            }
          }
          break;
        case 8: // a line deleted
        case 9: // a line duplicated
        case 10: // an empty line inserted
        case 11: // a block of lines duplicated (a section twice) or two lines swapped
        {
          std::vector<std::string> lines = split_lines(s);
          const std::size_t        op    = below(4);
          if (op == 2 || lines.empty())
            lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(below(lines.size() + 1)), chance(0.5) ? "\n" : " \n");
          else if (op == 0)
            lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(below(lines.size())));
          else if (op == 1)
          {
            const std::size_t p = below(lines.size());
            lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(p), lines[p]);
          }
          else if (chance(0.5))
          {
            const std::size_t b = below(lines.size());
            const std::size_t e = b + 1 + below(std::min<std::size_t>(lines.size() - b, 40));
            std::vector<std::string> block(lines.begin() + static_cast<std::ptrdiff_t>(b),
                                           lines.begin() + static_cast<std::ptrdiff_t>(e));
            lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(below(lines.size() + 1)), block.begin(), block.end());
          }
          else
            std::swap(lines[below(lines.size())], lines[below(lines.size())]);
          s = join(lines);
          break;
        }
        case 12: // truncated
          if (!s.empty())
            s.resize(below(s.size()));
          break;
        default: // spliced with another corpus input
        {
          const std::string& other = corpus[below(corpus.size())];
          s = s.substr(0, below(s.size() + 1)) + other.substr(below(other.size() + 1));
          break;
        }
      }
    }
  };

  /// One fuzz target: a name, its corpus, and the check of one input.
  struct Target
  {
    std::string                                name;
    Corpus                                     corpus;
    std::function<Outcome(const std::string&)> check;
  };

  namespace detail
  {
    // What the watchdog and the crash handlers report: the input being checked, copied here under
    // the mutex before its check starts (never touched by the check itself).
    inline std::mutex            current_mutex;
    inline std::string           current_input;
    inline char                  current_label[256] = "";
    inline char                  current_path[4096] = "";
    inline std::atomic<int64_t>  started_ns{-1}; // steady-clock start of the current input, -1: none
    inline std::atomic<bool>     done{false};

    inline int64_t now_ns()
    {
      return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
    }

    /// Async-signal-safe: the label and the input bytes written with write(2).
    inline void dump_current()
    {
      const char* head = "\nfuzz: FINDING (crash or sanitizer report) on ";
      (void)!write(2, head, std::strlen(head));
      (void)!write(2, current_label, std::strlen(current_label));
      const char* tail = "; its input is in ";
      (void)!write(2, tail, std::strlen(tail));
      (void)!write(2, current_path, std::strlen(current_path));
      (void)!write(2, "\n", 1);
      const int fd = open(current_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd >= 0)
      {
        (void)!write(fd, current_input.data(), current_input.size());
        close(fd);
      }
    }

    inline void on_signal(int sig)
    {
      dump_current();
      std::signal(sig, SIG_DFL);
      std::raise(sig);
    }
  } // namespace detail
} // namespace pdamp::fuzz

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/common_interface_defs.h>
#define PDAMP_FUZZ_SANITIZED 1
#endif

namespace pdamp::fuzz
{
  struct Options
  {
    double                   seconds    = 30.0;
    std::uint64_t            iterations = UINT64_MAX;
    std::uint64_t            seed       = 20261218;
    std::int64_t             input      = -1;
    std::string              corpus     = PDAMP_FUZZ_CORPUS;
    std::string              findings   = ".";
    std::vector<std::string> targets; ///< empty: all
  };

  inline Options parse_options(int argc, char** argv)
  {
    Options o;
    if (const char* e = std::getenv("PDAMP_FUZZ_SECONDS"))
      o.seconds = std::stod(e);
    if (const char* e = std::getenv("PDAMP_FUZZ_ITERATIONS"))
      o.iterations = std::stoull(e);
    if (const char* e = std::getenv("PDAMP_FUZZ_SEED"))
      o.seed = std::stoull(e);
    for (int i = 1; i < argc; ++i)
    {
      const std::string a    = argv[i];
      auto              next = [&]() -> std::string {
        if (i + 1 >= argc)
          throw std::invalid_argument("fuzz: " + a + " needs a value");
        return argv[++i];
      };
      if (a == "--seconds")
        o.seconds = std::stod(next());
      else if (a == "--iterations")
        o.iterations = std::stoull(next());
      else if (a == "--seed")
        o.seed = std::stoull(next());
      else if (a == "--input")
        o.input = std::stoll(next());
      else if (a == "--corpus")
        o.corpus = next();
      else if (a == "--findings")
        o.findings = next();
      else if (a == "--target")
        o.targets.push_back(next());
      else
        throw std::invalid_argument("fuzz: unknown option " + a +
                                    " (--seconds T --iterations N --seed S --input K --target NAME --corpus DIR "
                                    "--findings DIR)");
    }
    return o;
  }
  /// parse_options(), or false after printing why (the fuzzer then exits 2).
  inline bool parse_options_or_say_why(int argc, char** argv, Options& o)
  {
    try
    {
      o = parse_options(argc, argv);
      return true;
    }
    catch (const std::exception& e)
    {
      std::cerr << e.what() << "\n";
      return false;
    }
  }


  /// The generator of input k of seed s (splitmix64 of both, so neighbouring k are unrelated).
  inline std::uint64_t input_seed(std::uint64_t s, std::uint64_t k)
  {
    std::uint64_t z = s + 0x9e3779b97f4a7c15ULL * (k + 1);
    z               = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z               = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }

  /// A printable form of an input for the log (control bytes escaped, long inputs cut).
  inline std::string printable(const std::string& s, std::size_t max = 2000)
  {
    std::string out;
    for (std::size_t i = 0; i < s.size() && i < max; ++i)
    {
      const unsigned char c = static_cast<unsigned char>(s[i]);
      if (c == '\n')
        out += "\\n\n";
      else if (c == '\\')
        out += "\\\\";
      else if (c < 0x20 || c >= 0x7f)
      {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\x%02x", c);
        out += buf;
      }
      else
        out += static_cast<char>(c);
    }
    if (s.size() > max)
      out += "... (" + std::to_string(s.size()) + " bytes)";
    return out;
  }

  /**
   * @brief Run the targets round-robin on mutated inputs until the budget is spent or a finding.
   * @return 0 when nothing was found, 1 on a finding (its input written under --findings).
   */
  inline int run(int argc, char** argv, const std::string& program, std::vector<Target> targets)
  {
    Options o;
    try
    {
      o = parse_options(argc, argv);
    }
    catch (const std::exception& e)
    {
      std::cerr << e.what() << "\n";
      return 2;
    }
    if (!o.targets.empty())
    {
      std::vector<Target> chosen;
      for (auto& t : targets)
        if (std::find(o.targets.begin(), o.targets.end(), t.name) != o.targets.end())
          chosen.push_back(std::move(t));
      targets = std::move(chosen);
      if (targets.empty())
      {
        std::cerr << program << ": no such --target\n";
        return 2;
      }
    }

    // One input over this bound is a finding (a hang, or a parser that is quadratic in its input):
    // every corpus input parses in well under a millisecond, also under ASan, so 1 s is a margin of
    // more than 1000x that no honest input of these sizes comes near.
    constexpr double watchdog_s = 1.0;
    std::signal(SIGSEGV, detail::on_signal);
    std::signal(SIGBUS, detail::on_signal);
    std::signal(SIGFPE, detail::on_signal);
    std::signal(SIGILL, detail::on_signal);
    std::signal(SIGABRT, detail::on_signal);
#ifdef PDAMP_FUZZ_SANITIZED
    __sanitizer_set_death_callback(detail::dump_current);
#endif
    std::thread watchdog([&] {
      while (!detail::done.load())
      {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        const int64_t t0 = detail::started_ns.load();
        if (t0 >= 0 && double(detail::now_ns() - t0) * 1e-9 > watchdog_s)
        {
          std::lock_guard<std::mutex> lock(detail::current_mutex);
          std::fprintf(stderr, "\nfuzz: FINDING (an input ran longer than %.1f s: a hang?)", watchdog_s);
          detail::dump_current();
          std::_Exit(1);
        }
      }
    });

    // The valid corpus inputs must be accepted as they are: a target that rejects everything
    // (a wrong path, a check that cannot pass) would otherwise fuzz nothing and report no finding.
    for (const Target& t : targets)
      for (std::size_t i = 0; i < t.corpus.inputs.size(); ++i)
      {
        std::string failure;
        try
        {
          if (t.check(t.corpus.inputs[i]) != Outcome::accepted && t.corpus.must_accept[i])
            failure = "rejected";
        }
        catch (const std::exception& e)
        {
          failure = e.what();
        }
        if (!failure.empty())
        {
          std::cout << program << ": corpus input " << t.corpus.names[i] << " of " << t.name
                    << " is not accepted: " << failure << "\n";
          detail::done.store(true);
          watchdog.join();
          return 1;
        }
      }

    struct Count
    {
      std::uint64_t tried = 0, accepted = 0, rejected = 0;
    };
    std::vector<Count> counts(targets.size());
    const auto         t_start  = std::chrono::steady_clock::now();
    int                status   = 0;
    std::uint64_t      k        = o.input >= 0 ? static_cast<std::uint64_t>(o.input) : 0;
    const std::uint64_t k_end   = o.input >= 0 ? k + 1 : o.iterations;
    std::cout << program << ": seed " << o.seed << ", budget " << o.seconds << " s"
              << (o.iterations != UINT64_MAX ? ", at most " + std::to_string(o.iterations) + " inputs" : "")
              << ", watchdog " << watchdog_s << " s per input\n";

    for (; k < k_end; ++k)
    {
      if (o.input < 0 && std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count() > o.seconds)
        break;
      std::mt19937_64 rng(input_seed(o.seed, k));
      Mutator         mutator(rng);
      const std::size_t ti     = static_cast<std::size_t>(k % targets.size());
      Target&           target = targets[ti];
      const std::string input  = mutator.mutate(target.corpus.inputs[mutator.below(target.corpus.inputs.size())],
                                                 target.corpus.inputs);
      const std::string label  = target.name + " input " + std::to_string(k) + " of seed " + std::to_string(o.seed) +
                                " (replay: " + program + " --seed " + std::to_string(o.seed) + " --input " +
                                std::to_string(k) + ")";
      const std::string path = o.findings + "/fuzz-finding-" + target.name + "-" + std::to_string(o.seed) + "-" +
                               std::to_string(k) + ".txt";
      {
        std::lock_guard<std::mutex> lock(detail::current_mutex);
        detail::current_input = input;
        std::snprintf(detail::current_label, sizeof detail::current_label, "%s", label.c_str());
        std::snprintf(detail::current_path, sizeof detail::current_path, "%s", path.c_str());
      }
      if (o.input >= 0)
        std::cout << "input (" << input.size() << " bytes):\n" << printable(input, SIZE_MAX) << "\n";
      std::string failure;
      detail::started_ns.store(detail::now_ns());
      try
      {
        const Outcome outcome = target.check(input);
        ++(outcome == Outcome::accepted ? counts[ti].accepted : counts[ti].rejected);
        if (o.input >= 0)
          std::cout << (outcome == Outcome::accepted ? "accepted\n" : "rejected as documented\n");
      }
      catch (const Finding& f)
      {
        failure = f.what();
      }
      catch (const std::exception& e)
      {
        failure = std::string("undocumented exception ") + typeid(e).name() + ": " + e.what();
      }
      catch (...)
      {
        failure = "an exception not derived from std::exception";
      }
      detail::started_ns.store(-1);
      ++counts[ti].tried;
      if (!failure.empty())
      {
        std::lock_guard<std::mutex> lock(detail::current_mutex);
        std::ofstream(path, std::ios::binary) << input;
        std::cout << "fuzz: FINDING on " << label << ": " << failure << "\ninput written to " << path << ":\n"
                  << printable(input) << "\n";
        status = 1;
        break;
      }
    }
    detail::done.store(true);
    watchdog.join();

    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    Count        total;
    for (std::size_t i = 0; i < targets.size(); ++i)
    {
      std::cout << "  " << targets[i].name << ": " << counts[i].tried << " inputs, " << counts[i].accepted
                << " accepted, " << counts[i].rejected << " rejected (corpus " << targets[i].corpus.inputs.size()
                << " files)\n";
      total.tried += counts[i].tried;
      total.accepted += counts[i].accepted;
      total.rejected += counts[i].rejected;
    }
    std::cout << program << ": seed " << o.seed << ": " << total.tried << " inputs in " << wall << " s, "
              << total.accepted << " accepted, " << total.rejected << " rejected, "
              << (status == 0 ? "no finding" : "FINDING") << "\n";
    return status;
  }
} // namespace pdamp::fuzz
