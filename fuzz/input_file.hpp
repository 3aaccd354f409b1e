// Shared by the fuzz targets of file readers (which take a path): the input written to a file
// of the given name in a directory of this process's own, in /dev/shm when there is one (a RAM
// file system: a few microseconds per input), removed at exit.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include <unistd.h>

namespace raykit_fuzz {

class InputDirectory {
 public:
  InputDirectory() {
    std::error_code error;
    const std::filesystem::path base = std::filesystem::is_directory("/dev/shm", error)
                                           ? std::filesystem::path("/dev/shm")
                                           : std::filesystem::temp_directory_path();
    directory_ = base / ("raykit-fuzz-" + std::to_string(getpid()));
    std::filesystem::create_directories(directory_);
  }
  ~InputDirectory() {
    std::error_code error;
    std::filesystem::remove_all(directory_, error);
  }
  InputDirectory(const InputDirectory&) = delete;
  InputDirectory& operator=(const InputDirectory&) = delete;

  // The bytes as the file `name` of the directory; its path.
  std::string write(const std::string& name, const std::uint8_t* data, std::size_t size) const {
    const std::string path = (directory_ / name).string();
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    file.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    file.close();
    if (!file) {
      std::fprintf(stderr, "raykit fuzz: cannot write %s\n", path.c_str());
      std::abort();
    }
    return path;
  }

 private:
  std::filesystem::path directory_;
};

// One per process: a static's destructor runs at exit (libFuzzer's -runs, the replay program).
inline const InputDirectory& input_directory() {
  static const InputDirectory directory;
  return directory;
}

}  // namespace raykit_fuzz
