#include "apps/session/checkpointing.h"

#include "apps/session/build_info.h"
#include "apps/session/platform_info.h"

#include <CLI/CLI.hpp>

#include <csignal>
#include <cstdint>
#include <cstdio>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace pdamp
{
  namespace
  {
    volatile std::sig_atomic_t signal_seen = 0;

    extern "C" void remember_signal(const int number) { signal_seen = number; }

    struct sigaction previous_int, previous_term;

    constexpr char magic[] = "pdamp checkpoint 1\n";

    /// FNV-1a over the payload: a torn or altered file is refused rather than restarted from.
    std::uint64_t checksum(const std::string& bytes)
    {
      std::uint64_t h = 1469598103934665603ull;
      for (const char c : bytes)
      {
        h ^= static_cast<unsigned char>(c);
        h *= 1099511628211ull;
      }
      return h;
    }

    /// What must be equal for a restart to continue the same run: the command, every effective
    /// parameter and the build (the bytes are this build's memory layout and arithmetic).
    std::string fingerprint_of(const RunContext& run)
    {
      const RunRecord r = run.record();
      return r.command + "\n" + r.parameters_prm + "\npdamp " + build_info::version() + " " +
             build_info::git_commit() + (build_info::git_dirty() ? " dirty" : "") + " " + build_info::build_type() +
             " " + platform_info::compiler() + " kernels " + platform_info::kernel_clone() + "\n";
    }

    std::string signal_name(const int number) { return number == SIGINT ? "SIGINT" : "SIGTERM"; }
  } // namespace

  void add_checkpoint_options(CLI::App& command, CheckpointOptions& options)
  {
    command
      .add_option("--checkpoint-every", options.every_s,
                  "Write the whole state every this many seconds of wall clock, at the next safe point "
                  "(docs/reference/checkpoint.md)")
      ->type_name("SECONDS")
      ->check(CLI::PositiveNumber);
    command
      .add_option("--checkpoint-file", options.file,
                  "Where checkpoints go (default: the -o file's path + .checkpoint, or pdamp_<command>.checkpoint)")
      ->type_name("FILE");
    command.add_option("--restart", options.restart, "Continue the run a checkpoint file holds (same case, command, build)")
      ->type_name("FILE");
  }

  Checkpointer::Checkpointer(const CheckpointOptions& options, const RunContext& run, const bool resume_if_present)
    : every_s_(options.every_s)
    , resume_if_present_(resume_if_present)
    , path_(!options.file.empty()     ? options.file
            : !options.restart.empty() ? options.restart
            : !run.output_path().empty() ? run.output_path() + ".checkpoint"
                                         : "pdamp_" + run.record().command + ".checkpoint")
    , fingerprint_(fingerprint_of(run))
    , last_(std::chrono::steady_clock::now())
  {
    if (!options.restart.empty())
      restored_ = read_checkpoint_file(options.restart, fingerprint_);
    else if (resume_if_present && every_s_ > 0.0)
      restored_ = read_if_present(path_).value_or(std::string());
    // A checkpoint that cannot be written is found now, not after an interval of work.
    if (every_s_ > 0.0)
      check_results_path(path_, "--checkpoint-file");
    signal_seen = 0;
    struct sigaction action{};
    action.sa_handler = remember_signal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    sigaction(SIGINT, &action, &previous_int);
    sigaction(SIGTERM, &action, &previous_term);
  }

  Checkpointer::~Checkpointer()
  {
    sigaction(SIGINT, &previous_int, nullptr);
    sigaction(SIGTERM, &previous_term, nullptr);
  }

  bool Checkpointer::interrupted() { return signal_seen != 0; }

  void Checkpointer::throw_interrupted() const
  {
    const int number = signal_seen;
    throw Interrupted("interrupted by " + signal_name(number) + ": checkpoint " + path_ + " written; " +
                        (resume_if_present_ && every_s_ > 0.0 ? "the same command continues" : "continue with --restart " + path_),
                      number);
  }

  void Checkpointer::finished()
  {
    if (n_written_ > 0)
      std::remove(path_.c_str());
  }

  StateArchive* Checkpointer::restore(const std::function<void(StateArchive&)>& own)
  {
    if (!restarting())
      return nullptr;
    archive_.emplace(StateArchive::for_loading(restored_));
    own(*archive_);
    return &*archive_;
  }

  std::function<void(const std::function<void(StateArchive&)>&)>
  Checkpointer::at_safe_point(std::function<void(StateArchive&)> own, std::function<void()> flush)
  {
    return [this, own = std::move(own), flush = std::move(flush)](const std::function<void(StateArchive&)>& rest) {
      poll(
        [&](StateArchive& a) {
          own(a);
          rest(a);
        },
        flush);
    };
  }

  std::optional<std::string> Checkpointer::read_if_present(const std::string& path) const
  {
    if (!std::ifstream(path))
      return std::nullopt;
    return read_checkpoint_file(path, fingerprint_);
  }

  void Checkpointer::write(const std::function<void(StateArchive&)>& save, const std::string& path)
  {
    StateArchive a = StateArchive::for_saving();
    save(a);
    write_checkpoint_file(path.empty() ? path_ : path, fingerprint_, a.bytes());
    ++n_written_;
    last_ = std::chrono::steady_clock::now();
  }

  void Checkpointer::poll(const std::function<void(StateArchive&)>& save, const std::function<void()>& flush,
                          const std::string& path)
  {
    if (interrupted())
    {
      write(save, path);
      if (flush)
        flush();
      throw_interrupted();
    }
    if (every_s_ > 0.0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - last_).count() >= every_s_)
      write(save, path);
  }

  void write_checkpoint_file(const std::string& path, const std::string& fingerprint, const std::string& payload)
  {
    const std::string temporary = path + ".tmp." + std::to_string(getpid());
    std::ostringstream header;
    header << magic << fingerprint.size() << ' ' << payload.size() << ' ' << checksum(payload) << '\n';
    const std::string text = header.str() + fingerprint + payload;
    const int         fd   = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    bool              ok   = fd >= 0;
    for (std::size_t done = 0; ok && done < text.size();)
    {
      const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
      ok              = n > 0;
      done += ok ? static_cast<std::size_t>(n) : 0;
    }
    ok = ok && ::fsync(fd) == 0;
    if (fd >= 0)
      ok = ::close(fd) == 0 && ok;
    ok = ok && std::rename(temporary.c_str(), path.c_str()) == 0;
    if (!ok)
    {
      std::remove(temporary.c_str());
      throw RunFailure("--checkpoint-file = " + path + ": cannot be written");
    }
  }

  std::string read_checkpoint_file(const std::string& path, const std::string& fingerprint)
  {
    std::ifstream in(path, std::ios::binary);
    if (!in)
      throw UsageError("--restart = " + path + ": cannot be read");
    std::string line;
    std::getline(in, line);
    if (line + "\n" != magic)
      throw UsageError("--restart = " + path + ": not a pdamp checkpoint");
    std::size_t   n_fingerprint = 0, n_payload = 0;
    std::uint64_t sum = 0;
    if (!std::getline(in, line) || !(std::istringstream(line) >> n_fingerprint >> n_payload >> sum))
      throw UsageError("--restart = " + path + ": damaged checkpoint (header)");
    std::string stored(n_fingerprint, '\0'), payload(n_payload, '\0');
    if (!in.read(stored.data(), static_cast<std::streamsize>(n_fingerprint)) ||
        !in.read(payload.data(), static_cast<std::streamsize>(n_payload)) || checksum(payload) != sum)
      throw UsageError("--restart = " + path + ": damaged checkpoint (truncated or altered)");
    if (stored != fingerprint)
      throw UsageError("--restart = " + path +
                       ": written for another case, command or build (the effective parameters, the "
                       "subcommand and the build must be those of the run it continues)");
    return payload;
  }
} // namespace pdamp
