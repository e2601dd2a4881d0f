// report.html: one self-contained page per run (or study) that puts the plots beside the
// metrics and the resolved scenario. Images are linked relatively (plots/...), so the run
// directory can be moved or served as it is.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace swarmmap::report {

struct ReportImage {
  std::string file;  ///< relative to the report
  std::string caption;
};

struct HtmlReport {
  std::string title;
  std::string subtitle;
  /// Run-level key figures (shown first as a table): name -> value text.
  std::vector<std::pair<std::string, std::string>> summary;
  /// metrics.json; its "robots" list becomes a table with one column per robot.
  nlohmann::json metrics;
  std::vector<ReportImage> images;
  /// Free-form sections of preformatted text (the resolved scenario, warnings).
  std::vector<std::pair<std::string, std::string>> text_sections;
};

/// Renders the page as HTML text.
std::string render_html(const HtmlReport& report);
/// Writes it atomically.
void write_html_report(const std::string& path, const HtmlReport& report);
/// HTML-escapes text (&, <, >, ", ').
std::string html_escape(const std::string& s);

}  // namespace swarmmap::report
