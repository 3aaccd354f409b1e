// Test support: a small, strict reader of triangle meshes in OFF (Object File Format) for the
// [watertight] suite. lib/mesh (issue "scene") brings the real loader; this one reads exactly
//
//   OFF
//   <vertices> <faces> <edges>
//   x y z                      (one line per vertex, three finite numbers)
//   3 i j k                    (one line per face, triangles only, 0-based indices)
//
// with '#' comments and blank lines allowed anywhere, and throws std::runtime_error naming the
// file, the line and the problem on anything else (a polygon face, a colour after a face, a
// missing or extra number, an index out of range, trailing data).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace raykit_test {

struct OffMesh {
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

inline OffMesh read_off(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error(path + ": cannot open");
  std::size_t line_number = 0;
  const auto fail = [&](const std::string& problem) {
    throw std::runtime_error(path + ":" + std::to_string(line_number) + ": " + problem);
  };
  // The next line with content, comments removed; false at the end of the file.
  std::string line;
  const auto next_line = [&]() {
    while (std::getline(file, line)) {
      ++line_number;
      const std::size_t hash = line.find('#');
      if (hash != std::string::npos) line.erase(hash);
      if (line.find_first_not_of(" \t\r") != std::string::npos) return true;
    }
    return false;
  };
  // Reads exactly `count` numbers from the current line.
  const auto numbers = [&](std::size_t count, const char* what) {
    std::istringstream in(line);
    std::vector<double> values;
    std::string token;
    while (in >> token) {
      std::size_t used = 0;
      double value = 0;
      try {
        value = std::stod(token, &used);
      } catch (const std::exception&) {
        fail(std::string(what) + ": not a number: \"" + token + "\"");
      }
      if (used != token.size()) fail(std::string(what) + ": not a number: \"" + token + "\"");
      values.push_back(value);
    }
    if (values.size() != count) {
      fail(std::string(what) + ": expected " + std::to_string(count) + " numbers, found " +
           std::to_string(values.size()));
    }
    return values;
  };
  const auto count_value = [&](double x, const char* what) {
    if (!(x >= 0) || x != std::floor(x) || x > 1e8) fail(std::string(what) + " is not a valid count");
    return static_cast<std::size_t>(x);
  };

  if (!next_line()) fail("empty file");
  {
    std::istringstream in(line);
    std::string keyword, rest;
    in >> keyword;
    if (keyword != "OFF" || (in >> rest)) fail("expected the header \"OFF\"");
  }
  if (!next_line()) fail("missing the counts line");
  const std::vector<double> counts = numbers(3, "counts");
  const std::size_t vertex_count = count_value(counts[0], "vertex count");
  const std::size_t face_count = count_value(counts[1], "face count");
  if (vertex_count == 0 || face_count == 0) fail("no vertices or no faces");
  // Each vertex and face takes a line of at least 2 bytes (a character and the newline, the
  // last one's optional): counts the rest of the file cannot hold are refused before the
  // vectors are reserved by them (raykit-audit reads the OFF files it is given).
  const std::streamoff counts_end = file.tellg();
  file.seekg(0, std::ios::end);
  const std::streamoff file_end = file.tellg();
  file.seekg(counts_end);
  const auto rest = static_cast<std::size_t>(counts_end >= 0 && file_end >= counts_end ? file_end - counts_end : 0);
  if (vertex_count + face_count > (rest + 1) / 2) {
    fail("the counts announce " + std::to_string(vertex_count) + " vertices and " +
         std::to_string(face_count) + " faces, a line each, and " + std::to_string(rest) +
         " bytes follow (at least 2 bytes a line)");
  }

  OffMesh mesh;
  mesh.vertices.reserve(vertex_count);
  for (std::size_t i = 0; i < vertex_count; ++i) {
    if (!next_line()) fail("file ends after " + std::to_string(i) + " of " + std::to_string(vertex_count) + " vertices");
    const std::vector<double> xyz = numbers(3, "vertex");
    for (const double x : xyz) {
      if (!std::isfinite(x)) fail("vertex coordinate is not finite");
    }
    mesh.vertices.push_back({xyz[0], xyz[1], xyz[2]});
  }
  mesh.triangles.reserve(face_count);
  for (std::size_t i = 0; i < face_count; ++i) {
    if (!next_line()) fail("file ends after " + std::to_string(i) + " of " + std::to_string(face_count) + " faces");
    std::istringstream in(line);
    std::size_t corners = 0;
    if (!(in >> corners)) fail("face: missing the corner count");
    if (corners != 3) fail("face with " + std::to_string(corners) + " corners: only triangles are read");
    const std::vector<double> face = numbers(4, "triangle (3 and three indices)");
    std::array<std::uint32_t, 3> triangle{};
    for (int k = 0; k < 3; ++k) {
      triangle[k] = static_cast<std::uint32_t>(count_value(face[k + 1], "vertex index"));
      if (triangle[k] >= vertex_count) fail("vertex index " + std::to_string(triangle[k]) + " out of range");
    }
    mesh.triangles.push_back(triangle);
  }
  if (next_line()) fail("unexpected data after the last face");
  return mesh;
}

// Closed and edge-manifold with a consistent orientation: every directed edge (i, j) of every
// triangle appears exactly once, and so does its reverse (j, i) — each edge is shared by
// exactly two triangles that traverse it in opposite directions. Returns "" or the problem.
inline std::string closedness_problem(const std::vector<std::array<std::uint32_t, 3>>& triangles) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& t : triangles) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t i = t[k], j = t[(k + 1) % 3];
      if (i == j) return "a triangle repeats vertex " + std::to_string(i);
      if (++directed[{i, j}] > 1) {
        return "directed edge " + std::to_string(i) + "->" + std::to_string(j) + " used twice";
      }
    }
  }
  for (const auto& [edge, uses] : directed) {
    if (directed.count({edge.second, edge.first}) == 0) {
      return "edge " + std::to_string(edge.first) + "-" + std::to_string(edge.second) +
             " has one triangle (a boundary)";
    }
  }
  return "";
}

}  // namespace raykit_test
