// The audit's charts, as SVG documents (svg.hpp): built from the result records alone.
#pragma once

#include <string>
#include <vector>

#include "results.hpp"
#include "svg.hpp"

namespace raykit_audit {

// The t-error bins: exactly 0 ulp, then (0, 1/2], (1/2, 1], (1, 2], ..., (2^19, 2^20], then
// beyond 2^20 (infinite errors included).
std::size_t t_error_bin(double ulp);
std::size_t t_error_bin_count();
std::string t_error_bin_label(std::size_t bin);

// One panel per method of the primitive: the share of compared hits per t-error bin (log
// scale), float and double side by side, every family of the primitive pooled.
Svg t_error_histograms(const std::string& primitive, const std::vector<FamilyResult>& results);

// Rows: the primitive's families; columns: method x precision; each cell the disagreement rate.
Svg disagreement_heatmap(const std::string& primitive, const std::vector<FamilyResult>& results);

// Misclassification rate against distance/radius, one line per method, a panel per precision.
Svg sphere_sweep_chart(const std::vector<SweepResult>& results);

}  // namespace raykit_audit
