// Outputs written whole or not at all, --timeout, signals and the progress
// bar of the fineplan command line.
//
// An OutputPlan declares every output path before anything is computed and
// checks it then (its folder exists and is writable; a file is not an
// existing directory): a refusal writes nothing. Contents go to temporaries
// beside their targets (`NAME.tmp-fineplan-PID`; an SVG directory is built as
// one) and commit() renames them into place, after everything is computed and
// written; a symbolic link is written through (the link stays, its target is
// replaced). A thrown error, a failed write, SIGINT/SIGTERM or the --timeout
// deadline remove the temporaries and leave the old files untouched.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace CLI {
class App;
}

namespace fineplan::cli {

// Called first in main: blocks SIGINT and SIGTERM in every thread but one
// that waits for them (and for the --timeout deadline), ignores SIGXFSZ (a
// write past `ulimit -f` fails with EFBIG instead of killing the process).
// On a signal: the temporaries are removed, exit 128 + signo; on the
// deadline: removed, a message naming what was running, exit 4.
void install_signal_handling();

// What the run is doing, for the --timeout message ("computing ...").
void set_activity(std::string what);

// --timeout S: arms the deadline S seconds from now (when given).
struct TimeoutArg {
  std::string seconds;
  void declare(CLI::App& sub);
  void arm() const;
};

// Prints a line to standard output whole: a signal or the deadline waits for
// it. result() also disarms the deadline (the answer is complete).
void print_line(const std::string& line);
void print_result(const std::string& text);

class OutputPlan {
 public:
  OutputPlan();
  ~OutputPlan();  // not committed: removes the temporaries
  OutputPlan(const OutputPlan&) = delete;
  OutputPlan& operator=(const OutputPlan&) = delete;

  // Declares an output file or directory (`option` names it in messages:
  // "--json"); UsageError when it cannot be written. Empty paths are skipped.
  void file(const std::string& path, const char* option);
  void directory(const std::string& path, const char* option);
  // Writes the content of a declared file to its temporary now.
  void put(const std::string& path, const std::string& content);
  // Writes each (name, content) into the temporary of a declared directory.
  void put_into(const std::string& dir,
                const std::vector<std::pair<std::string, std::string>>& files);
  // The temporary of a declared file, for a program to write (put() not
  // needed); drop() leaves the old file and removes the temporary.
  std::string temporary(const std::string& path);
  void drop(const std::string& path);
  // Renames every written temporary into place and disarms the deadline.
  void commit();

 private:
  struct Out;
  Out& find(const std::string& path);
  std::vector<std::unique_ptr<Out>> outs_;
  bool committed_ = false;
};

// Runs a program (searched in PATH) with arguments, without a shell; its exit
// status, or -1 when it cannot be started. A signal or the deadline ends it.
int run_program(std::vector<std::string> args);

// A progress bar on standard error for runs longer than a second: redrawn in
// place on a terminal, a line every five seconds otherwise.
class Progress {
 public:
  explicit Progress(std::string what);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  void operator()(std::size_t done, std::size_t total);
  // Counts without a bar (for the --timeout message).
  static void count(std::size_t done, std::size_t total);

 private:
  double elapsed() const;
  std::string what_;
  bool tty_;
  bool shown_ = false;
  double last_ = 0;
  double start_;
};

}  // namespace fineplan::cli
