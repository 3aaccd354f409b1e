// PLY (Stanford polygon file), ASCII and binary (little- and big-endian): the header's
// elements and properties, then each element's records in header order. Read: the "vertex"
// element's x, y, z and the "face" element's vertex_indices (or vertex_index) list; every other
// property and element is stepped over by its type.
#include <cmath>
#include <cstring>
#include <string>

#include "mesh_file.hpp"

namespace raykit::mesh_file {

namespace {

enum class Scalar { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

std::optional<Scalar> scalar_named(std::string_view name) {
  static constexpr std::pair<std::string_view, Scalar> names[] = {
      {"char", Scalar::int8},     {"int8", Scalar::int8},     {"uchar", Scalar::uint8},
      {"uint8", Scalar::uint8},   {"short", Scalar::int16},   {"int16", Scalar::int16},
      {"ushort", Scalar::uint16}, {"uint16", Scalar::uint16}, {"int", Scalar::int32},
      {"int32", Scalar::int32},   {"uint", Scalar::uint32},   {"uint32", Scalar::uint32},
      {"float", Scalar::float32}, {"float32", Scalar::float32}, {"double", Scalar::float64},
      {"float64", Scalar::float64}};
  for (const auto& [spelling, scalar] : names) {
    if (name == spelling) return scalar;
  }
  return std::nullopt;
}

std::size_t size_of(Scalar scalar) {
  switch (scalar) {
    case Scalar::int8: case Scalar::uint8: return 1;
    case Scalar::int16: case Scalar::uint16: return 2;
    case Scalar::int32: case Scalar::uint32: case Scalar::float32: return 4;
    case Scalar::float64: return 8;
  }
  return 0;
}

bool is_integral(Scalar scalar) { return scalar != Scalar::float32 && scalar != Scalar::float64; }

struct Property {
  std::string name;
  Scalar type;                        // the item type of a list
  std::optional<Scalar> count_type;   // set for a list
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
};

enum class Encoding { ascii, little_endian, big_endian };

struct Header {
  Encoding encoding = Encoding::ascii;
  std::vector<Element> elements;
  std::size_t body = 0;          // offset of the first record
  std::size_t body_line = 0;     // its line (ASCII)
};

Header read_header(const std::string& path, std::string_view bytes) {
  Header header;
  std::size_t position = 0, line_number = 0;
  bool have_format = false;
  for (;;) {
    const std::size_t end = bytes.find('\n', position);
    if (end == std::string_view::npos) fail(path, "the PLY header has no end_header line");
    std::string_view line = bytes.substr(position, end - position);
    position = end + 1;
    ++line_number;
    const std::vector<std::string_view> tokens = tokens_of(line);
    const auto problem = [&](const std::string& what) {
      fail(path, "line " + std::to_string(line_number) + ": " + what);
    };
    if (line_number == 1) {
      if (tokens.size() != 1 || tokens[0] != "ply") problem("not a PLY file (the first line is not \"ply\")");
      continue;
    }
    if (tokens.empty() || tokens[0] == "comment" || tokens[0] == "obj_info") continue;
    if (tokens[0] == "end_header") break;
    if (tokens[0] == "format") {
      if (tokens.size() != 3 || tokens[2] != "1.0") problem("expected \"format <encoding> 1.0\"");
      if (tokens[1] == "ascii") {
        header.encoding = Encoding::ascii;
      } else if (tokens[1] == "binary_little_endian") {
        header.encoding = Encoding::little_endian;
      } else if (tokens[1] == "binary_big_endian") {
        header.encoding = Encoding::big_endian;
      } else {
        problem("unknown PLY encoding " + quoted(tokens[1]));
      }
      have_format = true;
    } else if (tokens[0] == "element") {
      const std::optional<std::int64_t> count = tokens.size() == 3 ? parse_integer(tokens[2]) : std::nullopt;
      if (!count || *count < 0) problem("expected \"element <name> <count>\"");
      header.elements.push_back({std::string(tokens[1]), static_cast<std::uint64_t>(*count), {}});
    } else if (tokens[0] == "property") {
      if (header.elements.empty()) problem("a property before any element");
      Property property;
      if (tokens.size() == 5 && tokens[1] == "list") {
        const std::optional<Scalar> count_type = scalar_named(tokens[2]);
        const std::optional<Scalar> item_type = scalar_named(tokens[3]);
        if (!count_type || !is_integral(*count_type) || !item_type) {
          problem("unknown or unusable list types " + quoted(tokens[2]) + " " + quoted(tokens[3]));
        }
        property = {std::string(tokens[4]), *item_type, count_type};
      } else if (tokens.size() == 3) {
        const std::optional<Scalar> type = scalar_named(tokens[1]);
        if (!type) problem("unknown property type " + quoted(tokens[1]));
        property = {std::string(tokens[2]), *type, std::nullopt};
      } else {
        problem("expected \"property <type> <name>\" or \"property list <type> <type> <name>\"");
      }
      header.elements.back().properties.push_back(property);
    } else {
      problem("unknown PLY header line " + quoted(line));
    }
  }
  if (!have_format) fail(path, "the PLY header has no format line");
  header.body = position;
  header.body_line = line_number + 1;
  return header;
}

// The body's values one after another: the tokens of an ASCII body, or the typed values of a
// binary one. Each value is returned as a double, which holds every PLY scalar exactly.
class Values {
 public:
  Values(const std::string& path, std::string_view bytes, const Header& header)
      : path_(path), bytes_(bytes), encoding_(header.encoding), position_(header.body),
        line_(header.body_line) {}

