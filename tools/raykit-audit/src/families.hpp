// The oracle case families of the test suite (tests/support/oracle_families.hpp, the ones
// tests/oracle_test.cpp and fuzz/ use) run for every selected method and precision, each case
// compared with the CGAL oracle (raykit::oracle).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "results.hpp"
#include "selection.hpp"

namespace raykit_audit {

struct FamilyRun {
  std::vector<FamilyResult> results;
  std::vector<std::string> notes;  // cases not compared, and why (counted per family)
};

// `cases` cases per family and precision, case i of a family built from (seed, family, i) alone,
// as the [oracle] suite builds them.
FamilyRun run_families(const Selection& selection, std::size_t cases);

}  // namespace raykit_audit
