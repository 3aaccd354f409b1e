#include "charts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace raykit_audit {

namespace {

constexpr int largest_bin_exponent = 20;

const std::string& colour_of(const std::string& key) {
  static const std::map<std::string, std::string> colours{
      {"float", "#e07b39"},      {"double", "#3a6ea5"},      {"naive", "#d62728"},
      {"stable", "#1f77b4"},     {"exact", "#2ca02c"},       {"grid", "#dddddd"}};
  static const std::string fallback = "#777777";
  const auto found = colours.find(key);
  return found == colours.end() ? fallback : found->second;
}

std::string percent(double rate) {
  char buffer[32];
  if (rate == 0) return "0";
  std::snprintf(buffer, sizeof buffer, rate >= 0.01 ? "%.1f%%" : "%.2g%%", 100 * rate);
  return buffer;
}

std::vector<std::string> methods_of(const std::vector<FamilyResult>& results, const std::string& primitive) {
  return distinct(
      results, [](const FamilyResult& r) { return r.method; },
      [&](const FamilyResult& r) { return r.primitive == primitive; });
}

// White (0) through yellow to red (1) on a log scale from 1e-5.
std::string heat(double rate) {
  if (rate == 0) return "#f4f9f4";
  const double s = std::clamp((std::log10(rate) + 5) / 5, 0.0, 1.0);
  const int g = static_cast<int>(230 - 200 * s), b = static_cast<int>(150 - 130 * s);
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "#f0%02x%02x", g, b);
  return buffer;
}

}  // namespace

std::size_t t_error_bin(double ulp) {
  if (ulp == 0) return 0;
  if (!(ulp <= std::ldexp(1.0, largest_bin_exponent))) return t_error_bin_count() - 1;
  // (2^(k-1), 2^k] is bin k + 2 for k >= -1; everything at or below 1/2 is bin 1
  const int k = static_cast<int>(std::ceil(std::log2(ulp)));
  return static_cast<std::size_t>(std::max(k, -1) + 2);
}
std::size_t t_error_bin_count() { return largest_bin_exponent + 3; }
std::string t_error_bin_label(std::size_t bin) {
  if (bin == 0) return "0";
  if (bin == 1) return "1/2";
  if (bin + 1 == t_error_bin_count()) return ">2^" + std::to_string(largest_bin_exponent);
  const int k = static_cast<int>(bin) - 2;
  return k <= 10 ? std::to_string(1 << k) : "2^" + std::to_string(k);
}

Svg t_error_histograms(const std::string& primitive, const std::vector<FamilyResult>& results) {
  const std::vector<std::string> methods = methods_of(results, primitive);
  const std::vector<std::string> precisions{"float", "double"};
  const double panel_width = 420, panel_height = 200, left = 60, top = 50;
  const std::size_t columns = std::min<std::size_t>(2, std::max<std::size_t>(1, methods.size()));
  const std::size_t rows = (methods.size() + columns - 1) / columns;
  Svg svg(left + columns * (panel_width + 40), top + rows * (panel_height + 70) + 20);
  svg.text(left, 22, "t error against the oracle's correctly rounded t, " + primitive +
                         "s (all families pooled; share of hits compared)", 14);
  for (std::size_t p = 0; p < precisions.size(); ++p) {
    svg.rect(left + 560 + 80 * double(p), 30, 12, 12, colour_of(precisions[p]));
    svg.text(left + 576 + 80 * double(p), 41, precisions[p], 12);
  }
  const std::size_t bins = t_error_bin_count();
  const double decades = 6;  // y from 1e-6 to 1
  for (std::size_t m = 0; m < methods.size(); ++m) {
    const double x0 = left + double(m % columns) * (panel_width + 40), y0 = top + double(m / columns) * (panel_height + 70);
    svg.text(x0 + panel_width / 2, y0 + 8, methods[m], 13, "middle");
    const double base = y0 + 15 + panel_height;
    for (int d = 0; d <= decades; ++d) {
      const double y = base - panel_height * d / decades;
      svg.line(x0, y, x0 + panel_width, y, colour_of("grid"));
      svg.text(x0 - 4, y + 4, d == decades ? "1" : "1e-" + std::to_string(int(decades) - d), 9, "end");
    }
    const double bin_width = panel_width / double(bins);
    for (std::size_t p = 0; p < precisions.size(); ++p) {
      std::vector<std::size_t> counts(bins, 0);
      std::size_t total = 0;
      for (const FamilyResult& r : results) {
        if (r.primitive != primitive || r.method != methods[m] || r.precision != precisions[p]) continue;
        for (const double e : r.t_errors) ++counts[t_error_bin(e)];
        total += r.t_errors.size();
      }
      for (std::size_t b = 0; b < bins; ++b) {
        if (counts[b] == 0) continue;
        const double share = double(counts[b]) / double(total);
        const double height = panel_height * std::max(0.0, std::log10(share) + decades) / decades;
        svg.rect(x0 + bin_width * (double(b) + 0.1 + 0.4 * double(p)), base - height, bin_width * 0.4, height,
                 colour_of(precisions[p]),
                 precisions[p] + ", " + t_error_bin_label(b) + " ulp: " + std::to_string(counts[b]) + " of " +
                     std::to_string(total));
      }
    }
    for (std::size_t b = 0; b < bins; b += 2) {
      svg.text(x0 + bin_width * (double(b) + 0.5), base + 13, t_error_bin_label(b), 9, "middle");
    }
    svg.text(x0 + panel_width / 2, base + 28, "ulp (bin upper edge)", 10, "middle");
  }
  return svg;
}