  // `where` describes the record, for the message when the file ends in it.
  double next(Scalar type, const std::string& where) {
    if (encoding_ == Encoding::ascii) return next_token(type, where);
    const std::size_t size = size_of(type);
    if (bytes_.size() - position_ < size) fail(path_, "the file ends in " + where);
    unsigned char raw[8];
    std::memcpy(raw, bytes_.data() + position_, size);
    position_ += size;
    if ((encoding_ == Encoding::big_endian) == host_is_little_endian()) {
      for (std::size_t i = 0; i < size / 2; ++i) std::swap(raw[i], raw[size - 1 - i]);
    }
    return decoded(type, raw);
  }

 private:
  static bool host_is_little_endian() {
    const std::uint16_t one = 1;
    unsigned char first;
    std::memcpy(&first, &one, 1);
    return first == 1;
  }

  template <class Stored>
  static double as_double(const unsigned char* raw) {
    Stored value;
    std::memcpy(&value, raw, sizeof value);
    return static_cast<double>(value);
  }

  static double decoded(Scalar type, const unsigned char* raw) {
    switch (type) {
      case Scalar::int8: return as_double<std::int8_t>(raw);
      case Scalar::uint8: return as_double<std::uint8_t>(raw);
      case Scalar::int16: return as_double<std::int16_t>(raw);
      case Scalar::uint16: return as_double<std::uint16_t>(raw);
      case Scalar::int32: return as_double<std::int32_t>(raw);
      case Scalar::uint32: return as_double<std::uint32_t>(raw);
      case Scalar::float32: return as_double<float>(raw);
      case Scalar::float64: return as_double<double>(raw);
    }
    return 0;
  }

  double next_token(Scalar type, const std::string& where) {
    constexpr std::string_view space = " \t\r\f\v\n";
    while (position_ < bytes_.size() && space.find(bytes_[position_]) != std::string_view::npos) {
      if (bytes_[position_] == '\n') ++line_;
      ++position_;
    }
    if (position_ == bytes_.size()) fail(path_, "the file ends in " + where);
    std::size_t end = bytes_.find_first_of(space, position_);
    if (end == std::string_view::npos) end = bytes_.size();
    const std::string_view token = bytes_.substr(position_, end - position_);
    position_ = end;
    std::optional<double> value;
    if (!is_integral(type)) {
      value = parse_number(token);
    } else if (const std::optional<std::int64_t> integer = parse_integer(token)) {
      value = static_cast<double>(*integer);
    }
    if (!value) {
      fail(path_, "line " + std::to_string(line_) + ": " + quoted(token) + " in " + where +
                      " is not " + (is_integral(type) ? "an integer" : "a number"));
    }
    // A float property holds a float, whatever digits the writer printed: the number rounded to
    // double as strtod does, then to float (the double mesh then holds that float exactly).
    return type == Scalar::float32 ? static_cast<double>(static_cast<float>(*value)) : *value;
  }

