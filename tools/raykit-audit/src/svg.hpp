// A minimal SVG document written as text: the few shapes the audit's charts draw.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace raykit_audit {

class Svg {
 public:
  Svg(double width, double height);

  // colours are SVG colour strings ("#1f77b4", "none"); a non-empty title becomes a tooltip
  void rect(double x, double y, double width, double height, const std::string& fill,
            const std::string& title = "");
  void line(double x1, double y1, double x2, double y2, const std::string& stroke, double stroke_width = 1);
  void polyline(const std::vector<std::pair<double, double>>& points, const std::string& stroke,
                double stroke_width = 1.5);
  void circle(double x, double y, double radius, const std::string& fill);
  // anchor: "start", "middle" or "end"; rotation in degrees about (x, y)
  void text(double x, double y, const std::string& content, double size = 12, const std::string& anchor = "start",
            double rotation = 0);

  std::string document() const;
  // Throws std::runtime_error "<path>: cannot write SVG" when the file cannot be written.
  void save(const std::string& path) const;

 private:
  double width_, height_;
  std::string body_;
};

}  // namespace raykit_audit
