#include "report.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace raykit::cast {

namespace {

std::string format(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

}  // namespace

double RunReport::rays_per_second() const noexcept {
  return seconds > 0 ? static_cast<double>(rays()) / seconds : 0;
}

std::string summary(const RunReport& report) {
  std::string text;
  if (report.compare_kernel) {
    const CompareCounts& c = report.compare;
    text += "raykit-cast: compare " + std::string(kernel_name(report.kernel)) + " vs " +
            kernel_name(*report.compare_kernel) + ": " + std::to_string(c.differ) + " of " +
            std::to_string(c.pixels) + " pixels differ (hit/miss " + std::to_string(c.hit_miss) +
            ", primitive " + std::to_string(c.primitive) + "); difference image " +
            report.diff_output + "\n";
  }
  if (report.arbitrate) {
    const ArbitrateCounts& a = *report.arbitrate;
    text += "raykit-cast: arbitrate (exact oracle) over the differing pixels: " +
            std::string(kernel_name(report.kernel)) + " right " + std::to_string(a.first_right) +
            ", " + kernel_name(*report.compare_kernel) + " right " +
            std::to_string(a.second_right) + ", both right " + std::to_string(a.both_right) +
            ", both wrong " + std::to_string(a.both_wrong) + "\n";
  }
  text += "raykit-cast: " + std::to_string(report.triangles) + " triangles, " +
          std::to_string(report.size.width) + "x" + std::to_string(report.size.height) + " " +
          kernel_name(report.kernel) + "/" + precision_name(report.precision) + ", " +
          std::to_string(report.threads) + " threads: " + std::to_string(report.rays()) +
          " rays (" + std::to_string(report.counts.eye_rays) + " eye, " +
          std::to_string(report.counts.shadow_rays) + " shadow) in " +
          format("%.3f", report.seconds) + " s, " +
          format("%.2f", report.rays_per_second() / 1e6) + " Mrays/s -> " + report.output + "\n";
  return text;
}

void write_stats(const std::string& path, const RunReport& report) {
  nlohmann::ordered_json stats{{"triangles", report.triangles},
                               {"eye_rays", report.counts.eye_rays},
                               {"eye_hits", report.counts.eye_hits},
                               {"shadow_rays", report.counts.shadow_rays},
                               {"seconds", report.seconds},
                               {"rays_per_second", report.rays_per_second()},
                               {"width", report.size.width},
                               {"height", report.size.height},
                               {"kernel", kernel_name(report.kernel)},
                               {"precision", precision_name(report.precision)},
                               {"threads", report.threads},
                               {"build_seconds", report.build_seconds}};
  if (report.compare_kernel) {
    stats["compare"] = {{"kernel", kernel_name(*report.compare_kernel)},
                        {"pixels", report.compare.pixels},
                        {"differ", report.compare.differ},
                        {"hit_miss", report.compare.hit_miss},
                        {"primitive", report.compare.primitive}};
  }
  if (report.arbitrate) {
    stats["arbitrate"] = {{"first_right", report.arbitrate->first_right},
                          {"second_right", report.arbitrate->second_right},
                          {"both_right", report.arbitrate->both_right},
                          {"both_wrong", report.arbitrate->both_wrong}};
  }
  errno = 0;
  std::ofstream out(path, std::ios::trunc);
  out << stats.dump(2) << '\n';
  out.close();
  if (!out) {
    throw std::runtime_error(path + ": cannot write the statistics: " +
                             (errno != 0 ? std::strerror(errno) : "write failed"));
  }
}

}  // namespace raykit::cast
