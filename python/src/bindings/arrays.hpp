// raykit Python bindings — numpy arrays as raykit values, without copying.
//
// The Python layer (src/raykit/__init__.py) validates and converts every argument (shape, dtype,
// finiteness, C order) and hands over C-contiguous arrays of the mesh's scalar type; these
// views read them in place. Arguments are declared noconvert, so nanobind never copies behind
// the Python layer's back. A row count of 1 broadcasts (one origin or one direction for many
// rays), as numpy does; the views re-check the counts so that a direct call of the private
// module cannot read out of bounds.
#pragma once

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "raykit/ray.hpp"
#include "raykit/vec.hpp"

namespace raykit_python {

namespace nb = nanobind;

template <class T>
using InRows = nb::ndarray<const T, nb::shape<-1, 3>, nb::c_contig, nb::device::cpu>;
template <class T>
using InValues = nb::ndarray<const T, nb::shape<-1>, nb::c_contig, nb::device::cpu>;
// A mesh's triangles: three vertex indices a row.
using InFaces = nb::ndarray<const std::uint32_t, nb::shape<-1, 3>, nb::c_contig, nb::device::cpu>;
template <class T>
using OutRows = nb::ndarray<T, nb::shape<-1, 3>, nb::c_contig, nb::device::cpu>;
template <class T>
using OutValues = nb::ndarray<T, nb::shape<-1>, nb::c_contig, nb::device::cpu>;
template <class T>
using NumpyRows = nb::ndarray<nb::numpy, T, nb::shape<-1, 3>>;
template <class T>
using NumpyValues = nb::ndarray<nb::numpy, T, nb::shape<-1>>;

// The batch size of arrays with these row counts under numpy's broadcasting (each count is the
// batch size or 1); std::invalid_argument (ValueError) otherwise.
inline std::size_t broadcast_count(std::initializer_list<std::size_t> rows) {
  std::size_t count = 1;
  for (const std::size_t r : rows) {
    if (r == 1 || r == count) continue;
    if (count != 1) throw std::invalid_argument("raykit: array lengths do not broadcast");
    count = r;
  }
  return count;
}

// Element i of a broadcast array: the same element for every i when it has one row.
template <class T>
struct Vec3Rows {
  const T* data;
  std::size_t stride;  // 0 (one row, broadcast) or 3
  [[nodiscard]] raykit::Vec3<T> operator[](std::size_t i) const {
    const T* row = data + i * stride;
    return {row[0], row[1], row[2]};
  }
};
template <class T>
struct ScalarValues {
  const T* data;
  std::size_t stride;  // 0 or 1
  [[nodiscard]] T operator[](std::size_t i) const { return data[i * stride]; }
};

template <class T>
Vec3Rows<T> rows_of(const InRows<T>& array, std::size_t count) {
  if (array.shape(0) != 1 && array.shape(0) != count) throw std::invalid_argument("raykit: row count mismatch");
  return {array.data(), array.shape(0) == 1 ? std::size_t{0} : std::size_t{3}};
}
template <class T>
ScalarValues<T> values_of(const InValues<T>& array, std::size_t count) {
  if (array.shape(0) != 1 && array.shape(0) != count) throw std::invalid_argument("raykit: value count mismatch");
  return {array.data(), array.shape(0) == 1 ? std::size_t{0} : std::size_t{1}};
}

// A batch of rays as numpy arrays: origins and directions (k or 1 rows of 3), tmin and tmax
// (k or 1 values). Holds the arrays, so the views stay valid as long as it lives.
template <class T>
class RayArrays {
 public:
  RayArrays(InRows<T> origins, InRows<T> directions, InValues<T> tmin, InValues<T> tmax)
      : arrays_{std::move(origins), std::move(directions)},
        bounds_{std::move(tmin), std::move(tmax)},
        count_(broadcast_count({arrays_[0].shape(0), arrays_[1].shape(0), bounds_[0].shape(0), bounds_[1].shape(0)})),
        origins_(rows_of(arrays_[0], count_)),
        directions_(rows_of(arrays_[1], count_)),
        tmin_(values_of(bounds_[0], count_)),
        tmax_(values_of(bounds_[1], count_)) {}

  [[nodiscard]] std::size_t count() const noexcept { return count_; }
  [[nodiscard]] raykit::Ray<T> operator[](std::size_t i) const { return {origins_[i], directions_[i], tmin_[i], tmax_[i]}; }

 private:
  std::array<InRows<T>, 2> arrays_;    // origins, directions
  std::array<InValues<T>, 2> bounds_;  // tmin, tmax
  std::size_t count_;
  Vec3Rows<T> origins_, directions_;
  ScalarValues<T> tmin_, tmax_;
};

// An output array must hold exactly one entry (row) per ray.
template <class Array>
void require_length(const Array& out, std::size_t count, const char* name) {
  if (out.shape(0) != count) {
    throw std::invalid_argument(std::string("raykit: output array ") + name + " has the wrong length");
  }
}

// body(i) for every i in [0, count), on all cores (TBB), with the GIL released: the bodies
// touch no Python object, only the arrays the caller keeps alive for the call.
template <class Body>
void parallel_for_each(std::size_t count, const Body& body) {
  nb::gil_scoped_release unlocked;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count), [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t i = range.begin(); i != range.end(); ++i) body(i);
  });
}

// New numpy arrays owning values (moved, not copied): 1-d, or (n, 3) rows of a flat vector.
template <class Array, class V>
Array owning_array(std::vector<V>&& values, std::initializer_list<std::size_t> shape) {
  auto* owned = new std::vector<V>(std::move(values));
  nb::capsule owner(owned, [](void* pointer) noexcept { delete static_cast<std::vector<V>*>(pointer); });
  return Array(owned->data(), shape, owner);
}
template <class V>
NumpyValues<V> to_numpy(std::vector<V>&& values) {
  const std::size_t count = values.size();
  return owning_array<NumpyValues<V>>(std::move(values), {count});
}
template <class V>
NumpyRows<V> to_numpy_rows(std::vector<V>&& values) {
  const std::size_t rows = values.size() / 3;
  return owning_array<NumpyRows<V>>(std::move(values), {rows, 3});
}

}  // namespace raykit_python
