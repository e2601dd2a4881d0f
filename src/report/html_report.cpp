#include "report/html_report.hpp"

#include <fmt/format.h>

#include <set>

#include "core/atomic_file.hpp"

namespace swarmmap::report {

std::string html_escape(const std::string& s) {
  std::string o;
  o.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      case '\'':
        o += "&#39;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

namespace {
std::string cell_text(const nlohmann::json& v) {
  if (v.is_number_float()) return fmt::format("{:.4g}", v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  if (v.is_array()) {
    // Lists of section entries {section, first_entry_s} read as "1 (0 s), 2 (41 s)".
    std::string out;
    for (const auto& e : v) {
      if (!out.empty()) out += ", ";
      if (e.is_object() && e.contains("section"))
        out += fmt::format("{} ({:.0f} s)", e["section"].get<std::string>(),
                           e.value("first_entry_s", 0.0));
      else
        out += cell_text(e);
    }
    return out.empty() ? "none" : out;
  }
  return v.dump();
}
}  // namespace

std::string render_html(const HtmlReport& r) {
  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n";
  h += fmt::format("<title>{}</title>\n", html_escape(r.title));
  h += R"(<style>
body{font-family:sans-serif;margin:2em auto;max-width:1200px;color:#222;padding:0 1em}
h1{font-size:1.6em;margin-bottom:.2em} .sub{color:#666;margin-top:0}
table{border-collapse:collapse;margin:1em 0} td,th{border:1px solid #ccc;padding:.3em .6em;text-align:left;vertical-align:top}
th{background:#f3f3f3} .figs{display:flex;flex-wrap:wrap;gap:1em}
figure{margin:0;flex:1 1 480px;max-width:560px} figure img{width:100%;border:1px solid #ddd}
figcaption{color:#555;font-size:.9em} pre{background:#f7f7f7;padding:1em;overflow:auto;font-size:.85em}
</style></head><body>
)";
  h += fmt::format("<h1>{}</h1>\n", html_escape(r.title));
  if (!r.subtitle.empty()) h += fmt::format("<p class=\"sub\">{}</p>\n", html_escape(r.subtitle));
  if (!r.summary.empty()) {
    h += "<table>\n";
    for (const auto& [k, v] : r.summary)
      h += fmt::format("<tr><th>{}</th><td>{}</td></tr>\n", html_escape(k), html_escape(v));
    h += "</table>\n";
  }
  if (r.metrics.is_object() && r.metrics.contains("robots") && r.metrics["robots"].is_array() &&
      !r.metrics["robots"].empty()) {
    const auto& robots = r.metrics["robots"];
    std::vector<std::string> keys;
    std::set<std::string> seen;
    for (const auto& rb : robots)
      for (auto it = rb.begin(); it != rb.end(); ++it)
        if (!it.value().is_object() && seen.insert(it.key()).second && it.key() != "nodes_series")
          keys.push_back(it.key());
    h += "<h2>Per robot</h2>\n<table>\n<tr><th>metric</th>";
    for (const auto& rb : robots)
      h += fmt::format("<th>{}</th>", html_escape(rb.value("name", std::string("robot"))));
    h += "</tr>\n";
    for (const auto& k : keys) {
      if (k == "name") continue;
      h += fmt::format("<tr><th>{}</th>", html_escape(k));
      for (const auto& rb : robots)
        h += fmt::format("<td>{}</td>", rb.contains(k) ? html_escape(cell_text(rb[k])) : "");
      h += "</tr>\n";
    }
    h += "</table>\n";
  }
  if (!r.images.empty()) {
    h += "<h2>Plots</h2>\n<div class=\"figs\">\n";
    for (const auto& im : r.images)
      h += fmt::format(
          "<figure><a href=\"{0}\"><img src=\"{0}\" "
          "alt=\"{1}\"></a><figcaption>{1}</figcaption></figure>\n",
          html_escape(im.file), html_escape(im.caption));
    h += "</div>\n";
  }
  for (const auto& [title, text] : r.text_sections)
    h += fmt::format("<h2>{}</h2>\n<pre>{}</pre>\n", html_escape(title), html_escape(text));
  h += "</body></html>\n";
  return h;
}

void write_html_report(const std::string& path, const HtmlReport& report) {
  write_file_atomic(path, render_html(report));
}

}  // namespace swarmmap::report
