// raykit — umbrella header: every core type and intersection routine.
//
// Header-only, C++17, no dependency but the standard library. Each routine is a noexcept free
// function template on float or double returning std::optional<...Hit<T>>; the method is a
// tag argument (raykit::watertight, raykit::stable, ...). See DESIGN.md and the README.
#pragma once

#include "raykit/vec.hpp"
#include "raykit/ray.hpp"
#include "raykit/methods.hpp"
#include "raykit/projection.hpp"
#include "raykit/barycentric.hpp"
#include "raykit/plane.hpp"
#include "raykit/sphere.hpp"
#include "raykit/triangle.hpp"
#include "raykit/polygon.hpp"
#include "raykit/triangle_mesh.hpp"
