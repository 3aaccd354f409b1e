// What one audit run covers: the families, methods and precisions chosen on the command line.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace raykit_audit {

// Each of the four lists is empty (everything) or the names chosen; names are checked against
// the known ones by validate().
struct Selection {
  std::vector<std::string> families;    // family ids ("triangle/edge") or primitives ("sphere")
  std::vector<std::string> methods;     // method names ("moller_trumbore", "exact", ...)
  std::vector<std::string> precisions;  // "float", "double"
  std::uint64_t seed = 20240611;

  bool wants_family(const std::string& primitive, const std::string& family_id) const;
  bool wants_method(const std::string& method) const;
  bool wants_precision(const std::string& precision) const;
};

// Every family id, primitive, method and precision name the audit knows.
const std::vector<std::string>& known_family_ids();
const std::vector<std::string>& known_primitives();
const std::vector<std::string>& known_methods();

// Throws std::invalid_argument naming the first unknown name and listing the known ones.
void validate(const Selection& selection);

}  // namespace raykit_audit
