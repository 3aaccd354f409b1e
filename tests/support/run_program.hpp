// Test support for the tests that run a tool as a program: runs it through the shell with its
// arguments quoted, stdout and stderr captured together (a crash, death by a signal, fails the
// test), in fresh work folders.
#pragma once

#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace raykit_test {

struct Outcome {
  int status;
  std::string output;  // stdout and stderr together
};

inline std::string shell_quoted(const std::string& argument) {
  std::string quoted = "'";
  for (const char c : argument) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

inline Outcome run_program(const std::string& executable, const std::vector<std::string>& arguments) {
  std::string command = shell_quoted(executable);
  for (const std::string& argument : arguments) command += " " + shell_quoted(argument);
  command += " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::string output;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) output.append(buffer, n);
  const int status = pclose(pipe);
  INFO(command << "\n" << output);
  REQUIRE(WIFEXITED(status));  // never a crash (a signal)
  return {WEXITSTATUS(status), output};
}

// An empty folder base/name (removed and created again), one per test case, so that ctest may
// run the cases in parallel.
inline std::filesystem::path fresh_folder(const std::filesystem::path& base, const std::string& name) {
  const std::filesystem::path folder = base / name;
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

}  // namespace raykit_test