  const std::string& path_;
  std::string_view bytes_;
  Encoding encoding_;
  std::size_t position_, line_;
};

std::optional<std::size_t> property_index(const Element& element, std::string_view name, bool list) {
  for (std::size_t i = 0; i < element.properties.size(); ++i) {
    if (element.properties[i].name == name && element.properties[i].count_type.has_value() == list) {
      return i;
    }
  }
  return std::nullopt;
}

// The fewest bytes a record of the element takes: a binary record its scalars and list lengths,
// an ASCII one a character per value (lists' items come on top of both).
std::uint64_t smallest_record(const Element& element, Encoding encoding) {
  std::uint64_t bytes = 0;
  for (const Property& property : element.properties) {
    bytes += encoding == Encoding::ascii ? 1 : size_of(property.count_type.value_or(property.type));
  }
  return bytes;
}

// Every count the header announces must fit in the bytes after it, before anything loops on
// it (raykit's reader here, OpenMesh's reader after it, which reserves and loops by the counts
// and reads records of no properties without consuming anything).
void check_counts(const std::string& path, const Header& header, std::size_t body_bytes) {
  std::uint64_t remaining = body_bytes;
  for (const Element& element : header.elements) {
    if (element.count == 0) continue;
    const std::string records = std::to_string(element.count) + " records";
    if (element.properties.empty()) {
      fail(path, "the header announces " + records + " of element " + quoted(element.name) +
                     ", which has no properties");
    }
    const std::uint64_t smallest = smallest_record(element, header.encoding);
    if (element.count > remaining / smallest) {
      fail(path, "the file ends in element " + quoted(element.name) + ": the header announces " +
                     records + " of at least " + std::to_string(smallest) + " bytes, and " +
                     std::to_string(remaining) + " bytes follow");
    }
    remaining -= element.count * smallest;
  }
}

}  // namespace

MeshRecords read_ply(const std::string& path, std::string_view bytes) {
  const Header header = read_header(path, bytes);
  check_counts(path, header, bytes.size() - header.body);
  Values values(path, bytes, header);
  MeshRecords records;
  bool have_vertices = false, have_faces = false;
  for (const Element& element : header.elements) {
    const bool vertices = element.name == "vertex", faces = element.name == "face";
    std::array<std::size_t, 3> xyz{};  // property indices of x, y, z
    std::size_t indices = 0;           // property index of the faces' vertex list
    if (vertices) {
      for (std::size_t k = 0; k < 3; ++k) {
        const std::optional<std::size_t> index = property_index(element, std::string(1, char('x' + k)), false);
        if (!index) fail(path, "the vertex element has no " + std::string(1, char('x' + k)) + " property");
        xyz[k] = *index;
      }
      have_vertices = true;
    }
    if (faces) {
      std::optional<std::size_t> index = property_index(element, "vertex_indices", true);
      if (!index) index = property_index(element, "vertex_index", true);
      if (!index) fail(path, "the face element has no vertex_indices list");
      indices = *index;
      have_faces = true;
    }
    if (element.properties.empty()) continue;  // (and none of its records, by check_counts)
    for (std::uint64_t i = 0; i < element.count; ++i) {
      const auto where = [&] { return cut(element.name) + " " + std::to_string(i) + " of " + std::to_string(element.count); };
      std::array<double, 3> position{};
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const Property& property = element.properties[p];
        if (!property.count_type) {
          const double value = values.next(property.type, where());
          for (std::size_t k = 0; k < 3; ++k) {
            if (vertices && p == xyz[k]) position[k] = value;
          }
          continue;
        }
        const double signed_length = values.next(*property.count_type, where());
        if (signed_length < 0) fail(path, where() + ": a negative list length");
        // A float-typed length beyond 2^62 (or NaN) has no integer to convert to: no file holds it.
        if (!(signed_length < 0x1p62)) fail(path, where() + ": a list length beyond any file");
        const auto length = static_cast<std::uint64_t>(signed_length);
        if (faces && p == indices && length < 3) {
          fail(path, "face " + std::to_string(i) + ": a face needs at least three vertices");
        }
        for (std::uint64_t item = 0; item < length; ++item) {
          const double value = values.next(property.type, where());
          if (faces && p == indices) {
            // A float-typed index beyond 2^62 is no index either (and has no int64 to convert to).
            if (!(value >= 0) || value != std::floor(value) || value >= 0x1p62) {
              fail(path, "face " + std::to_string(i) + ": vertex index " + std::to_string(value) + " is not an index");
            }
            records.corners.push_back(static_cast<std::int64_t>(value));
          }
        }
      }
      if (vertices) {
        for (const double coordinate : position) {
          if (!std::isfinite(coordinate)) fail(path, "vertex " + std::to_string(i) + ": a vertex coordinate is not finite");
        }
        records.positions.push_back({position[0], position[1], position[2]});
      }
      if (faces) records.end_face();
    }
  }
  if (!have_vertices) fail(path, "the PLY header declares no vertex element");
  if (!have_faces) fail(path, "the PLY header declares no face element (a point cloud)");
  return records;
}

}  // namespace raykit::mesh_file
