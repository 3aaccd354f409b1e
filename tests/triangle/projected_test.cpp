// Tests for include/raykit/triangle/projected.hpp (the worked examples, culling and special inputs
// it shares with the other fast methods are in tests/triangle_test.cpp).
#include <catch2/catch.hpp>

#include "triangle/triangle_cases.hpp"

using namespace triangle_cases;

TEMPLATE_TEST_CASE("triangle: projected accuracy on well-conditioned hits", "[accuracy]", float, double) {
  check_accuracy<TestType>(raykit::projected, "projected");
}