Svg disagreement_heatmap(const std::string& primitive, const std::vector<FamilyResult>& results) {
  const std::vector<std::string> methods = methods_of(results, primitive);
  const std::vector<std::string> precisions{"float", "double"};
  const std::vector<std::string> families = distinct(
      results, [](const FamilyResult& r) { return r.family; },
      [&](const FamilyResult& r) { return r.primitive == primitive; });
  const double left = 170, top = 80, cell_width = 82, cell_height = 24;
  const std::size_t columns = methods.size() * precisions.size();
  Svg svg(left + cell_width * double(columns) + 20, top + cell_height * double(families.size()) + 40);
  svg.text(10, 22, "Disagreement rate with the CGAL oracle (hit/miss), " + primitive + " families", 14);
  for (std::size_t m = 0; m < methods.size(); ++m) {
    svg.text(left + cell_width * (double(m) * 2 + 1), top - 28, methods[m], 12, "middle");
    for (std::size_t p = 0; p < precisions.size(); ++p) {
      svg.text(left + cell_width * (double(m * 2 + p) + 0.5), top - 8, precisions[p], 10, "middle");
    }
  }
  for (std::size_t f = 0; f < families.size(); ++f) {
    const double y = top + cell_height * double(f);
    svg.text(left - 8, y + cell_height * 0.65, families[f], 11, "end");
    for (std::size_t m = 0; m < methods.size(); ++m) {
      for (std::size_t p = 0; p < precisions.size(); ++p) {
        const double x = left + cell_width * double(m * 2 + p);
        const auto row = std::find_if(results.begin(), results.end(), [&](const FamilyResult& r) {
          return r.family == families[f] && r.method == methods[m] && r.precision == precisions[p];
        });
        if (row == results.end() || row->cases == 0) {
          svg.rect(x + 1, y + 1, cell_width - 2, cell_height - 2, "#eeeeee");
          continue;
        }
        const double rate = double(row->disagreements) / double(row->cases);
        svg.rect(x + 1, y + 1, cell_width - 2, cell_height - 2, heat(rate),
                 std::to_string(row->disagreements) + " of " + std::to_string(row->cases));
        svg.text(x + cell_width / 2, y + cell_height * 0.65, percent(rate), 10, "middle");
      }
    }
  }
  svg.text(10, top + cell_height * double(families.size()) + 25,
           "exact_half_open: disagreement = a miss of an interior crossing, or a hit the closed triangle does not have",
           10);
  return svg;
}

Svg sphere_sweep_chart(const std::vector<SweepResult>& results) {
  const std::vector<std::string> precisions{"float", "double"};
  const std::vector<std::string> methods{"naive", "stable", "exact"};
  const double panel_width = 420, panel_height = 240, left = 60, top = 75, gap = 70;
  Svg svg(left + 2 * (panel_width + gap), top + panel_height + 60);
  svg.text(left, 22, "Far/small sphere: rays swept across the silhouette (closest approach 0.5 r .. 1.5 r)", 14);
  svg.text(left, 40, "misclassified (hit/miss differs from the CGAL oracle) against distance / radius", 12);
  double largest = 0;
  for (const SweepResult& r : results) largest = std::max(largest, r.cases ? double(r.wrong) / double(r.cases) : 0.0);
  const int y_steps = std::max(1, static_cast<int>(std::ceil(largest * 10 - 1e-9)));  // 10% each
  const double y_max = y_steps / 10.0;
  for (std::size_t p = 0; p < precisions.size(); ++p) {
    const double x0 = left + double(p) * (panel_width + gap), base = top + panel_height;
    const double last_decade = precisions[p] == "float" ? 7 : 14;
    svg.text(x0 + panel_width / 2, top - 6, precisions[p], 13, "middle");
    for (int d = 1; d <= int(last_decade); ++d) {
      const double x = x0 + panel_width * (d - 1) / (last_decade - 1);
      svg.line(x, top, x, base, colour_of("grid"));
      svg.text(x, base + 14, "1e" + std::to_string(d), 9, "middle");
    }
    for (int k = 0; k <= y_steps; ++k) {
      const double y = base - panel_height * k / y_steps;
      svg.line(x0, y, x0 + panel_width, y, colour_of("grid"));
      svg.text(x0 - 4, y + 4, percent(k / 10.0), 9, "end");
    }
    svg.text(x0 + panel_width / 2, base + 30, "distance / radius", 11, "middle");
    // exact first and widest, so the fast methods' lines stay visible where all are at 0
    for (std::size_t m = methods.size(); m-- > 0;) {
      std::vector<std::pair<double, double>> points;
      for (const SweepResult& r : results) {
        if (r.precision != precisions[p] || r.method != methods[m] || r.cases == 0) continue;
        const double x = x0 + panel_width * (std::log10(r.ratio) - 1) / (last_decade - 1);
        const double y = base - panel_height * (double(r.wrong) / double(r.cases)) / y_max;
        points.push_back({x, y});
      }
      svg.polyline(points, colour_of(methods[m]), methods[m] == "exact" ? 4 : 1.8);
      for (const auto& [x, y] : points) svg.circle(x, y, 2.2, colour_of(methods[m]));
      svg.rect(x0 + 10 + 80 * double(m), top + 8, 12, 12, colour_of(methods[m]));
      svg.text(x0 + 26 + 80 * double(m), top + 19, methods[m], 11);
    }
  }
  return svg;
}

}  // namespace raykit_audit
