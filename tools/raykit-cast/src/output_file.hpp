// raykit-cast — output files written whole or not at all.
#pragma once

#include <functional>
#include <string>

namespace raykit::cast {

// Ends the process on SIGINT, SIGTERM or SIGHUP as the signal's default action does, after
// removing the temporary file write_whole is writing, if any. Call once, before the first write.
void remove_partial_output_on_signals();

// Calls write(temporary) for a temporary path in path's folder, then renames it to path, so
// that path is the complete file or what it was before (an interrupted or failed write, an
// exception from `write`, removes the temporary file). Throws std::runtime_error naming path
// when the rename fails.
void write_whole(const std::string& path, const std::function<void(const std::string&)>& write);

}  // namespace raykit::cast
