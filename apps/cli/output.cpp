#include "apps/cli/output.h"

#include "kernel/rational.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <optional>
#include <thread>

#include "apps/cli/args.h"

extern char** environ;

namespace fineplan::cli {
namespace {

namespace fs = std::filesystem;

long long now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// What the watching thread needs: the temporaries to remove, the child
// program to end, the deadline. Writes and the commit hold the mutex, so a
// signal or the deadline never sees half of one.
struct Watch {
  std::mutex m;
  std::vector<std::string> temps;
  pid_t child = 0;
  bool committed = false;
  std::atomic<bool> disarmed{false};
  std::atomic<long long> deadline{0};  // steady clock ns; 0: none
  std::string timeout_text;
  std::string activity = "starting";
  std::atomic<std::size_t> done{0}, total{0};
};
Watch& watch() {
  static Watch* w = new Watch;  // never destroyed: the watching thread outlives main
  return *w;
}

void say(const std::string& text) {
  std::size_t off = 0;
  while (off < text.size()) {
    ssize_t n = ::write(2, text.data() + off, text.size() - off);
    if (n <= 0) break;
    off += static_cast<std::size_t>(n);
  }
}

// With the mutex held.
void abort_locked(Watch& w) {
  if (w.child > 0) {
    ::kill(w.child, SIGKILL);
    ::waitpid(w.child, nullptr, 0);
    w.child = 0;
  }
  for (const std::string& p : w.temps) {
    std::error_code ec;
    fs::remove_all(p, ec);
  }
  w.temps.clear();
}

void watcher(sigset_t set) {
  Watch& w = watch();
  for (;;) {
    timespec tick{0, 50'000'000};
    const int sig = ::sigtimedwait(&set, nullptr, &tick);
    if (sig > 0) {
      std::lock_guard<std::mutex> lock(w.m);
      const bool changed = w.committed;
      abort_locked(w);
      say(std::string("fineplan: stopped by ") +
          (sig == SIGINT    ? "SIGINT"
           : sig == SIGTERM ? "SIGTERM"
                            : "SIGHUP") +
          (changed ? "\n" : "; no output file was changed\n"));
      ::_exit(128 + sig);
    }
    const long long d = w.deadline.load();
    if (d == 0 || w.disarmed || now_ns() < d) continue;
    std::lock_guard<std::mutex> lock(w.m);
    if (w.disarmed) continue;
    abort_locked(w);
    std::string what = w.activity;
    if (w.total > 0)
      what += " (" + std::to_string(w.done.load()) + " of " + std::to_string(w.total.load()) + ")";
    say("fineplan: --timeout " + w.timeout_text + " s passed while " + what +
        "; stopped, no output file was changed\n");
    ::_exit(4);
  }
}

fs::path through_links(const std::string& given) {
  fs::path p = given;
  for (int i = 0; i < 40; ++i) {
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(p, ec))) return p;
    fs::path t = fs::read_symlink(p, ec);
    if (ec) return p;
    p = t.is_absolute() ? t : p.parent_path() / t;
  }
  throw UsageError("'" + given + "': too many levels of symbolic links");
}

void check_folder(const fs::path& target, const std::string& given, const char* option) {
  fs::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw UsageError(std::string(option) + " '" + given + "': the folder '" + dir.string() +
                     "' does not exist; create it first (nothing was written)");
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw UsageError(std::string(option) + " '" + given + "': the folder '" + dir.string() +
                     "' is not writable (nothing was written)");
}

// Writes the whole content or throws UsageError naming `name`.
void write_whole(const std::string& path, const std::string& content, const std::string& name,
                 int flags = O_CREAT | O_TRUNC) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC | flags, 0666);
  if (fd < 0) throw UsageError("cannot write '" + name + "': " + std::strerror(errno));
  std::size_t off = 0;
  while (off < content.size()) {
    const ssize_t n = ::write(fd, content.data() + off, content.size() - off);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int e = errno;
      ::close(fd);
      throw UsageError("cannot write '" + name + "': " + std::strerror(e) +
                       "; the old file is left as it was");
    }
    off += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0)
    throw UsageError("cannot write '" + name + "': " + std::strerror(errno) +
                     "; the old file is left as it was");
}

}  // namespace

