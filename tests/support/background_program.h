// A program a test starts in the background and may kill at a moment it
// chooses from what the program has written (its output, its files), e.g. a
// `lagr course` killed with SIGKILL in the middle of a run. Runs through
// /bin/sh from the source folder, stdout and stderr captured in files of a
// folder the test names.
#pragma once

#include <sys/types.h>

#include <functional>
#include <string>

namespace lagr::test_support {

class BackgroundProgram {
 public:
  // Starts `command` (a shell command line); the shell execs it, so pid() is the program's.
  BackgroundProgram(const std::string& command, const std::string& capture_dir);
  ~BackgroundProgram();  // kills (SIGKILL) and reaps the program if it still runs
  BackgroundProgram(const BackgroundProgram&) = delete;
  BackgroundProgram& operator=(const BackgroundProgram&) = delete;

  // Polls `condition` every 20 ms until it holds (true) or the program exits
  // or timeout_s of wall time pass (false).
  bool WaitUntil(const std::function<bool()>& condition, double timeout_s);
  void Kill(int signal);
  // Waits for the exit; the exit status, or -(signal) when a signal ended it.
  int Wait();
  bool running();

  std::string out() const;  // what it printed so far
  std::string err() const;
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = -1;
  int status_ = 0;
  bool reaped_ = false;
  std::string out_path_, err_path_;
};

}  // namespace lagr::test_support
