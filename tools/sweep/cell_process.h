// CellProcess: one child process (a cell's `lagr course`), started with its
// stdout and stderr in files, polled without blocking so that one thread can
// keep several running and time each out. The destructor kills and reaps a
// child still running, so an exception never leaves one behind.
#pragma once

#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace lagr::tools {

struct ProcessExit {
  int exit_status = -1;  // when it exited by itself
  int signal = 0;        // when a signal ended it
  bool ok() const { return signal == 0 && exit_status == 0; }
};

class CellProcess {
 public:
  // Starts `program args...` (argv[0] = program); throws std::runtime_error if it cannot.
  CellProcess(const std::string& program, const std::vector<std::string>& args, const std::string& stdout_path,
              const std::string& stderr_path);
  ~CellProcess();
  CellProcess(const CellProcess&) = delete;
  CellProcess& operator=(const CellProcess&) = delete;

  // The exit, once the child has ended (then always the same); nullopt while it runs.
  std::optional<ProcessExit> Poll();
  // SIGKILL; Poll() then reports the signal.
  void Kill();
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = -1;
  std::optional<ProcessExit> exit_;
};

// This program's own executable (/proc/self/exe, resolved).
std::string SelfExecutable();

}  // namespace lagr::tools