void install_signal_handling() {
  ::signal(SIGXFSZ, SIG_IGN);
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  watch();
  std::thread(watcher, set).detach();
}

void set_activity(std::string what) {
  Watch& w = watch();
  std::lock_guard<std::mutex> lock(w.m);
  w.activity = std::move(what);
  w.done = 0;
  w.total = 0;
}

void TimeoutArg::declare(CLI::App& sub) {
  sub.add_option("--timeout", seconds,
                 "stop after S seconds: exit status 4, no output file changed");
}

void TimeoutArg::arm() const {
  if (seconds.empty()) return;
  // Read exactly like every number of fineplan; only the deadline is a double.
  const auto exact = parse_input_number(seconds);
  const double s = exact ? exact->get_d() : 0.0;
  if (!exact || *exact <= 0 || !std::isfinite(s))
    throw UsageError("--timeout '" + seconds +
                     "' is not a positive number of seconds; write e.g. 60 or 0.5");
  Watch& w = watch();
  {
    std::lock_guard<std::mutex> lock(w.m);
    w.timeout_text = seconds;
  }
  w.deadline = now_ns() + static_cast<long long>(s * 1e9);
}

void print_line(const std::string& line) {
  Watch& w = watch();
  std::lock_guard<std::mutex> lock(w.m);
  std::cout << line << "\n" << std::flush;
}

void print_result(const std::string& text) {
  Watch& w = watch();
  std::lock_guard<std::mutex> lock(w.m);
  w.disarmed = true;
  std::cout << text << std::flush;
}

struct OutputPlan::Out {
  std::string given;  // as on the command line
  fs::path target;    // through symbolic links
  std::string temp;
  bool dir = false, device = false, written = false;
  std::string device_content;
  std::optional<fs::perms> mode;  // of the file replaced
};

OutputPlan::OutputPlan() = default;

OutputPlan::~OutputPlan() {
  if (committed_) return;
  Watch& w = watch();
  std::lock_guard<std::mutex> lock(w.m);
  abort_locked(w);
}

void OutputPlan::file(const std::string& path, const char* option) {
  if (path.empty()) return;
  auto o = std::make_unique<Out>();
  o->given = path;
  o->target = through_links(path);
  std::error_code ec;
  const fs::file_status st = fs::status(o->target, ec);
  if (fs::is_directory(st))
    throw UsageError(std::string(option) + " '" + path +
                     "' is a directory; name a file (nothing was written)");
  check_folder(o->target, path, option);
  if (fs::exists(st) && !fs::is_regular_file(st)) o->device = true;  // /dev/stdout, a FIFO
  if (fs::is_regular_file(st)) o->mode = st.permissions();
  for (const auto& other : outs_)
    if (fs::weakly_canonical(other->target, ec) == fs::weakly_canonical(o->target, ec))
      throw UsageError(std::string(option) + " '" + path + "' is also the output '" + other->given +
                       "'; name different files");
  o->temp = o->target.string() + ".tmp-fineplan-" + std::to_string(::getpid());
  outs_.push_back(std::move(o));
}

void OutputPlan::directory(const std::string& path, const char* option) {
  if (path.empty()) return;
  auto o = std::make_unique<Out>();
  o->given = path;
  o->dir = true;
  o->target = through_links(path);
  std::error_code ec;
  if (fs::exists(o->target, ec) && !fs::is_directory(o->target, ec))
    throw UsageError(std::string(option) + " '" + path +
                     "' is a file, not a directory; name a directory (nothing was written)");
  check_folder(o->target, path, option);
  o->temp = o->target.string() + ".tmp-fineplan-" + std::to_string(::getpid());
  outs_.push_back(std::move(o));
}

OutputPlan::Out& OutputPlan::find(const std::string& path) {
  for (auto& o : outs_)
    if (o->given == path) return *o;
  throw std::logic_error("output '" + path + "' was not declared");
}

void OutputPlan::put(const std::string& path, const std::string& content) {
  Out& o = find(path);
  if (o.device) {
    o.device_content = content;
    o.written = true;
    return;
  }
  Watch& w = watch();
  std::lock_guard<std::mutex> lock(w.m);
  w.temps.push_back(o.temp);
  write_whole(o.temp, content, o.given);
  std::error_code ec;
  if (o.mode) fs::permissions(o.temp, *o.mode, ec);
  o.written = true;
}

