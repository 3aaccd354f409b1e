// The measurements of an audit run, as plain records: what the tables and charts are made of.
#pragma once

#include <algorithm>
#include <cstddef>
#include <string>
#include <type_traits>
#include <vector>

namespace raykit_audit {

// One method on one family in one precision, against the oracle.
struct FamilyResult {
  std::string primitive;  // "triangle", "sphere", "plane", "polygon"
  std::string family;     // "triangle/edge", ...
  std::string method;     // "moller_trumbore", ...
  std::string precision;  // "float", "double"
  bool exact = false;     // an exact method: zero disagreements expected
  std::size_t cases = 0;
  std::size_t disagreements = 0;  // hit/miss differs from the oracle (exact_half_open: its rule)
  // |t - oracle t| in ulp of the precision where both hit a point off the primitive's plane
  std::vector<double> t_errors;
};

// One method on one closed mesh in one precision: rays aimed exactly at shared edges, vertices
// and interiors from points inside and outside (tests/support/closed_meshes.hpp).
struct ClosedMeshResult {
  std::string mesh;
  std::string primitive;  // "triangle", or "polygon" (each triangle as a 3-vertex polygon)
  std::string method;
  std::string precision;
  bool exact = false;
  std::size_t rays = 0;
  std::size_t inside_rays = 0;
  std::size_t leaks = 0;          // rays from an interior point that hit no face
  std::size_t parity_errors = 0;  // crossing count's parity differs from inside/outside
};

// The far/small sphere sweep: one method at one distance/radius ratio.
struct SweepResult {
  std::string method;
  std::string precision;
  double ratio = 0;
  std::size_t cases = 0;
  std::size_t wrong = 0;  // hit/miss differs from the oracle
};

// The leak map's counts (the image itself is written to a file).
struct LeakMapResult {
  std::string mesh;
  std::string path;
  std::size_t width = 0, height = 0;
  std::size_t rays = 0;            // rays aimed at edge points and vertices
  std::size_t moller_leaks = 0;    // ... that Möller–Trumbore lets through (hits no triangle)
  std::size_t exact_leaks = 0;     // ... that exact lets through
  std::size_t leaking_pixels = 0;  // pixels with at least one Möller–Trumbore leak
};

// The distinct key_of(row) of the rows for which keep(row) holds, in first-seen order: the rows
// and columns of a table or chart.
template <class Row, class KeyOf, class Keep>
auto distinct(const std::vector<Row>& rows, KeyOf key_of, Keep keep) {
  std::vector<std::decay_t<decltype(key_of(rows.front()))>> keys;
  for (const Row& row : rows) {
    if (!keep(row)) continue;
    auto key = key_of(row);
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(std::move(key));
  }
  return keys;
}

}  // namespace raykit_audit
