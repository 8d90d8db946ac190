#include "tests/support/background_program.h"

#include <cerrno>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include "tests/support/program_run.h"

namespace lagr::test_support {
BackgroundProgram::BackgroundProgram(const std::string& command, const std::string& capture_dir) {
  std::filesystem::create_directories(capture_dir);
  out_path_ = capture_dir + "/stdout.txt";
  err_path_ = capture_dir + "/stderr.txt";
  const std::string line =
      "cd '" + SourceDir() + "' && exec " + command + " >'" + out_path_ + "' 2>'" + err_path_ + "'";
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    ::execl("/bin/sh", "sh", "-c", line.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
}

BackgroundProgram::~BackgroundProgram() {
  if (!reaped_) {
    ::kill(pid_, SIGKILL);
    Wait();
  }
}

bool BackgroundProgram::running() {
  if (reaped_) return false;
  if (::waitpid(pid_, &status_, WNOHANG) == pid_) reaped_ = true;
  return !reaped_;
}

bool BackgroundProgram::WaitUntil(const std::function<bool()>& condition, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    if (condition()) return true;
    if (!running()) return condition();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

void BackgroundProgram::Kill(int signal) {
  if (!reaped_) ::kill(pid_, signal);
}

int BackgroundProgram::Wait() {
  if (!reaped_) {
    while (::waitpid(pid_, &status_, 0) < 0 && errno == EINTR) {
    }
    reaped_ = true;
  }
  if (WIFEXITED(status_)) return WEXITSTATUS(status_);
  return WIFSIGNALED(status_) ? -WTERMSIG(status_) : -1000;
}

std::string BackgroundProgram::out() const { return ReadFileIfThere(out_path_); }
std::string BackgroundProgram::err() const { return ReadFileIfThere(err_path_); }

}  // namespace lagr::test_support
