#include "design/report/SvgDocument.h"

#include <cmath>
#include <cstdio>

namespace plowshare::design::report {
namespace {

std::string px(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", std::isfinite(v) ? v : 0.0);
  std::string s = b;
  if (s.size() > 2 && s.compare(s.size() - 2, 2, ".0") == 0) s.resize(s.size() - 2);
  if (s == "-0") s = "0";
  return s;
}

std::string points_attribute(const std::vector<SvgPoint>& points) {
  std::string s;
  for (const auto& p : points) {
    if (!s.empty()) s += ' ';
    s += px(p.x) + ',' + px(p.y);
  }
  return s;
}

}  // namespace

std::string escape_xml(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

SvgDocument::SvgDocument(double width_px, double height_px, const std::string& title)
    : width_px_(width_px), height_px_(height_px), title_(title) {}

void SvgDocument::line(SvgPoint a, SvgPoint b, const std::string& stroke, double width_px,
                       const std::string& dash) {
  body_ << "<line x1=\"" << px(a.x) << "\" y1=\"" << px(a.y) << "\" x2=\"" << px(b.x) << "\" y2=\"" << px(b.y)
        << "\" stroke=\"" << stroke << "\" stroke-width=\"" << px(width_px) << '"';
  if (!dash.empty()) body_ << " stroke-dasharray=\"" << dash << '"';
  body_ << "/>\n";
}

void SvgDocument::polyline(const std::vector<SvgPoint>& points, const std::string& stroke, double width_px,
                           double opacity) {
  if (points.size() < 2) return;
  body_ << "<polyline fill=\"none\" stroke=\"" << stroke << "\" stroke-width=\"" << px(width_px) << '"';
  if (opacity < 1.0) body_ << " stroke-opacity=\"" << opacity << '"';
  body_ << " stroke-linejoin=\"round\" points=\"" << points_attribute(points) << "\"/>\n";
}

void SvgDocument::polygon(const std::vector<SvgPoint>& points, const std::string& fill) {
  body_ << "<polygon fill=\"" << fill << "\" stroke=\"" << fill << "\" stroke-width=\"0.3\" points=\""
        << points_attribute(points) << "\"/>\n";
}

void SvgDocument::rect(double x, double y, double width, double height, const std::string& fill,
                       const std::string& stroke) {
  body_ << "<rect x=\"" << px(x) << "\" y=\"" << px(y) << "\" width=\"" << px(width) << "\" height=\""
        << px(height) << "\" fill=\"" << fill << '"';
  if (stroke != "none") body_ << " stroke=\"" << stroke << '"';
  body_ << "/>\n";
}

void SvgDocument::circle(SvgPoint centre, double radius_px, const std::string& fill, const std::string& stroke) {
  body_ << "<circle cx=\"" << px(centre.x) << "\" cy=\"" << px(centre.y) << "\" r=\"" << px(radius_px)
        << "\" fill=\"" << fill << '"';
  if (stroke != "none") body_ << " stroke=\"" << stroke << '"';
  body_ << "/>\n";
}

void SvgDocument::text(SvgPoint at, const std::string& text, const std::string& anchor, double size_px,
                       double rotate_deg, const std::string& fill) {
  body_ << "<text x=\"" << px(at.x) << "\" y=\"" << px(at.y) << "\" font-size=\"" << px(size_px)
        << "\" text-anchor=\"" << anchor << "\" fill=\"" << fill << '"';
  if (rotate_deg != 0.0)
    body_ << " transform=\"rotate(" << px(rotate_deg) << ' ' << px(at.x) << ' ' << px(at.y) << ")\"";
  body_ << '>' << escape_xml(text) << "</text>\n";
}

void SvgDocument::begin_group(const std::string& tooltip) {
  body_ << "<g>";
  if (!tooltip.empty()) body_ << "<title>" << escape_xml(tooltip) << "</title>";
  body_ << '\n';
}

void SvgDocument::end_group() { body_ << "</g>\n"; }

std::string SvgDocument::str() const {
  std::ostringstream s;
  s << "<svg width=\"" << px(width_px_) << "\" height=\"" << px(height_px_)
    << "\" viewBox=\"0 0 " << px(width_px_) << ' ' << px(height_px_)
    << "\" role=\"img\" font-family=\"sans-serif\"><title>" << escape_xml(title_) << "</title>\n"
    << body_.str() << "</svg>\n";
  return s.str();
}

}  // namespace plowshare::design::report