void OutputPlan::put_into(const std::string& dir,
                          const std::vector<std::pair<std::string, std::string>>& files) {
  Out& o = find(dir);
  Watch& w = watch();
  {
    std::lock_guard<std::mutex> lock(w.m);
    w.temps.push_back(o.temp);
    std::error_code ec;
    fs::remove_all(o.temp, ec);
    if (!fs::create_directory(o.temp, ec))
      throw UsageError("cannot create the directory '" + dir + "': " + ec.message());
  }
  for (const auto& [name, content] : files) {
    std::lock_guard<std::mutex> lock(w.m);
    write_whole((fs::path(o.temp) / name).string(), content, (fs::path(dir) / name).string());
  }
  o.written = true;
}

std::string OutputPlan::temporary(const std::string& path) {
  Out& o = find(path);
  if (o.device) return o.target.string();
  Watch& w = watch();
  std::lock_guard<std::mutex> lock(w.m);
  w.temps.push_back(o.temp);
  o.written = true;
  return o.temp;
}

void OutputPlan::drop(const std::string& path) {
  Out& o = find(path);
  std::error_code ec;
  fs::remove(o.temp, ec);
  o.written = false;
}

void OutputPlan::commit() {
  Watch& w = watch();
  std::lock_guard<std::mutex> lock(w.m);
  w.disarmed = true;
  for (auto& o : outs_) {
    if (!o->written) continue;
    if (o->device) {
      write_whole(o->target.string(), o->device_content, o->given, 0);
      continue;
    }
    if (o->dir && fs::is_directory(o->target)) {
      // Swapped in one step; the old directory then goes.
      if (::renameat2(AT_FDCWD, o->temp.c_str(), AT_FDCWD, o->target.c_str(), RENAME_EXCHANGE) !=
          0) {
        const std::string old =
            o->target.string() + ".tmp-fineplan-old-" + std::to_string(::getpid());
        w.temps.push_back(old);
        fs::rename(o->target, old);
        fs::rename(o->temp, o->target);
        fs::remove_all(old);
        continue;
      }
      fs::remove_all(o->temp);
      continue;
    }
    fs::rename(o->temp, o->target);
  }
  w.temps.clear();
  w.committed = true;
  committed_ = true;
}

int run_program(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGXFSZ}) sigaddset(&defaults, s);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  Watch& w = watch();
  pid_t pid = 0;
  {
    std::lock_guard<std::mutex> lock(w.m);
    const int rc = posix_spawnp(&pid, argv[0], nullptr, &attr, argv.data(), environ);
    posix_spawnattr_destroy(&attr);
    if (rc != 0) return -1;
    w.child = pid;
  }
  int status = 0;
  const pid_t got = ::waitpid(pid, &status, 0);
  {
    std::lock_guard<std::mutex> lock(w.m);
    w.child = 0;
  }
  if (got < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

Progress::Progress(std::string what)
    : what_(std::move(what)),
      tty_(isatty(2) != 0),
      start_(std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
                 .count()) {}

Progress::~Progress() {
  if (shown_ && tty_) std::cerr << "\n";
}

double Progress::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
             .count() -
         start_;
}

void Progress::count(std::size_t done, std::size_t total) {
  watch().done = done;
  watch().total = total;
}

void Progress::operator()(std::size_t done, std::size_t total) {
  count(done, total);
  const double s = elapsed();
  if (s < 1.0 || (!tty_ && s - last_ < 5.0 && done < total)) return;
  last_ = s;
  shown_ = true;
  const int width = 30;
  const int filled = total ? static_cast<int>(width * done / total) : width;
  // The estimate of what is left: the mean time of a step so far, times the
  // steps left (event slices cost more than cell slices, so it is rough).
  char left[48] = "";
  if (done > 0 && done < total)
    std::snprintf(left, sizeof left, ", about %.0f s left",
                  s * static_cast<double>(total - done) / static_cast<double>(done));
  char line[200];
  std::snprintf(line, sizeof line, "%s [%s%s] %zu/%zu %.1f s%s   ", what_.c_str(),
                std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(), done,
                total, s, left);
  std::cerr << (tty_ ? "\r" : "") << line << (tty_ ? "" : "\n") << std::flush;
}

}  // namespace fineplan::cli
