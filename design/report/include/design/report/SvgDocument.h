#pragma once
// A small writer of inline SVG: the shapes the report's plots are made of, with coordinates
// rounded to a tenth of a pixel and every text escaped.
#include <sstream>
#include <string>
#include <vector>

namespace plowshare::design::report {

struct SvgPoint {
  double x = 0.0;
  double y = 0.0;
};

// Text for HTML and SVG content and attribute values.
std::string escape_xml(const std::string& text);

class SvgDocument {
 public:
  SvgDocument(double width_px, double height_px, const std::string& title);

  void line(SvgPoint a, SvgPoint b, const std::string& stroke, double width_px = 1.0,
            const std::string& dash = "");
  void polyline(const std::vector<SvgPoint>& points, const std::string& stroke, double width_px,
                double opacity = 1.0);
  void polygon(const std::vector<SvgPoint>& points, const std::string& fill);
  void rect(double x, double y, double width, double height, const std::string& fill,
            const std::string& stroke = "none");
  void circle(SvgPoint centre, double radius_px, const std::string& fill, const std::string& stroke = "none");
  // anchor: "start", "middle" or "end"; rotate_deg turns the text about its anchor point.
  void text(SvgPoint at, const std::string& text, const std::string& anchor = "start", double size_px = 12.0,
            double rotate_deg = 0.0, const std::string& fill = "#222");
  // A tooltip for the next shapes: a <title> inside a group, closed by end_group().
  void begin_group(const std::string& tooltip = "");
  void end_group();

  std::string str() const;

 private:
  double width_px_, height_px_;
  std::string title_;
  std::ostringstream body_;
};

}  // namespace plowshare::design::report
