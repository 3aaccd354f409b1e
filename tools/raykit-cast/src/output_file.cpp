#include "output_file.hpp"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include <unistd.h>

namespace raykit::cast {

namespace {

// The temporary file being written, for the signal handler: a fixed buffer (the handler may
// only call async-signal-safe functions: unlink, signal, raise) and a flag set after it.
char partial_path[4096];
volatile std::sig_atomic_t partial_pending = 0;

extern "C" void remove_partial_and_end(int signal_number) {
  if (partial_pending != 0) unlink(partial_path);
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

// Removes the temporary file when write_whole leaves by an exception.
class PendingFile {
 public:
  explicit PendingFile(const std::string& path) {
    std::snprintf(partial_path, sizeof partial_path, "%s", path.c_str());
    partial_pending = 1;
  }
  ~PendingFile() {
    if (partial_pending != 0) unlink(partial_path);
    partial_pending = 0;
  }
  PendingFile(const PendingFile&) = delete;
  PendingFile& operator=(const PendingFile&) = delete;
  void keep() { partial_pending = 0; }
};

}  // namespace

void remove_partial_output_on_signals() {
  for (const int signal_number : {SIGINT, SIGTERM, SIGHUP}) {
    std::signal(signal_number, remove_partial_and_end);
  }
}

void write_whole(const std::string& path, const std::function<void(const std::string&)>& write) {
  const std::string temporary = path + ".partial-" + std::to_string(getpid());
  if (temporary.size() >= sizeof partial_path) {
    throw std::runtime_error(path + ": cannot write: the path is too long");
  }
  PendingFile pending(temporary);
  write(temporary);
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
  }
  pending.keep();
}

}  // namespace raykit::cast
