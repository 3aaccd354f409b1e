#include "selection.hpp"

#include <algorithm>
#include <stdexcept>

namespace raykit_audit {

namespace {

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

void check_names(const std::vector<std::string>& chosen, const std::vector<std::string>& known,
                 const char* what) {
  for (const std::string& name : chosen) {
    if (!contains(known, name)) {
      throw std::invalid_argument(std::string("unknown ") + what + " \"" + name + "\"; known: " + joined(known));
    }
  }
}

}  // namespace

const std::vector<std::string>& known_family_ids() {
  static const std::vector<std::string> ids{
      "triangle/generic", "triangle/edge",     "triangle/vertex",   "triangle/coplanar", "triangle/parallel",
      "triangle/bounds",  "triangle/extreme",  "triangle/degenerate", "sphere/generic",  "sphere/grazing",
      "sphere/far",       "sphere/bounds",     "sphere/extreme",    "plane/generic",     "plane/parallel",
      "plane/bounds",     "plane/extreme",     "polygon/generic",   "polygon/edges",     "polygon/coplanar",
      "polygon/degenerate"};
  return ids;
}

const std::vector<std::string>& known_primitives() {
  static const std::vector<std::string> primitives{"triangle", "sphere", "plane", "polygon"};
  return primitives;
}

const std::vector<std::string>& known_methods() {
  static const std::vector<std::string> methods{"moller_trumbore", "watertight", "projected", "exact",
                                                "exact_half_open", "naive",      "stable",    "triangulated"};
  return methods;
}

bool Selection::wants_family(const std::string& primitive, const std::string& family_id) const {
  return families.empty() || contains(families, primitive) || contains(families, family_id);
}
bool Selection::wants_method(const std::string& method) const { return methods.empty() || contains(methods, method); }
bool Selection::wants_precision(const std::string& precision) const {
  return precisions.empty() || contains(precisions, precision);
}

void validate(const Selection& selection) {
  std::vector<std::string> family_names = known_family_ids();
  family_names.insert(family_names.end(), known_primitives().begin(), known_primitives().end());
  check_names(selection.families, family_names, "family");
  check_names(selection.methods, known_methods(), "method");
  check_names(selection.precisions, {"float", "double"}, "precision");
}

}  // namespace raykit_audit
