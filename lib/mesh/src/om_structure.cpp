// The chunk structure of an OM file, checked before OpenMesh's OM reader sees it.
//
// Why: Debian builds OpenMesh with assertions, and the OM reader (OpenMesh 9, _OMReader_::
// read_binary_*_chunk) asserts on a chunk header it does not expect (a vertex position of
// dimension other than 3, for one), aborting the process; it also loops over the header's
// element counts without checking for the end of the file, and skips unknown chunks by a size
// it computes from bits it has not checked. So every chunk is walked here exactly as the reader
// walks it, and a file is passed on only when each chunk is one the reader handles as written:
//
//   file     "OM", mesh type T/Q/P, version byte, then uint32 vertex, face and edge counts
//   chunk    a uint16 header (bit 1 named, bits 2-4 entity, 5-8 type, 9 signed, 10 float,
//            11-13 dimension - 1, 14-15 size code), the name (uint8 length, bytes) if named,
//            then the data for every element of the entity
//   data     positions and normals: 3-D float or double; texture coordinates: 2-D float;
//            colours: 3 bytes; status: uint32; topology: integers of the size code
//            (1, 2, 4 or 8 bytes), per vertex a halfedge, per face a halfedge (version 2.0
//            on) or its vertex list, per edge six (next, target and face of both halfedges);
//            custom properties: (version 2.2 on) a type name, then a uint32 byte count
//   sentinel entity 7 ends the file (or the end of the bytes does)
//
// Everything is little-endian, as OpenMesh writes it. The element counts must fit in the
// file (one byte per element at least), which bounds every loop of the reader.
#include <string>

#include "om_structure.hpp"

namespace raykit::mesh_file {

namespace {

class Cursor {
 public:
  Cursor(const std::string& path, std::string_view bytes) : path_(path), bytes_(bytes) {}

  [[nodiscard]] bool at_end() const noexcept { return position_ == bytes_.size(); }
  void skip(std::uint64_t count) {
    if (count > bytes_.size() - position_) fail(path_, "the OM file is truncated");
    position_ += static_cast<std::size_t>(count);
  }
  std::uint64_t unsigned_integer(std::size_t size) {  // little-endian
    const std::size_t start = position_;
    skip(size);
    std::uint64_t value = 0;
    for (std::size_t i = size; i-- > 0;) {
      value = value << 8 | static_cast<unsigned char>(bytes_[start + i]);
    }
    return value;
  }
  std::string name() {
    const std::size_t length = static_cast<std::size_t>(unsigned_integer(1));
    const std::size_t start = position_;
    skip(length);
    return std::string(bytes_.substr(start, length));
  }

 private:
  const std::string& path_;
  std::string_view bytes_;
  std::size_t position_ = 0;
};

enum Entity { vertex = 0, mesh = 1, face = 2, edge = 4, halfedge = 6, sentinel = 7 };
enum Type { position = 0, normal = 1, texcoord = 2, status = 3, colour = 4, custom = 6, topology = 7 };

struct ChunkHeader {
  bool named;
  unsigned entity, type, is_float, dimensions, size_code;
};

ChunkHeader chunk_header(std::uint64_t bits) {
  return {(bits >> 1 & 1) != 0, unsigned(bits >> 2 & 7), unsigned(bits >> 5 & 15),
          unsigned(bits >> 10 & 1), unsigned(bits >> 11 & 7) + 1, unsigned(bits >> 14 & 3)};
}

}  // namespace

void check_om_structure(const std::string& path, std::string_view bytes) {
  Cursor in(path, bytes);
  if (bytes.size() < 16 || bytes.substr(0, 2) != "OM") fail(path, "not an OM file (no \"OM\" header)");
  in.skip(2);
  const char mesh_type = static_cast<char>(in.unsigned_integer(1));
  if (mesh_type != 'T' && mesh_type != 'Q' && mesh_type != 'P') {
    fail(path, "not an OM file (unknown mesh type)");
  }
  const auto version = static_cast<unsigned>(in.unsigned_integer(1));
  const std::uint64_t vertices = in.unsigned_integer(4), faces = in.unsigned_integer(4),
                      edges = in.unsigned_integer(4);
  if (vertices > bytes.size() || faces > bytes.size() || edges > bytes.size()) {
    fail(path, "the OM header counts more elements than the file can hold");
  }
  const auto corrupt = [&](const std::string& what) { fail(path, "corrupt OM file: " + what); };

  std::string last_name;
  while (!in.at_end()) {
    const ChunkHeader chunk = chunk_header(in.unsigned_integer(2));
    if (chunk.named) last_name = in.name();
    if (chunk.entity == sentinel) break;
    std::uint64_t count = 0;
    switch (chunk.entity) {
      case vertex: count = vertices; break;
      case face: count = faces; break;
      case edge: count = edges; break;
      case halfedge: count = 2 * edges; break;
      case mesh: count = 1; break;
      default: corrupt("a chunk of unknown entity " + std::to_string(chunk.entity));
    }
    const std::size_t integer_size = std::size_t{1} << chunk.size_code;
    const auto require = [&](bool shape, const char* what) {
      if (!shape) corrupt(std::string("a ") + what + " chunk of an unexpected shape");
    };
    if (chunk.type == custom) {
      // OpenMesh restores a custom chunk into the mesh's property of that name (the last one
      // named, in this file or an earlier one), and asserts if the sizes then disagree; the
      // names of OpenMesh's own properties ("v:points", "f:status", ...) are refused.
      if (last_name.size() >= 2 && last_name[1] == ':') {
        corrupt("a custom property named \"" + last_name + "\", as one of OpenMesh's own");
      }
      if (version > 0x41) static_cast<void>(in.name());  // the property's type name (OM 2.2)
      in.skip(in.unsigned_integer(4));
      continue;
    }
    const bool elements = chunk.entity == vertex || chunk.entity == face;
    if ((chunk.type == position && chunk.entity == vertex) || (chunk.type == normal && elements)) {
      require(chunk.dimensions == 3 && chunk.size_code <= 1, "position or normal");
      in.skip(count * 3 * (chunk.size_code == 0 ? 4 : 8));
    } else if (chunk.type == texcoord && (chunk.entity == vertex || chunk.entity == halfedge)) {
      require(chunk.dimensions == 2 && chunk.is_float && chunk.size_code == 0, "texture coordinate");
      in.skip(count * 8);
    } else if (chunk.type == colour && elements) {
      require(chunk.dimensions == 3 && !chunk.is_float && chunk.size_code == 0, "colour");
      in.skip(count * 3);
    } else if (chunk.type == status && chunk.entity != mesh) {
      require(chunk.dimensions == 1 && !chunk.is_float && chunk.size_code == 2, "status");
      in.skip(count * 4);
    } else if (chunk.type == topology && chunk.entity == vertex) {
      in.skip(count * integer_size);
    } else if (chunk.type == topology && chunk.entity == face) {
      if (version >= 0x40) {
        in.skip(count * integer_size);
      } else {
        for (std::uint64_t f = 0; f < count; ++f) {
          const std::uint64_t corners =
              mesh_type == 'T' ? 3 : mesh_type == 'Q' ? 4 : in.unsigned_integer(2);
          in.skip(corners * integer_size);
        }
      }
    } else if (chunk.type == topology && chunk.entity == halfedge) {
      in.skip(edges * 6 * integer_size);
    } else {
      corrupt("a chunk of type " + std::to_string(chunk.type) + " for entity " +
              std::to_string(chunk.entity) + " (not one OpenMesh reads)");
    }
  }
}

}  // namespace raykit::mesh_file
